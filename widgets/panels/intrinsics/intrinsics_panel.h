#pragma once
// The Intrinsics panel: intrinsic calibration of the camera with a board, live or from a folder of
// images. The board (kind, size, square) is chosen at the top; the board found in the live image
// is drawn over it (its corners in order, its outline), found off the UI thread. C (or Capture)
// takes the view (a flash and the count), or auto-capture takes it when the board has been still
// and the view adds coverage or a new pose; a folder's images are detected in the background and
// every view with the board taken. The views are a list with thumbnails and their errors (select
// one to see it, Delete drops it, undoable). The coverage of the image is a heat grid with ROS's
// X / Y / size / skew bars and a plain hint of what is missing. Calibrate runs in the background
// with progress and Cancel (the previous result stays); the result: RMS, every parameter with its
// standard deviation, warnings about parameters the views do not determine, the per-view error as
// bars (a click selects the view; Delete drops it and calibrates again), the difference from the
// camera file loaded; over the image, as toggles, the projection uncertainty across it as a
// translucent heat map (its scale in px stated) and the residuals of all views as arrows. Save writes the camera file (and ROS camera_info), atomically, and the live
// pipeline uses the new camera at once.
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QPointer>
#include <QProgressBar>
#include <QPushButton>
#include <QShortcut>
#include <QSpinBox>
#include <QTableView>
#include <QTableWidget>
#include <array>

#include "widgets/panels/intrinsics/coverage_grid.h"
#include "widgets/panels/intrinsics/intrinsics_controller.h"
#include "widgets/panels/intrinsics/uncertainty_overlay.h"
#include "widgets/panels/intrinsics/view_table_model.h"
#include "widgets/panels/panel.h"
#include "widgets/plots/plots.h"

namespace sv::widgets {

class IntrinsicsPanel : public Panel {
  Q_OBJECT

 public:
  explicit IntrinsicsPanel(const Workbench& bench, QWidget* parent = nullptr);
  QString id() const override { return QStringLiteral("intrinsics"); }
  QString title() const override { return tr("Intrinsics"); }
  void Retranslate() override;
  void SetActive(bool active) override;
  QUndoStack* undo_stack() override { return controller_->undo_stack(); }

  IntrinsicsController* controller() const { return controller_; }
  // Opens a folder of images: shown in the live view and its boards detected (in the background).
  QString OpenFolder(const QString& folder);
  QString SaveCamera(const QString& path);
  QString ExportRos(const QString& path);
  // The selected view's id (-1: none); selecting shows it.
  int selected() const;
  void Select(int id);

  // For tests.
  QComboBox* board_kind() const { return kind_; }
  QSpinBox* board_columns() const { return cols_; }
  QSpinBox* board_rows() const { return rows_; }
  QDoubleSpinBox* square_mm() const { return square_; }
  QComboBox* model() const { return model_; }
  QCheckBox* fix_aspect() const { return fix_aspect_; }
  QCheckBox* zero_tangential() const { return zero_tangential_; }
  QPushButton* capture_button() const { return capture_; }
  QPushButton* delete_button() const { return delete_; }
  QPushButton* calibrate_button() const { return calibrate_; }
  QPushButton* cancel_button() const { return cancel_; }
  QLabel* count_label() const { return count_; }
  QLabel* rms_label() const { return summary_; }
  QLabel* warnings_label() const { return warnings_; }
  QLabel* hint_label() const { return hint_; }
  QLabel* difference_label() const { return difference_; }
  QLabel* message() const { return message_; }
  QTableView* views_table() const { return table_; }
  QTableWidget* parameters_table() const { return parameters_; }
  plots::BarPlot* errors_plot() const { return errors_; }
  CoverageGrid* coverage_grid() const { return grid_; }
  QProgressBar* coverage_bar(int i) const { return bars_[static_cast<size_t>(i)]; }  // X, Y, size, skew
  QCheckBox* undistorted() const { return undistort_; }
  QCheckBox* auto_capture() const { return auto_capture_; }
  QLabel* auto_status() const { return auto_status_; }
  QCheckBox* uncertainty_toggle() const { return heat_map_; }
  QLabel* uncertainty_label() const { return heat_scale_; }
  UncertaintyOverlay* uncertainty_overlay() const { return heat_overlay_.data(); }  // null without an image view
  QCheckBox* residuals_toggle() const { return residuals_; }

 signals:
  void Message(QString text, bool warn);

 private:
  void UpdateSource();  // the input line: what the live view shows
  void Say(const QString& text, bool warn = false);
  void ApplyBoard();
  void OnBoardChanged();
  void OnViewsChanged();
  void OnResult();
  void OnCalibrationFinished(const QString& failure);
  void OnLiveBoard();
  void OnAutoCapture();
  void UpdateImageOverlays();  // the heat map and the residual arrows over the image view
  void ShowSelected();
  void DeleteSelected();
  void Flash();
  void UpdateButtons();

  Workbench bench_;
  IntrinsicsController* controller_ = nullptr;
  ViewTableModel* model_views_ = nullptr;
  bool active_ = false;
  QLabel *source_title_ = nullptr, *source_ = nullptr;
  QPushButton* open_ = nullptr;
  QCheckBox* detect_live_ = nullptr;
  QCheckBox* auto_capture_ = nullptr;
  QLabel* auto_status_ = nullptr;
  QLabel* live_status_ = nullptr;
  QLabel *kind_label_ = nullptr, *size_label_ = nullptr, *square_label_ = nullptr, *marker_label_ = nullptr;
  QComboBox* kind_ = nullptr;
  QSpinBox *cols_ = nullptr, *rows_ = nullptr;
  QDoubleSpinBox *square_ = nullptr, *marker_ = nullptr;
  QComboBox* dictionary_ = nullptr;
  QPushButton* capture_ = nullptr;
  QLabel* count_ = nullptr;
  QTableView* table_ = nullptr;
  QPushButton* delete_ = nullptr;
  QPushButton* clear_ = nullptr;
  QLabel* preview_ = nullptr;
  QLabel* coverage_title_ = nullptr;
  CoverageGrid* grid_ = nullptr;
  std::array<QLabel*, 4> bar_labels_{};
  std::array<QProgressBar*, 4> bars_{};
  QLabel* hint_ = nullptr;
  QLabel* model_label_ = nullptr;
  QComboBox* model_ = nullptr;
  QCheckBox *fix_aspect_ = nullptr, *zero_tangential_ = nullptr;
  QPushButton *calibrate_ = nullptr, *cancel_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QLabel* summary_ = nullptr;
  QLabel* warnings_ = nullptr;
  QTableWidget* parameters_ = nullptr;
  QLabel* errors_title_ = nullptr;
  plots::BarPlot* errors_ = nullptr;
  QLabel* difference_ = nullptr;
  QPushButton *save_ = nullptr, *export_ros_ = nullptr;
  QCheckBox* undistort_ = nullptr;
  QCheckBox* heat_map_ = nullptr;
  QLabel* heat_scale_ = nullptr;
  QPointer<UncertaintyOverlay> heat_overlay_;  // a child of the image view
  QCheckBox* residuals_ = nullptr;
  QLabel* message_ = nullptr;
  QShortcut* c_key_ = nullptr;
  std::vector<int> bar_ids_;  // the views of the error bars, in bar order
};

}  // namespace sv::widgets
