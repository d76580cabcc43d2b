#pragma once
// The Pipeline panel: how long each stage took over the last frames (a live chart and a table of
// min / median / max with the frame rate, copied as CSV on request) and what the current frame's
// detections are (a list; selecting one highlights it in the image).
#include <QElapsedTimer>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>
#include <QTableView>

#include "widgets/live/live_frame.h"
#include "widgets/panels/panel.h"
#include "widgets/panels/pipeline/pipeline_models.h"
#include "widgets/panels/pipeline/stage_stats.h"
#include "widgets/plots/plots.h"

namespace sv::widgets {

class PipelinePanel : public Panel {
  Q_OBJECT

 public:
  explicit PipelinePanel(const Workbench& bench, QWidget* parent = nullptr);
  QString id() const override { return QStringLiteral("pipeline"); }
  QString title() const override { return tr("Pipeline"); }
  void Retranslate() override;

  const StageStats& stats() const { return stats_; }
  const DetectionsModel& detections() const { return *detections_; }
  QTableView* detections_view() const { return detections_view_; }
  // The CSV put on the clipboard by "Copy as CSV".
  QString Csv() const { return QString::fromStdString(stats_.Csv()); }

 private:
  void UpdateRows(const LiveFrame& f);  // the detections list from that frame
  void OnFrame();
  void RedrawChart();

  Workbench bench_;
  StageStats stats_;
  // Models are children of the panel, made before and so destroyed after the views that show them.
  StageTableModel* stage_model_ = nullptr;
  DetectionsModel* detections_ = nullptr;
  plots::LinePlot* chart_ = nullptr;
  QTableView* stage_view_ = nullptr;
  QTableView* detections_view_ = nullptr;
  QLabel* rate_ = nullptr;
  QLabel* stages_title_ = nullptr;
  QLabel* detections_title_ = nullptr;
  QLabel* window_label_ = nullptr;
  QSpinBox* window_ = nullptr;
  QPushButton* copy_ = nullptr;
  QElapsedTimer clock_, since_redraw_, since_rows_;
  uint64_t rows_sequence_ = 0;  // the frame the detections list shows
  uint64_t last_sequence_ = 0;
};

}  // namespace sv::widgets
