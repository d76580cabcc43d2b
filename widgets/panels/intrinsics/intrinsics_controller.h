#pragma once
// IntrinsicsController: the logic of the Intrinsics panel (intrinsic calibration in the GUI, live
// or from a folder of images), testable without a window. It keeps
//  - the board (kind, grid, square and marker size) and the captured views, with their undo
//    history (a capture, a folder's views, a deletion, a board change are one step each);
//  - detection off the UI thread: the images of a folder on a BackgroundJob (each found board a
//    captured view), the live frames on a LiveBoardDetector (drawn over the image: corners, their
//    order, the board's outline); a capture takes the live frame's detection;
//  - auto-capture (off by default): while live detection runs, a view is taken by itself when the
//    board has been still for a moment and the view is new (auto_capture.h);
//  - the coverage of the image by the views' corners (grid and ROS's X / Y / size / skew) and a
//    plain hint of what is missing;
//  - the calibration on a BackgroundJob with progress and Cancel (a cancel or a failure leaves the
//    previous result as it was), its result with every parameter's standard deviation, the views'
//    errors, and the difference from the camera loaded in the live view;
//  - saving the camera file and exporting ROS camera_info (both atomic); a saved camera is handed
//    to the live pipeline at once.
#include <QElapsedTimer>
#include <QImage>
#include <QObject>
#include <QPointer>
#include <QString>
#include <QStringList>
#include <QUndoStack>
#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include "calibration/board.h"
#include "calibration/camera_difference.h"
#include "calibration/coverage.h"
#include "calibration/intrinsic_calibration.h"
#include "vision/pipeline/overlay.h"
#include "widgets/live/live_controller.h"
#include "widgets/panels/intrinsics/auto_capture.h"
#include "widgets/panels/intrinsics/live_board_detector.h"
#include "widgets/core/background_job.h"

namespace sv::widgets {

// One captured view: the board points found in it and its image.
struct CapturedView {
  int id = 0;                    // unique in the controller's life
  calibration::BoardView view;   // its name is unique among the captured views
  cv::Mat grey;                  // 8-bit grey image (ChArUco corners are located again in it)
  QImage thumbnail;              // kThumbPx wide, the points drawn
  QString input;                 // the live input or folder it came from
  std::optional<int64_t> frame_index;  // its frame in that input (for showing it)
};
using CapturedViewPtr = std::shared_ptr<const CapturedView>;

// The last calibration's outcome.
struct IntrinsicsResult {
  explicit IntrinsicsResult(calibration::IntrinsicCalibration c) : calibration(std::move(c)) {}
  calibration::IntrinsicCalibration calibration;
  std::vector<int> view_ids;  // parallel to calibration.view_names: the captured views' ids
  std::optional<calibration::CameraDifference> difference;  // from the camera loaded at the time
  double seconds = 0.0;
  // The projection uncertainty (calibration.uncertainty) as a translucent heat map of the image
  // (at most kHeatMaxPx wide, the image's aspect), made in the calibration job: 0 px transparent
  // blue through green and yellow to red at uncertainty_scale_px and above; undefined pixels clear.
  QImage uncertainty_heat;
  double uncertainty_scale_px = 0.0;
};

class IntrinsicsController : public QObject {
  Q_OBJECT

 public:
  static constexpr int kThumbPx = 96;
  static constexpr int kHeatMaxPx = 640;
  static constexpr double kResidualScale = 20.0;  // the residual arrows' length per px of residual

  explicit IntrinsicsController(LiveController* live, QObject* parent = nullptr);
  ~IntrinsicsController() override;

  // The board. Changing it with views captured drops them (one undo step with the change).
  const calibration::BoardSpec& board() const { return board_; }
  QString SetBoard(const calibration::BoardSpec& board);  // "" or why not (translated)

  // Calibration settings (the board is taken from board()).
  calibration::IntrinsicOptions& options() { return options_; }
  const calibration::IntrinsicOptions& options() const { return options_; }

  // Captured views.
  const std::vector<CapturedViewPtr>& views() const { return views_; }
  const CapturedView* Find(int id) const;
  int IndexOf(int id) const;  // -1 when absent
  std::optional<cv::Size> image_size() const;
  QUndoStack* undo_stack() { return &undo_; }
  void Remove(const std::vector<int>& ids);  // one undo step
  void Clear();

  // A folder's images (natural name order) or a list of files, detected on a worker thread; every
  // view with the board becomes a captured view (one undo step), the rest are listed in
  // load_rejected(). "" or why not (no images, a job running).
  QString LoadFolder(const std::filesystem::path& folder);
  QString LoadFiles(const std::vector<std::filesystem::path>& files, const QString& input = {});
  bool loading() const { return load_job_.running(); }
  void CancelLoading() { load_job_.Cancel(); }
  BackgroundJob& load_job() { return load_job_; }
  const std::vector<calibration::RejectedView>& load_rejected() const { return load_rejected_; }

  // Live detection: while on, every new frame of the live view is handed to the detector.
  void SetLiveDetection(bool on);
  bool live_detection() const { return live_detection_; }
  std::shared_ptr<const LiveBoard> live_board() const { return detector_.latest(); }
  LiveBoardDetector& detector() { return detector_; }
  // Captures the live frame's board: at once when its detection is there, else when it arrives.
  // "" or why not (no frame, no board in it, another image size).
  QString Capture();
  bool capture_pending() const { return capture_pending_; }
  // Auto-capture: every live detection is judged (auto_capture.h) and a still, new view taken.
  void SetAutoCapture(bool on);
  bool auto_capture() const { return auto_capture_on_; }
  void SetAutoCaptureOptions(const AutoCaptureOptions& options) { auto_capture_.SetOptions(options); }
  const AutoCaptureOptions& auto_capture_options() const { return auto_capture_.options(); }
  const AutoCaptureDecision& auto_capture_state() const { return auto_capture_.last(); }
  int auto_captures() const { return auto_captures_; }  // views auto-capture has taken
  const std::shared_ptr<const LiveFrame>& auto_judged_frame() const { return auto_last_frame_; }  // judged last

  // What is drawn over a live frame: its board (corners in order, outline) when found, and with
  // show_residuals() the last calibration's residuals of all views as arrows (kResidualScale x,
  // from each measured corner towards where the calibration projects it).
  std::vector<vision::OverlayShape> Overlay(const LiveFrame& f) const;
  void SetShowResiduals(bool on) { show_residuals_ = on; }
  bool show_residuals() const { return show_residuals_; }
  std::vector<vision::OverlayShape> ResidualArrows(cv::Size frame) const;

  // The heat map's colour of an uncertainty, `scale_px` the top of the scale (alpha included).
  static QRgb HeatColour(double sigma_px, double scale_px);

  // Coverage of the captured views, and what to do next (translated lines).
  const calibration::Coverage& coverage() const { return coverage_; }
  QStringList CoverageHints() const;

  // Calibration.
  QString Calibrate();  // "" or why not (too few views, options, a job running)
  void Cancel() { calibration_job_.Cancel(); }
  bool calibrating() const { return calibration_job_.running(); }
  BackgroundJob& calibration_job() { return calibration_job_; }
  const std::optional<IntrinsicsResult>& result() const { return result_; }
  // The last calibration's RMS of a captured view, px (nullopt: not in it).
  std::optional<double> ViewRms(int id) const;
  // The last calibration's warnings (undetermined parameters, the simpler model), translated.
  QStringList Warnings() const;

  // Files: "" or why not (translated). Saving the camera file hands the camera to the live view.
  QString SaveCamera(const std::filesystem::path& path);
  QString ExportRosCameraInfo(const std::filesystem::path& path);
  const std::filesystem::path& saved_path() const { return saved_path_; }

  static QString ModelTitle(calibration::IntrinsicModel model);

 signals:
  void ViewsChanged();
  void BoardChanged();
  void LiveBoardChanged();
  void Captured(int count);  // a capture (the count of views after it)
  void AutoCaptureJudged();  // auto_capture_state() changed
  void LoadProgress();
  void LoadFinished(QString summary);
  void CalibrationStarted();
  void CalibrationProgress();
  void CalibrationFinished(QString failure);  // empty on success
  void ResultChanged();
  void Message(QString text, bool warn);

 private:
  struct State {
    calibration::BoardSpec board;
    std::vector<CapturedViewPtr> views;
  };
  class StateCommand;
  void Apply(const State& state);
  void Push(State next, const QString& text);
  void OnFrame();
  void OnDetected();
  void JudgeAutoCapture(const std::shared_ptr<const LiveBoard>& board);
  QString CaptureFrom(const LiveBoard& board);
  void OnLoaded();
  void OnCalibrated();
  std::string UniqueName(const std::string& name, const std::vector<CapturedViewPtr>& more = {}) const;
  CapturedViewPtr MakeView(calibration::BoardView view, cv::Mat grey, QString input, std::optional<int64_t> frame_index);

  QPointer<LiveController> live_;
  calibration::BoardSpec board_;
  calibration::IntrinsicOptions options_;
  std::vector<CapturedViewPtr> views_;
  int next_id_ = 1;
  QUndoStack undo_;
  calibration::Coverage coverage_;
  BackgroundJob load_job_;
  struct LoadOutcome;
  std::shared_ptr<LoadOutcome> load_outcome_;
  std::vector<calibration::RejectedView> load_rejected_;
  LiveBoardDetector detector_;
  bool live_detection_ = false;
  bool capture_pending_ = false;
  uint64_t capture_sequence_ = 0;  // the live frame a pending capture was asked on
  AutoCapture auto_capture_;
  bool auto_capture_on_ = false;
  bool show_residuals_ = false;
  int auto_captures_ = 0;
  std::shared_ptr<const LiveFrame> auto_last_frame_;  // the frame judged last
  QElapsedTimer clock_;
  BackgroundJob calibration_job_;
  struct CalibrationOutcome;
  std::shared_ptr<CalibrationOutcome> calibration_outcome_;
  std::optional<IntrinsicsResult> result_;
  std::filesystem::path saved_path_;
};

}  // namespace sv::widgets
