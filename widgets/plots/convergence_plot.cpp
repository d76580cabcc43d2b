#include "widgets/plots/convergence_plot.h"

#include <QChart>
#include <QChartView>
#include <QLineSeries>
#include <QLogValueAxis>
#include <QValueAxis>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

namespace sv::widgets::plots {

struct ConvergencePlot::Impl {
  QChart* chart = nullptr;
  QValueAxis* x = nullptr;
  QLogValueAxis* y = nullptr;
  QLineSeries* series = nullptr;
};

namespace {
constexpr double kFloor = 1e-3;  // px: the log axis' lowest value
}

ConvergencePlot::ConvergencePlot(const QString& x_title, const QString& y_title, QWidget* parent)
    : QWidget(parent), impl_(new Impl) {
  impl_->chart = new QChart();
  impl_->chart->legend()->setVisible(false);
  impl_->chart->setMargins(QMargins(2, 2, 2, 2));
  impl_->chart->setBackgroundRoundness(0);
  auto* view = new QChartView(impl_->chart, this);
  view->setRenderHint(QPainter::Antialiasing);
  view->setMinimumHeight(120);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(view);
  impl_->x = new QValueAxis(impl_->chart);
  impl_->x->setLabelFormat(QStringLiteral("%d"));
  impl_->x->setTickCount(5);
  impl_->y = new QLogValueAxis(impl_->chart);
  impl_->y->setBase(10);
  impl_->y->setLabelFormat(QStringLiteral("%g"));
  for (QAbstractAxis* a : {static_cast<QAbstractAxis*>(impl_->x), static_cast<QAbstractAxis*>(impl_->y)}) {
    QFont f = a->labelsFont();
    f.setPointSizeF(std::max(6.0, f.pointSizeF() * 0.8));
    a->setLabelsFont(f);
    a->setTitleFont(f);
  }
  impl_->chart->addAxis(impl_->x, Qt::AlignBottom);
  impl_->chart->addAxis(impl_->y, Qt::AlignLeft);
  impl_->series = new QLineSeries();
  impl_->series->setPen(QPen(QColor(31, 119, 180), 1.5));
  impl_->chart->addSeries(impl_->series);
  impl_->series->attachAxis(impl_->x);
  impl_->series->attachAxis(impl_->y);
  impl_->x->setRange(0, 10);
  impl_->y->setRange(0.1, 100);
  SetAxisTitles(x_title, y_title);
}

ConvergencePlot::~ConvergencePlot() { delete impl_; }

void ConvergencePlot::Replace(const std::vector<QPointF>& points) {
  QList<QPointF> list;
  list.reserve(static_cast<qsizetype>(points.size()));
  double x_max = 1, y_min = 1e300, y_max = 0;
  for (const QPointF& p : points) {
    const double y = std::max(kFloor, p.y());
    list.append(QPointF(p.x(), y));
    x_max = std::max(x_max, p.x());
    y_min = std::min(y_min, y);
    y_max = std::max(y_max, y);
  }
  impl_->series->replace(list);
  if (points.empty()) return;
  impl_->x->setRange(0, x_max);
  // Whole decades around the data, so the labels are round.
  impl_->y->setRange(std::pow(10.0, std::floor(std::log10(y_min))), std::pow(10.0, std::ceil(std::log10(y_max * 1.0001))));
}

void ConvergencePlot::SetAxisTitles(const QString& x_title, const QString& y_title) {
  impl_->x->setTitleText(x_title);
  impl_->y->setTitleText(y_title);
}

std::vector<QPointF> ConvergencePlot::Points() const {
  const QList<QPointF> p = impl_->series->points();
  return {p.begin(), p.end()};
}

}  // namespace sv::widgets::plots
