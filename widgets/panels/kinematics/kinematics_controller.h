#pragma once
// KinematicsController: the logic of the Kinematics panel (kinematic calibration by clicks, the
// paper's "Camera Calibration"), testable without a window. It keeps
//  - the robot config (description and offsets; the recording's robot.yaml unless the user opens
//    another), the field's dimensions (KidSize, or a field file) and their named features, and the
//    robot's pose on the field (typed, dragged, a preset, or the frame's own when it has one);
//  - the correspondences (Correspondences) with their undo history: a click in the image starts one
//    (the frame is paused, its T_ego_torso and head angles kept), a finer click may move it, a click
//    on the field completes it, snapped to the nearest feature within the snap radius;
//  - the solve: hill-climbing or Ceres over the correspondences on a worker thread (BackgroundJob)
//    with progress, Cancel and the RMS of every iteration; or the automatic calibration from the
//    recording's field lines; the result with standard deviations and the worst correspondence;
//  - what is drawn over every frame: the field projected with the offsets before (the start) and
//    after (the result) the solve, this frame's clicks and their residuals.
// Files: the correspondence file (import, export), the offsets into a robot config; all atomic.
#include <QObject>
#include <QPointF>
#include <QPointer>
#include <QString>
#include <QUndoStack>
#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include "calibration/kinematic_calibration.h"
#include "calibration/line_calibration.h"
#include "vision/camera/camera_model.h"
#include "vision/geometry/field_features.h"
#include "vision/geometry/robot_config.h"
#include "vision/pipeline/overlay.h"
#include "widgets/live/live_controller.h"
#include "widgets/live/live_frame.h"
#include "widgets/core/background_job.h"
#include "widgets/panels/kinematics/correspondences.h"

namespace sv::widgets {

// The first click of a correspondence, waiting for its field point.
struct PendingClick {
  Eigen::Vector2d pixel{0, 0};
  int64_t frame_index = 0;
  std::string frame_name;
  Eigen::Isometry3d ego_from_torso = Eigen::Isometry3d::Identity();
  double head_yaw_rad = 0.0, head_pitch_rad = 0.0;
  std::optional<vision::FieldPose> frame_pose;  // the frame's own pose on the field, if it has one
};

// The last solve's outcome.
struct KinematicResult {
  enum class Source { kClicks, kFieldLines };
  Source source = Source::kClicks;
  vision::KinematicOffset offset;
  double focal_scale = 1.0;
  std::optional<calibration::KinematicCalibration> clicks;  // source kClicks
  std::optional<calibration::LineCalibration> lines;        // source kFieldLines
  int line_frames = 0;                                      // frames the line calibration used
};

class KinematicsController : public QObject {
  Q_OBJECT

 public:
  explicit KinematicsController(LiveController* live, QObject* parent = nullptr);
  ~KinematicsController() override;

  // Robot, field, pose.
  const vision::RobotConfig& robot() const { return robot_; }
  const std::filesystem::path& robot_path() const { return robot_path_; }
  QString OpenRobotConfig(const std::filesystem::path& path);  // "" or why not (translated)
  const vision::FieldDimensions& field() const { return field_; }
  const std::filesystem::path& field_path() const { return field_path_; }
  const std::vector<vision::FieldFeature>& features() const { return features_; }
  QString OpenFieldFile(const std::filesystem::path& path);
  const vision::FieldPose& pose() const { return pose_; }
  void SetPose(const vision::FieldPose& pose);  // a user's edit: stops following the frame's pose
  bool follow_frame_pose() const { return follow_frame_pose_; }
  void SetFollowFramePose(bool follow);
  double snap_radius_m() const { return snap_radius_m_; }
  void SetSnapRadius(double radius_m) { snap_radius_m_ = radius_m; }

  // Correspondences.
  const Correspondences& correspondences() const { return correspondences_; }
  // After the last result: each correspondence's residual at its offsets, px (nullopt: none, or
  // the point cannot be imaged there), and the row of the largest.
  const std::vector<std::optional<double>>& residuals() const { return residuals_; }
  int worst_row() const;
  QUndoStack* undo_stack() { return &undo_; }
  const std::optional<PendingClick>& pending() const { return pending_; }
  // The first click, on frame `f` at a frame pixel; pauses the live view. "" or why not.
  QString Begin(const LiveFrame& f, const Eigen::Vector2d& pixel);
  void Refine(const Eigen::Vector2d& pixel);  // moves the pending click (the magnifier's finer click)
  void CancelPending();
  // The second click, at a field point (field frame): snapped to a feature within the snap radius.
  // The new row, or -1 (no pending click).
  int Complete(const Eigen::Vector2d& field_m);
  void Remove(std::vector<int> rows);  // one undo step
  void Edit(int row, Correspondence c);
  void Clear();
  // Seeks the live view to the row's frame; false when it has none or the source cannot seek.
  bool JumpTo(int row);

  // Solving.
  calibration::KinematicOptions& options() { return options_; }  // start offsets are filled in by Solve
  const vision::KinematicOffset& start() const { return start_; }
  void SetStart(const vision::KinematicOffset& start);
  bool busy() const { return job_.running(); }
  BackgroundJob& job() { return job_; }
  // Starts the solve over the correspondences; "" or why not (too few, options, a job running).
  QString Solve();
  // Starts the automatic calibration from the loaded recording's field lines.
  QString SolveFromLines();
  void Cancel() { job_.Cancel(); }
  const std::optional<KinematicResult>& result() const { return result_; }
  void UseResultAsStart();
  // (iteration, RMS px) of the running or last clicked solve.
  const std::vector<QPointF>& rms_history() const { return rms_history_; }

  // Overlay: the field at the start and result offsets, togglable; this frame's clicks.
  bool show_before() const { return show_before_; }
  bool show_after() const { return show_after_; }
  void SetShowBefore(bool on);
  void SetShowAfter(bool on);
  std::vector<vision::OverlayShape> Overlay(const LiveFrame& f) const;
  // The pose the overlay and a new correspondence use for a frame.
  vision::FieldPose PoseFor(const LiveFrame& f) const;
  // The camera of a frame: the pipeline's, else (a frame the pipeline refused) the recording's;
  // nullptr when there is none or only the uncalibrated stand-in.
  const vision::CameraModel* CameraFor(const LiveFrame& f) const;

  // Files. Each returns "" or why not (translated). Import replaces the correspondences (one undo
  // step) and loads the file's camera and robot; export writes the file's camera and robot paths
  // relative to its folder (writing the camera, or the start offsets as a robot config, beside it
  // when they have no file of their own that says the same).
  QString Import(const std::filesystem::path& path);
  QString Export(const std::filesystem::path& path);
  QString SaveOffsets(const std::filesystem::path& path);  // the result (else the start) into a robot config
  bool correspondences_modified() const { return !undo_.isClean(); }
  bool offsets_unsaved() const;
  const std::filesystem::path& samples_path() const { return samples_path_; }
  // The camera of the correspondences (the frames'), and its file when known.
  const std::optional<vision::CameraModel>& camera() const { return camera_; }

  // The name shown for a correspondence (its feature's, translated) and a feature.
  static QString FeatureTitle(const vision::FieldFeature& f);
  static QString RowTitle(const Correspondence& c);

 signals:
  void RowsInserted(int first, int last);
  void RowsRemoved(int first, int last);
  void RowChanged(int row);
  void RowsReset();
  void ResidualsChanged();
  void PendingChanged();
  void PoseChanged();
  void RobotChanged();
  void FieldChanged();
  void StartChanged();
  void JobStarted();
  void JobProgress();
  void JobFinished(QString failure);  // empty on success
  void ResultChanged();
  void ModifiedChanged();
  void OverlayChanged();
  void Message(QString text, bool warn);

 private:
  void OnInput();
  void OnFrame();
  void OnJobFinished();
  void UpdateResiduals();
  void InsertRows(int at, std::vector<Correspondence> rows);
  void RemoveRows(const std::vector<int>& sorted_rows);
  void ReplaceAll(Correspondences next);
  void SetResult(std::optional<KinematicResult> result);

  QPointer<LiveController> live_;  // guarded: the main window destroys it before its panels
  vision::RobotConfig robot_;
  std::filesystem::path robot_path_;
  bool robot_chosen_ = false;  // opened by the user: kept when the input changes
  std::optional<vision::CameraModel> camera_;
  std::filesystem::path camera_path_;
  std::filesystem::path recording_folder_;  // the open input, when it is a recording
  std::optional<vision::CameraModel> recording_camera_;  // its camera.yaml
  vision::FieldDimensions field_;
  std::filesystem::path field_path_;
  std::vector<vision::FieldFeature> features_;
  vision::FieldPose pose_;
  bool follow_frame_pose_ = true;
  double snap_radius_m_ = 0.3;
  Correspondences correspondences_;
  std::vector<std::optional<double>> residuals_;
  QUndoStack undo_;
  std::optional<PendingClick> pending_;
  calibration::KinematicOptions options_;
  vision::KinematicOffset start_;
  std::optional<KinematicResult> result_;
  std::optional<vision::CameraModel> result_camera_;  // camera_ with the result's focal scale
  std::vector<QPointF> rms_history_;
  BackgroundJob job_;
  // What the running job writes (read on JobFinished).
  struct JobOutcome;
  std::shared_ptr<JobOutcome> outcome_;
  std::filesystem::path samples_path_;
  bool show_before_ = true, show_after_ = true;
};

}  // namespace sv::widgets
