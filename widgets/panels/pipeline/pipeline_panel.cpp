#include "widgets/panels/pipeline/pipeline_panel.h"

#include <QApplication>
#include <QClipboard>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QSplitter>
#include <QVBoxLayout>
#include <algorithm>

#include "widgets/live/display_controller.h"
#include "widgets/live/live_controller.h"

namespace sv::widgets {

PipelinePanel::PipelinePanel(const Workbench& bench, QWidget* parent) : Panel(parent), bench_(bench), stats_(300) {
  clock_.start();
  since_redraw_.start();
  stage_model_ = new StageTableModel(this);
  detections_ = new DetectionsModel(this);
  chart_ = new plots::LinePlot({}, {}, this);
  chart_->setMinimumHeight(180);
  stage_view_ = new QTableView(this);
  stage_view_->setModel(stage_model_);
  stage_view_->verticalHeader()->hide();
  stage_view_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  stage_view_->setSelectionMode(QAbstractItemView::NoSelection);
  detections_view_ = new QTableView(this);
  detections_view_->setModel(detections_);
  detections_view_->verticalHeader()->hide();
  detections_view_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  detections_view_->setSelectionBehavior(QAbstractItemView::SelectRows);
  detections_view_->setSelectionMode(QAbstractItemView::SingleSelection);
  rate_ = new QLabel(this);
  stages_title_ = new QLabel(this);
  detections_title_ = new QLabel(this);
  window_label_ = new QLabel(this);
  window_ = new QSpinBox(this);
  window_->setRange(10, 2000);
  window_->setValue(300);
  copy_ = new QPushButton(this);

  auto* top = new QHBoxLayout;
  top->addWidget(window_label_);
  top->addWidget(window_);
  top->addStretch(1);
  top->addWidget(rate_);
  top->addWidget(copy_);
  auto* stages = new QWidget(this);
  auto* sl = new QVBoxLayout(stages);
  sl->setContentsMargins(0, 0, 0, 0);
  sl->addLayout(top);
  sl->addWidget(chart_, 2);
  sl->addWidget(stages_title_);
  sl->addWidget(stage_view_, 1);
  auto* dets = new QWidget(this);
  auto* dl = new QVBoxLayout(dets);
  dl->setContentsMargins(0, 0, 0, 0);
  dl->addWidget(detections_title_);
  dl->addWidget(detections_view_);
  auto* split = new QSplitter(Qt::Vertical, this);
  split->addWidget(stages);
  split->addWidget(dets);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addWidget(split);

  connect(bench_.live, &LiveController::FrameChanged, this, &PipelinePanel::OnFrame);
  connect(bench_.live, &LiveController::StatusChanged, this, [this] {
    const auto f = bench_.live->current();
    if (f && !bench_.live->status().playing && f->sequence != rows_sequence_ && f->refused.empty()) UpdateRows(*f);
  });
  connect(bench_.live, &LiveController::InputChanged, this, [this] {
    stats_.Clear();
    RedrawChart();
  });
  connect(copy_, &QPushButton::clicked, this, [this] { QApplication::clipboard()->setText(Csv()); });
  connect(window_, &QSpinBox::valueChanged, this, [this](int n) {
    StageStats next(static_cast<size_t>(n));
    stats_ = std::move(next);
    RedrawChart();
  });
  connect(detections_view_->selectionModel(), &QItemSelectionModel::currentRowChanged, this, [this](const QModelIndex& current) {
    const DetectionRow* r = detections_->Row(current.row());
    bench_.display->SetHighlight(r ? std::make_optional(std::make_pair(r->layer, r->index)) : std::nullopt);
  });
  Retranslate();
}

void PipelinePanel::Retranslate() {
  window_label_->setText(tr("Last frames:"));
  copy_->setText(tr("Copy as CSV"));
  copy_->setToolTip(tr("Copy the table of stage times to the clipboard as CSV"));
  stages_title_->setText(tr("Stage times"));
  detections_title_->setText(tr("Detections in this frame (select one to highlight it)"));
  chart_->SetAxisTitles(tr("frame"), tr("ms"));
  rate_->setText(tr("%1 frames/s").arg(stats_.FrameRate(), 0, 'f', 1));
  stage_model_->headerDataChanged(Qt::Horizontal, 0, 4);
  detections_->headerDataChanged(Qt::Horizontal, 0, 3);
}

void PipelinePanel::OnFrame() {
  const auto f = bench_.live->current();
  if (!f || f->sequence == last_sequence_) return;
  last_sequence_ = f->sequence;
  if (!f->refused.empty()) return;
  stats_.Add(f->trace.stage_ms, f->detections.times.total_ms, clock_.nsecsElapsed() * 1e-9);
  // The chart and table at most five times a second: a chart redraw costs more than a frame.
  if (since_redraw_.elapsed() >= 200 || stats_.frames() <= 1) RedrawChart();
  // The detections list too while playing (the table re-lays out its columns, ~10 ms); every
  // frame when paused or stepping, and the last one when playback stops.
  if (bench_.live->status().playing && since_rows_.isValid() && since_rows_.elapsed() < 200) return;
  UpdateRows(*f);
}

void PipelinePanel::UpdateRows(const LiveFrame& f) {
  since_rows_.restart();
  rows_sequence_ = f.sequence;
  // Keep the selection on the same kind of detection when the next frame has one.
  const DetectionRow* selected = detections_->Row(detections_view_->currentIndex().row());
  const auto keep = selected ? std::make_optional(std::make_pair(selected->layer, selected->index)) : std::nullopt;
  detections_->SetRows(DetectionRows(f.detections));
  if (keep)
    for (int i = 0; i < detections_->rowCount(); ++i)
      if (detections_->Row(i)->layer == keep->first && detections_->Row(i)->index == keep->second) {
        detections_view_->setCurrentIndex(detections_->index(i, 0));
        break;
      }
}

void PipelinePanel::RedrawChart() {
  since_redraw_.restart();
  std::vector<QString> names;
  for (const auto& n : stats_.stage_names()) names.push_back(QString::fromStdString(n));
  names.push_back(tr("total"));
  if (chart_->series_count() != names.size()) chart_->SetSeries(names);
  const double first = 0, count = static_cast<double>(std::max<size_t>(stats_.frames(), 2));
  double top = 1;
  for (size_t i = 0; i < names.size(); ++i) {
    const std::vector<double> v = stats_.Series(i);
    std::vector<QPointF> pts;
    pts.reserve(v.size());
    for (size_t k = 0; k < v.size(); ++k) {
      pts.emplace_back(static_cast<double>(k), v[k]);
      top = std::max(top, v[k]);
    }
    chart_->Replace(i, pts);
  }
  chart_->SetRanges(first, count - 1, 0, top * 1.1);
  stage_model_->SetRows(stats_.Rows());
  rate_->setText(tr("%1 frames/s").arg(stats_.FrameRate(), 0, 'f', 1));
}

}  // namespace sv::widgets
