#include "widgets/plots/plots.h"

#include <QBarCategoryAxis>
#include <QBarSeries>
#include <QBarSet>
#include <QChart>
#include <QMouseEvent>
#include <QChartView>
#include <QLineSeries>
#include <QScatterSeries>
#include <QValueAxis>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

namespace sv::widgets::plots {
namespace {

const QColor kPalette[] = {QColor(31, 119, 180), QColor(255, 127, 14), QColor(44, 160, 44), QColor(214, 39, 40),
                           QColor(148, 103, 189), QColor(140, 86, 75), QColor(227, 119, 194), QColor(127, 127, 127),
                           QColor(188, 189, 34), QColor(23, 190, 207)};

QChartView* MakeView(QWidget* parent, QChart* chart) {
  chart->legend()->setVisible(false);
  chart->setMargins(QMargins(2, 2, 2, 2));
  chart->setBackgroundRoundness(0);
  auto* view = new QChartView(chart, parent);
  view->setRenderHint(QPainter::Antialiasing);
  view->setMinimumHeight(120);
  auto* layout = new QVBoxLayout(parent);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(view);
  return view;
}

QValueAxis* Axis(QChart* chart, Qt::Alignment where, const QString& title, int ticks = 5, const char* format = "%g") {
  auto* a = new QValueAxis(chart);
  a->setTitleText(title);
  a->setTickCount(ticks);
  a->setLabelFormat(QString::fromLatin1(format));
  QFont f = a->labelsFont();
  f.setPointSizeF(std::max(6.0, f.pointSizeF() * 0.8));
  a->setLabelsFont(f);
  a->setTitleFont(f);
  chart->addAxis(a, where);
  return a;
}

// A chart view that reports left clicks in chart values (the bar plot's clicks).
class ClickableChartView : public QChartView {
 public:
  using QChartView::QChartView;
  std::function<void(QPointF view_px)> on_click;

 protected:
  void mousePressEvent(QMouseEvent* event) override {
    if (event->button() == Qt::LeftButton && on_click) on_click(event->position());
    QChartView::mousePressEvent(event);
  }
};

}  // namespace

struct LinePlot::Impl {
  QChart* chart = nullptr;
  QValueAxis *x = nullptr, *y = nullptr;
  std::vector<QLineSeries*> series;
};

LinePlot::LinePlot(const QString& x_title, const QString& y_title, QWidget* parent) : QWidget(parent), impl_(new Impl) {
  impl_->chart = new QChart();
  MakeView(this, impl_->chart);
  impl_->x = Axis(impl_->chart, Qt::AlignBottom, x_title);
  impl_->y = Axis(impl_->chart, Qt::AlignLeft, y_title);
  impl_->chart->legend()->setVisible(true);
  impl_->chart->legend()->setAlignment(Qt::AlignRight);
}

LinePlot::~LinePlot() { delete impl_; }

void LinePlot::SetSeries(const std::vector<QString>& names) {
  for (QLineSeries* s : impl_->series) {
    impl_->chart->removeSeries(s);
    delete s;
  }
  impl_->series.clear();
  for (size_t i = 0; i < names.size(); ++i) {
    auto* s = new QLineSeries();
    s->setName(names[i]);
    s->setPen(QPen(kPalette[i % std::size(kPalette)], 1.5));
    s->setUseOpenGL(false);
    impl_->chart->addSeries(s);
    s->attachAxis(impl_->x);
    s->attachAxis(impl_->y);
    impl_->series.push_back(s);
  }
}

void LinePlot::Replace(size_t i, const std::vector<QPointF>& points) {
  if (i >= impl_->series.size()) return;
  impl_->series[i]->replace(QList<QPointF>(points.begin(), points.end()));
}

void LinePlot::SetRanges(double x_min, double x_max, double y_min, double y_max) {
  impl_->x->setRange(x_min, x_max);
  impl_->y->setRange(y_min, y_max);
}

void LinePlot::SetAxisTitles(const QString& x_title, const QString& y_title) {
  impl_->x->setTitleText(x_title);
  impl_->y->setTitleText(y_title);
}

size_t LinePlot::series_count() const { return impl_->series.size(); }

std::vector<QPointF> LinePlot::Points(size_t i) const {
  if (i >= impl_->series.size()) return {};
  const QList<QPointF> p = impl_->series[i]->points();
  return {p.begin(), p.end()};
}

struct HistogramPlot::Impl {
  QChart* chart = nullptr;
  QValueAxis *x = nullptr, *y = nullptr;
  QLineSeries* bars = nullptr;
  std::vector<QLineSeries*> markers;
  std::vector<double> marker_x;
  double y_max = 1;
};

HistogramPlot::HistogramPlot(const QString& title, QColor colour, QWidget* parent) : QWidget(parent), impl_(new Impl) {
  impl_->chart = new QChart();
  impl_->chart->setTitle(title);
  MakeView(this, impl_->chart);
  impl_->x = Axis(impl_->chart, Qt::AlignBottom, {}, 3, "%d");
  impl_->y = Axis(impl_->chart, Qt::AlignLeft, {}, 2, "%d");
  impl_->y->setLabelsVisible(false);
  impl_->bars = new QLineSeries();
  impl_->bars->setPen(QPen(colour, 1.5));
  impl_->chart->addSeries(impl_->bars);
  impl_->bars->attachAxis(impl_->x);
  impl_->bars->attachAxis(impl_->y);
}

HistogramPlot::~HistogramPlot() { delete impl_; }

void HistogramPlot::SetTitle(const QString& title) { impl_->chart->setTitle(title); }

void HistogramPlot::SetCounts(const std::vector<double>& counts, double x0, double bin) {
  // A step outline of the bars.
  QList<QPointF> pts;
  pts.reserve(static_cast<qsizetype>(2 * counts.size() + 2));
  double top = 1;
  pts.append(QPointF(x0, 0));
  for (size_t i = 0; i < counts.size(); ++i) {
    pts.append(QPointF(x0 + static_cast<double>(i) * bin, counts[i]));
    pts.append(QPointF(x0 + static_cast<double>(i + 1) * bin, counts[i]));
    top = std::max(top, counts[i]);
  }
  pts.append(QPointF(x0 + static_cast<double>(counts.size()) * bin, 0));
  impl_->bars->replace(pts);
  impl_->y_max = top * 1.05;
  impl_->x->setRange(x0, x0 + static_cast<double>(counts.size()) * bin);
  impl_->y->setRange(0, impl_->y_max);
  SetMarkers(impl_->marker_x);
}

void HistogramPlot::SetMarkers(const std::vector<double>& xs) {
  impl_->marker_x = xs;
  while (impl_->markers.size() < xs.size()) {
    auto* s = new QLineSeries();
    s->setPen(QPen(Qt::red, 1.5, Qt::DashLine));
    impl_->chart->addSeries(s);
    s->attachAxis(impl_->x);
    s->attachAxis(impl_->y);
    impl_->markers.push_back(s);
  }
  for (size_t i = 0; i < impl_->markers.size(); ++i) {
    if (i < xs.size()) impl_->markers[i]->replace(QList<QPointF>{QPointF(xs[i], 0), QPointF(xs[i], impl_->y_max)});
    else impl_->markers[i]->clear();
  }
}

std::vector<double> HistogramPlot::markers() const { return impl_->marker_x; }

struct ScatterPlot::Impl {
  QChart* chart = nullptr;
  QValueAxis *x = nullptr, *y = nullptr;
  QScatterSeries* points = nullptr;
  std::vector<QLineSeries*> boxes;
};

ScatterPlot::ScatterPlot(const QString& x_title, const QString& y_title, QRectF bounds, QWidget* parent)
    : QWidget(parent), impl_(new Impl) {
  impl_->chart = new QChart();
  MakeView(this, impl_->chart);
  impl_->x = Axis(impl_->chart, Qt::AlignBottom, x_title, 3, "%d");
  impl_->y = Axis(impl_->chart, Qt::AlignLeft, y_title, 3, "%d");
  impl_->x->setRange(bounds.left(), bounds.right());
  impl_->y->setRange(bounds.top(), bounds.bottom());
  impl_->points = new QScatterSeries();
  impl_->points->setMarkerSize(3);
  impl_->points->setBorderColor(Qt::transparent);
  impl_->points->setColor(QColor(31, 119, 180, 120));
  impl_->chart->addSeries(impl_->points);
  impl_->points->attachAxis(impl_->x);
  impl_->points->attachAxis(impl_->y);
}

ScatterPlot::~ScatterPlot() { delete impl_; }

void ScatterPlot::Replace(const std::vector<QPointF>& points) {
  impl_->points->replace(QList<QPointF>(points.begin(), points.end()));
}

void ScatterPlot::SetBoxes(const std::vector<QRectF>& boxes) {
  while (impl_->boxes.size() < boxes.size()) {
    auto* s = new QLineSeries();
    s->setPen(QPen(Qt::red, 1.5));
    impl_->chart->addSeries(s);
    s->attachAxis(impl_->x);
    s->attachAxis(impl_->y);
    impl_->boxes.push_back(s);
  }
  for (size_t i = 0; i < impl_->boxes.size(); ++i) {
    if (i >= boxes.size()) {
      impl_->boxes[i]->clear();
      continue;
    }
    const QRectF& b = boxes[i];
    impl_->boxes[i]->replace(QList<QPointF>{b.topLeft(), b.topRight(), b.bottomRight(), b.bottomLeft(), b.topLeft()});
  }
}

void ScatterPlot::SetAxisTitles(const QString& x_title, const QString& y_title) {
  impl_->x->setTitleText(x_title);
  impl_->y->setTitleText(y_title);
}

size_t ScatterPlot::points() const { return static_cast<size_t>(impl_->points->count()); }

struct BarPlot::Impl {
  QChart* chart = nullptr;
  ClickableChartView* view = nullptr;
  QBarSeries* series = nullptr;
  QBarSet* set = nullptr;
  QBarCategoryAxis* x = nullptr;
  QValueAxis* y = nullptr;
  std::vector<double> values;
  int highlighted = -1;
};

BarPlot::BarPlot(const QString& y_title, QWidget* parent) : QWidget(parent), impl_(new Impl) {
  impl_->chart = new QChart();
  impl_->chart->legend()->setVisible(false);
  impl_->chart->setMargins(QMargins(2, 2, 2, 2));
  impl_->chart->setBackgroundRoundness(0);
  impl_->view = new ClickableChartView(impl_->chart, this);
  impl_->view->setRenderHint(QPainter::Antialiasing);
  impl_->view->setMinimumHeight(120);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(impl_->view);
  impl_->series = new QBarSeries();
  impl_->series->setBarWidth(0.8);
  impl_->set = new QBarSet(QString());
  impl_->set->setColor(kPalette[0]);
  impl_->set->setSelectedColor(kPalette[3]);
  impl_->series->append(impl_->set);
  impl_->chart->addSeries(impl_->series);
  impl_->x = new QBarCategoryAxis(impl_->chart);
  QFont f = impl_->x->labelsFont();
  f.setPointSizeF(std::max(6.0, f.pointSizeF() * 0.7));
  impl_->x->setLabelsFont(f);
  impl_->chart->addAxis(impl_->x, Qt::AlignBottom);
  impl_->series->attachAxis(impl_->x);
  impl_->y = Axis(impl_->chart, Qt::AlignLeft, y_title);
  impl_->series->attachAxis(impl_->y);
  impl_->view->on_click = [this](QPointF px) {
    if (impl_->values.empty()) return;
    const QPointF scene = impl_->view->mapToScene(px.toPoint());
    const QPointF chart_px = impl_->chart->mapFromScene(scene);
    if (!impl_->chart->plotArea().contains(chart_px)) return;
    const QPointF v = impl_->chart->mapToValue(chart_px, impl_->series);
    const int i = static_cast<int>(std::lround(v.x()));
    if (i < 0 || i >= static_cast<int>(impl_->values.size())) return;
    emit BarClicked(i);
  };
}

BarPlot::~BarPlot() { delete impl_; }

void BarPlot::SetBars(const std::vector<double>& values, const QStringList& labels) {
  impl_->values = values;
  impl_->set->remove(0, impl_->set->count());
  QList<qreal> list(values.begin(), values.end());
  impl_->set->append(list);
  QStringList categories = labels;
  while (categories.size() < static_cast<qsizetype>(values.size())) categories << QString::number(categories.size() + 1);
  while (categories.size() > static_cast<qsizetype>(values.size())) categories.removeLast();
  impl_->x->clear();
  impl_->x->append(categories);
  double top = 0.0;
  for (double v : values) top = std::max(top, v);
  impl_->y->setRange(0.0, top > 0 ? 1.1 * top : 1.0);
  const int h = impl_->highlighted;
  impl_->highlighted = -1;
  SetHighlighted(h < static_cast<int>(values.size()) ? h : -1);
}

void BarPlot::SetHighlighted(int index) {
  if (impl_->highlighted >= 0 && impl_->highlighted < impl_->set->count()) impl_->set->deselectBar(impl_->highlighted);
  impl_->highlighted = index >= 0 && index < impl_->set->count() ? index : -1;
  if (impl_->highlighted >= 0) impl_->set->selectBar(impl_->highlighted);
}

int BarPlot::highlighted() const { return impl_->highlighted; }
void BarPlot::SetAxisTitle(const QString& y_title) { impl_->y->setTitleText(y_title); }
size_t BarPlot::bars() const { return impl_->values.size(); }
double BarPlot::value(size_t index) const { return impl_->values.at(index); }

QPoint BarPlot::BarPoint(int index) const {
  const double v = index >= 0 && index < static_cast<int>(impl_->values.size()) ? impl_->values[static_cast<size_t>(index)] : 0.0;
  const QPointF chart_px = impl_->chart->mapToPosition(QPointF(index, 0.5 * v), impl_->series);
  return impl_->view->mapFromScene(impl_->chart->mapToScene(chart_px));
}

QWidget* BarPlot::click_widget() const { return impl_->view->viewport(); }

}  // namespace sv::widgets::plots
