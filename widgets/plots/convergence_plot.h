#pragma once
// ConvergencePlot: a solver's RMS per iteration on a logarithmic axis (the Kinematics panel's live
// chart: a solve falls from tens of px to below one). Part of the plots wrapper: only this folder
// includes Qt Charts. Replace() sets all points at once and fits the axes to them.
#include <QPointF>
#include <QString>
#include <QWidget>
#include <vector>

namespace sv::widgets::plots {

class ConvergencePlot : public QWidget {
  Q_OBJECT

 public:
  ConvergencePlot(const QString& x_title, const QString& y_title, QWidget* parent = nullptr);
  ~ConvergencePlot() override;
  // (iteration, RMS px) points; values <= 0 are drawn at the axis' floor.
  void Replace(const std::vector<QPointF>& points);
  void SetAxisTitles(const QString& x_title, const QString& y_title);
  std::vector<QPointF> Points() const;

 private:
  struct Impl;
  Impl* impl_;
};

}  // namespace sv::widgets::plots
