#pragma once
// The Kinematics panel: kinematic calibration by point and click (the paper's "Camera
// Calibration": the user selects points in the image and their true places on the field; a
// hill-climber tunes the torso-camera offsets until the projected field lies on the real one).
// Beside the image (the main view) it shows the field to scale with the robot's pose (typed,
// dragged or a preset; or the recording's own) and a magnifier under the cursor. A click in the
// image and then one on the field make a correspondence (snapped to the nearest feature); the
// table lists them with their residuals; the solve runs in the background (hill-climbing or Ceres,
// which offsets are free, optionally a focal-length scale) with a live RMS chart and Cancel. The
// field projected with the offsets before and after is drawn over every frame. Logic in
// KinematicsController; this is its widget.
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QGroupBox>
#include <QLabel>
#include <QPointer>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QTableView>
#include <array>

#include "widgets/live/display_controller.h"
#include "widgets/live/live_controller.h"
#include "widgets/panels/kinematics/correspondence_model.h"
#include "widgets/panels/kinematics/field_diagram.h"
#include "widgets/panels/kinematics/kinematics_controller.h"
#include "widgets/panels/kinematics/magnifier.h"
#include "widgets/panels/panel.h"
#include "widgets/plots/convergence_plot.h"

namespace sv::widgets {

class KinematicsPanel : public Panel {
  Q_OBJECT

 public:
  explicit KinematicsPanel(const Workbench& bench, QWidget* parent = nullptr);
  QString id() const override { return QStringLiteral("kinematics"); }
  QString title() const override { return tr("Kinematics"); }
  void Retranslate() override;
  bool picks_pixels() const override { return true; }
  void SetActive(bool active) override;
  void ImageClicked(QPointF view_px, Qt::KeyboardModifiers modifiers) override;
  QUndoStack* undo_stack() override { return controller_->undo_stack(); }
  // Unsaved correspondences or offsets: asks whether to save them; false when the user cancels.
  bool ConfirmClose() override;

  // For tests and the window.
  KinematicsController* controller() const { return controller_; }
  FieldDiagram* diagram() const { return diagram_; }
  Magnifier* magnifier() const { return magnifier_; }
  QTableView* table() const { return table_; }
  CorrespondenceModel* model() const { return model_; }
  QComboBox* method() const { return method_; }
  QComboBox* loss() const { return loss_; }
  QDoubleSpinBox* huber() const { return huber_; }
  QCheckBox* free(int i) const { return free_[static_cast<size_t>(i)]; }  // 0..5: x y z roll pitch yaw; 6: focal scale
  QPushButton* solve_button() const { return solve_; }
  QPushButton* cancel_button() const { return cancel_; }
  QPushButton* lines_button() const { return from_lines_; }
  QPushButton* delete_button() const { return delete_; }
  QPushButton* use_as_start_button() const { return use_as_start_; }
  QComboBox* presets() const { return presets_; }
  QDoubleSpinBox* pose_spin(int i) const { return pose_[static_cast<size_t>(i)]; }  // x m, y m, heading deg
  QCheckBox* follow_pose() const { return follow_; }
  QLabel* result_text() const { return result_; }
  QLabel* message() const { return message_; }
  plots::ConvergencePlot* chart() const { return chart_; }

 private:
  void OnFrame();
  void UpdateHint();
  void UpdatePose();
  void UpdatePoints();
  void UpdateResult();
  void UpdateFiles();
  void UpdateChart();
  void ShowMessage(const QString& text, bool warn = false);
  void ApplyOptions();
  QString Format(const KinematicResult& r) const;

  Workbench bench_;
  // The workbench's live view and display, guarded: the main window destroys them before its
  // panels, and a dock hidden on the way out still tells its panel.
  QPointer<LiveController> live_;
  QPointer<DisplayController> display_;
  KinematicsController* controller_ = nullptr;
  CorrespondenceModel* model_ = nullptr;
  bool active_ = false;
  bool syncing_ = false;
  QLabel* hint_ = nullptr;
  QPushButton* cancel_click_ = nullptr;
  QLabel* message_ = nullptr;
  QGroupBox* robot_box_ = nullptr;
  QLabel* robot_label_ = nullptr;
  QLabel* robot_file_ = nullptr;
  QPushButton* open_robot_ = nullptr;
  QPushButton* save_offsets_ = nullptr;
  QLabel* field_label_ = nullptr;
  QLabel* field_file_ = nullptr;
  QPushButton* open_field_ = nullptr;
  std::array<QLabel*, 3> pose_labels_{};
  std::array<QDoubleSpinBox*, 3> pose_{};
  QComboBox* presets_ = nullptr;
  QCheckBox* follow_ = nullptr;
  FieldDiagram* diagram_ = nullptr;
  Magnifier* magnifier_ = nullptr;
  QLabel* zoom_label_ = nullptr;
  QSpinBox* zoom_ = nullptr;
  QLabel* snap_label_ = nullptr;
  QDoubleSpinBox* snap_ = nullptr;
  QGroupBox* table_box_ = nullptr;
  QTableView* table_ = nullptr;
  QPushButton* delete_ = nullptr;
  QPushButton* jump_ = nullptr;
  QPushButton* clear_ = nullptr;
  QPushButton* import_ = nullptr;
  QPushButton* export_ = nullptr;
  QGroupBox* solve_box_ = nullptr;
  QLabel* method_label_ = nullptr;
  QComboBox* method_ = nullptr;
  QLabel* loss_label_ = nullptr;
  QComboBox* loss_ = nullptr;
  QDoubleSpinBox* huber_ = nullptr;
  QLabel* free_label_ = nullptr;
  std::array<QCheckBox*, 7> free_{};
  QPushButton* solve_ = nullptr;
  QPushButton* cancel_ = nullptr;
  QPushButton* from_lines_ = nullptr;
  QProgressBar* progress_ = nullptr;
  plots::ConvergencePlot* chart_ = nullptr;
  QLabel* result_ = nullptr;
  QPushButton* use_as_start_ = nullptr;
  QCheckBox* show_before_ = nullptr;
  QCheckBox* show_after_ = nullptr;
};

}  // namespace sv::widgets
