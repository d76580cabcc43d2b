#pragma once
// The Samples panel: collecting the ball's training data on the frames at hand and training the
// cascade on it in seconds. While it is raised: drag a box around a ball to add a positive (it
// becomes ten: the paper's rotations and mirrorings, shown at once); click one of the pipeline's
// ball candidates (drawn on the image) to take it as a positive, Shift+click as a negative; N makes
// every other candidate of the frame a negative. The set is a grid of thumbnails filtered by label
// (delete, relabel, undo), saved as it is collected. Train runs in the background with progress and
// Cancel, charts each stage's hit and false-alarm rate, hands the new model to the running
// pipeline at once, and on a rendered recording scores it beside the previous model.
#include <QComboBox>
#include <QLabel>
#include <QListView>
#include <QProgressBar>
#include <QPushButton>
#include <QShortcut>
#include <QSpinBox>
#include <array>
#include <memory>

#include "widgets/panels/panel.h"
#include "widgets/panels/samples/sample_collector.h"
#include "widgets/panels/samples/sample_grid_model.h"
#include "widgets/plots/plots.h"

namespace sv::widgets {

class SamplesPanel : public Panel {
  Q_OBJECT

 public:
  explicit SamplesPanel(const Workbench& bench, QWidget* parent = nullptr);
  QString id() const override { return QStringLiteral("samples"); }
  QString title() const override { return tr("Samples"); }
  void Retranslate() override;
  bool picks_pixels() const override { return true; }
  void SetActive(bool active) override;
  void ImageClicked(QPointF view_px, Qt::KeyboardModifiers modifiers) override;
  void ImageRectangle(QRectF view_px, Qt::KeyboardModifiers modifiers) override;
  QUndoStack* undo_stack() override { return collector_->undo_stack(); }

  SampleCollector* collector() { return collector_; }
  // Opens (or creates) the sample set in `folder`; the reason on failure.
  QString OpenSet(const QString& folder);
  void AllOtherCandidatesAreNegatives();
  void Train();
  QPushButton* train_button() const { return train_; }
  QPushButton* cancel_button() const { return cancel_; }
  QListView* grid() const { return grid_; }
  SampleGridModel* grid_model() const { return grid_model_; }
  // The model the pipeline ran with before the last one the panel handed it.
  std::shared_ptr<const vision::BallModel> previous_model() const { return previous_model_; }

 signals:
  void Message(QString text, bool warn);

 private:
  void OnChanged();
  void OnTrained();
  void UpdateCounts();
  calibration::SampleOrigin Origin() const;

  Workbench bench_;
  SampleCollector* collector_ = nullptr;
  SampleGridModel* grid_model_ = nullptr;
  bool active_ = false;
  QLabel* folder_ = nullptr;
  QPushButton* open_ = nullptr;
  QLabel* hint_ = nullptr;
  QLabel* counts_ = nullptr;
  QLabel* last_title_ = nullptr;
  std::array<QLabel*, 10> last_{};
  QComboBox* filter_ = nullptr;
  QListView* grid_ = nullptr;
  QPushButton* delete_ = nullptr;
  QPushButton* relabel_ = nullptr;
  QPushButton* negatives_ = nullptr;
  QLabel* weak_label_ = nullptr;
  QSpinBox* weak_ = nullptr;
  QPushButton* train_ = nullptr;
  QPushButton* cancel_ = nullptr;
  QPushButton* save_model_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QLabel* result_ = nullptr;
  QLabel* scores_ = nullptr;
  plots::LinePlot* stages_ = nullptr;
  QShortcut* n_key_ = nullptr;
  std::shared_ptr<const vision::BallModel> previous_model_;
};

}  // namespace sv::widgets
