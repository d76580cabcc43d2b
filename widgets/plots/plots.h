#pragma once
// The project's plots, behind one thin wrapper: this folder is the only place that includes Qt
// Charts (deprecated from Qt 6.10 on), so replacing it touches nothing else. Every update replaces
// a series' points at once (QXYSeries::replace), never per-point appends.
#include <QColor>
#include <QPointF>
#include <QRectF>
#include <QString>
#include <QStringList>
#include <QWidget>
#include <functional>
#include <vector>

namespace sv::widgets::plots {

// Several lines over a shared x axis (the Pipeline panel's per-stage times).
class LinePlot : public QWidget {
  Q_OBJECT

 public:
  LinePlot(const QString& x_title, const QString& y_title, QWidget* parent = nullptr);
  ~LinePlot() override;
  // Names the series (their colours follow the order); clears the points.
  void SetSeries(const std::vector<QString>& names);
  void Replace(size_t series, const std::vector<QPointF>& points);
  // Axis ranges; the y range grows to the data when `auto_y`.
  void SetRanges(double x_min, double x_max, double y_min, double y_max);
  void SetAxisTitles(const QString& x_title, const QString& y_title);
  size_t series_count() const;
  std::vector<QPointF> Points(size_t series) const;

 private:
  struct Impl;
  Impl* impl_;
};

// A histogram of counts over equal bins with vertical markers (the Colours panel's channel
// histograms with the range's bounds).
class HistogramPlot : public QWidget {
  Q_OBJECT

 public:
  HistogramPlot(const QString& title, QColor colour, QWidget* parent = nullptr);
  ~HistogramPlot() override;
  // counts[i] covers [x0 + i * bin, x0 + (i + 1) * bin).
  void SetCounts(const std::vector<double>& counts, double x0, double bin);
  // Vertical lines at these x (a range's min and max; a wrapped hue range gives two pairs).
  void SetMarkers(const std::vector<double>& xs);
  void SetTitle(const QString& title);
  std::vector<double> markers() const;

 private:
  struct Impl;
  Impl* impl_;
};

// Points in a plane with one rectangle drawn (the Colours panel's H-S plot with the range's box).
class ScatterPlot : public QWidget {
  Q_OBJECT

 public:
  ScatterPlot(const QString& x_title, const QString& y_title, QRectF bounds, QWidget* parent = nullptr);
  ~ScatterPlot() override;
  void Replace(const std::vector<QPointF>& points);
  // Boxes drawn as outlines (a wrapped hue range is two boxes).
  void SetBoxes(const std::vector<QRectF>& boxes);
  void SetAxisTitles(const QString& x_title, const QString& y_title);
  size_t points() const;

 private:
  struct Impl;
  Impl* impl_;
};

// Bars of one series over named categories, one of them highlighted, clickable (the Intrinsics
// panel's per-view reprojection errors: a click on a bar selects that view).
class BarPlot : public QWidget {
  Q_OBJECT

 public:
  BarPlot(const QString& y_title, QWidget* parent = nullptr);
  ~BarPlot() override;
  // One bar per value; `labels` parallel (shown under the bars, may be empty).
  void SetBars(const std::vector<double>& values, const QStringList& labels = {});
  // The highlighted bar (-1: none).
  void SetHighlighted(int index);
  int highlighted() const;
  void SetAxisTitle(const QString& y_title);
  size_t bars() const;
  double value(size_t index) const;
  // Where bar `index` is drawn (its middle), in click_widget()'s coordinates; for tests.
  QPoint BarPoint(int index) const;
  QWidget* click_widget() const;

 signals:
  void BarClicked(int index);

 private:
  struct Impl;
  Impl* impl_;
};

}  // namespace sv::widgets::plots
