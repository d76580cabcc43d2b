#include "widgets/panels/kinematics/kinematics_controller.h"

#include <QUndoCommand>
#include <algorithm>
#include <functional>

#include "calibration/correspondence_file.h"
#include "calibration/kinematic_residual.h"
#include "calibration/recording_line_frames.h"
#include "vision/camera/camera_file.h"
#include "vision/geometry/field_file.h"
#include "vision/io/recording.h"
#include "widgets/core/error_text.h"
#include "widgets/live/live_controller.h"
#include "widgets/panels/kinematics/field_projection.h"

namespace sv::widgets {
namespace fs = std::filesystem;

struct KinematicsController::JobOutcome {
  KinematicResult::Source source = KinematicResult::Source::kClicks;
  std::optional<vision::Result<calibration::KinematicCalibration>> clicks;
  std::optional<vision::Result<calibration::LineCalibration>> lines;
  int line_frames = 0;
  std::optional<vision::CameraModel> camera;  // the recording's (line calibration)
};

namespace {

// An undo step from two functions.
class LambdaCommand : public QUndoCommand {
 public:
  LambdaCommand(const QString& text, std::function<void()> redo, std::function<void()> undo)
      : QUndoCommand(text), redo_(std::move(redo)), undo_(std::move(undo)) {}
  void redo() override { redo_(); }
  void undo() override { undo_(); }

 private:
  std::function<void()> redo_, undo_;
};

// Colours of the overlay (BGR): the field at the start offsets, at the result, the clicks.
const cv::Scalar kBefore(60, 60, 255);
const cv::Scalar kAfter(255, 200, 0);
const cv::Scalar kClick(0, 255, 255);
const cv::Scalar kWorst(0, 0, 255);

bool SameOffset(const vision::KinematicOffset& a, const vision::KinematicOffset& b) {
  return a.translation_m == b.translation_m && a.rotation_rad == b.rotation_rad;
}

Eigen::Isometry3d EgoFromTorsoOf(const vision::Frame& f) {
  if (f.ego_from_torso) return *f.ego_from_torso;
  const vision::KinematicState& k = *f.kinematics;
  return vision::EgoFromTorso(k.torso_roll_rad, k.torso_pitch_rad, k.torso_height_m);
}

// `path` relative to `dir` where that works, else absolute.
fs::path RelativeTo(const fs::path& path, const fs::path& dir) {
  std::error_code ec;
  const fs::path abs = fs::absolute(path, ec);
  if (ec) return path;
  const fs::path rel = fs::relative(abs, fs::absolute(dir, ec), ec);
  return ec || rel.empty() ? abs : rel;
}

}  // namespace

KinematicsController::KinematicsController(LiveController* live, QObject* parent)
    : QObject(parent), live_(live), features_(vision::FieldFeatures(field_)) {
  start_ = robot_.offset;
  connect(live_, &LiveController::InputChanged, this, &KinematicsController::OnInput);
  connect(live_, &LiveController::FrameChanged, this, &KinematicsController::OnFrame);
  connect(&job_, &BackgroundJob::Progress, this, [this] {
    for (const QPointF& p : job_.TakeIterations()) rms_history_.push_back(p);
    emit JobProgress();
  });
  connect(&job_, &BackgroundJob::Finished, this, &KinematicsController::OnJobFinished);
  connect(&undo_, &QUndoStack::cleanChanged, this, [this] { emit ModifiedChanged(); });
  OnInput();
}

KinematicsController::~KinematicsController() = default;

QString KinematicsController::FeatureTitle(const vision::FieldFeature& f) {
  using K = vision::FieldFeatureKind;
  QString t;
  switch (f.kind) {
    case K::kCentreMark: t = tr("Centre mark"); break;
    case K::kPenaltyMark: t = tr("Penalty mark"); break;
    case K::kCorner: t = tr("Corner"); break;
    case K::kGoalAreaCorner: t = tr("Goal area corner"); break;
    case K::kGoalAreaT: t = tr("Goal area meets goal line"); break;
    case K::kHalfwayT: t = tr("Halfway line meets touch line"); break;
    case K::kCircleCrossing: t = tr("Centre circle crosses halfway line"); break;
    case K::kGoalPostBase: t = tr("Goal post base"); break;
  }
  if (f.end == vision::FieldEnd::kOwn) t += tr(", own half");
  if (f.end == vision::FieldEnd::kOpponent) t += tr(", opponent half");
  if (f.side == vision::FieldSide::kLeft) t += tr(", left");
  if (f.side == vision::FieldSide::kRight) t += tr(", right");
  return t;
}

QString KinematicsController::RowTitle(const Correspondence& c) {
  if (c.feature) return FeatureTitle(*c.feature);
  return QString::fromStdString(c.name);
}

// ---- inputs, robot, field, pose ----

void KinematicsController::OnInput() {
  if (!live_) return;
  const fs::path input = live_->input().toStdString();
  recording_folder_.clear();
  recording_camera_.reset();
  if (input.empty() || !vision::IsRecordingFolder(input)) return;
  recording_folder_ = input;
  if (auto camera = vision::ReadCameraFile(input / "camera.yaml")) recording_camera_ = camera->camera;
  if (!robot_chosen_) {
    auto robot = vision::ReadRobotConfig(input / "robot.yaml");
    if (robot) {
      robot_ = robot.value();
      robot_path_ = input / "robot.yaml";
      start_ = robot_.offset;
      emit RobotChanged();
      emit StartChanged();
    }
  }
  if (correspondences_.empty()) {
    camera_path_ = input / "camera.yaml";
    camera_.reset();
  }
  // Correspondences kept with the recording come back with it, and are solved at once.
  const fs::path kept = input / "kinematic_samples.json";
  if (correspondences_.empty() && fs::exists(kept)) {
    if (const QString why = Import(kept); !why.isEmpty()) emit Message(why, true);
    else if (const QString not_solved = Solve(); !not_solved.isEmpty()) emit Message(not_solved, true);
  }
  UpdateResiduals();
  emit OverlayChanged();
}

void KinematicsController::OnFrame() {
  const auto f = live_ ? live_->current() : nullptr;
  if (!f || !follow_frame_pose_ || !f->frame.robot_pose) return;
  const vision::FieldPose& p = *f->frame.robot_pose;
  if (p.x_m == pose_.x_m && p.y_m == pose_.y_m && p.theta_rad == pose_.theta_rad) return;
  pose_ = p;
  emit PoseChanged();
}

QString KinematicsController::OpenRobotConfig(const fs::path& path) {
  auto robot = vision::ReadRobotConfig(path);
  if (!robot) return ErrorText(robot);
  robot_ = robot.value();
  robot_path_ = path;
  robot_chosen_ = true;
  start_ = robot_.offset;
  UpdateResiduals();
  emit RobotChanged();
  emit StartChanged();
  emit OverlayChanged();
  return {};
}

QString KinematicsController::OpenFieldFile(const fs::path& path) {
  auto field = vision::ReadFieldFile(path);
  if (!field) return ErrorText(field);
  field_ = field.value();
  field_path_ = path;
  features_ = vision::FieldFeatures(field_);
  emit FieldChanged();
  emit OverlayChanged();
  return {};
}

void KinematicsController::SetPose(const vision::FieldPose& pose) {
  follow_frame_pose_ = false;
  pose_ = pose;
  emit PoseChanged();
  emit OverlayChanged();
}

void KinematicsController::SetFollowFramePose(bool follow) {
  if (follow == follow_frame_pose_) return;
  follow_frame_pose_ = follow;
  OnFrame();
  emit PoseChanged();
  emit OverlayChanged();
}

const vision::CameraModel* KinematicsController::CameraFor(const LiveFrame& f) const {
  if (f.camera && !f.stand_in) return &f.camera->model();
  if (!f.camera && recording_camera_ && recording_camera_->image_size() == f.frame.bgr.size()) return &*recording_camera_;
  return nullptr;
}

vision::FieldPose KinematicsController::PoseFor(const LiveFrame& f) const {
  return follow_frame_pose_ && f.frame.robot_pose ? *f.frame.robot_pose : pose_;
}

// ---- correspondences ----

QString KinematicsController::Begin(const LiveFrame& f, const Eigen::Vector2d& pixel) {
  const vision::CameraModel* camera = CameraFor(f);
  if (!camera) return tr("This frame has no calibrated camera: open the camera file first.");
  if (!f.frame.kinematics) return tr("This frame has no kinematics (head angles, IMU), so its clicks cannot calibrate the offsets.");
  const vision::CameraModel& model = *camera;
  if (camera_ && !correspondences_.empty() && camera_->image_size() != model.image_size())
    return tr("This frame's camera (%1x%2) is not the one of the other correspondences (%3x%4).")
        .arg(model.width())
        .arg(model.height())
        .arg(camera_->width())
        .arg(camera_->height());
  if (!camera_ || correspondences_.empty()) camera_ = model;
  if (live_ && live_->status().playing) live_->Pause();
  PendingClick p;
  p.pixel = pixel;
  p.frame_index = f.frame.index;
  p.frame_name = f.frame.name;
  p.ego_from_torso = EgoFromTorsoOf(f.frame);
  p.head_yaw_rad = f.frame.kinematics->head_yaw_rad;
  p.head_pitch_rad = f.frame.kinematics->head_pitch_rad;
  p.frame_pose = f.frame.robot_pose;
  pending_ = p;
  emit PendingChanged();
  emit OverlayChanged();
  return {};
}

void KinematicsController::Refine(const Eigen::Vector2d& pixel) {
  if (!pending_) return;
  pending_->pixel = pixel;
  emit PendingChanged();
  emit OverlayChanged();
}

void KinematicsController::CancelPending() {
  if (!pending_) return;
  pending_.reset();
  emit PendingChanged();
  emit OverlayChanged();
}

int KinematicsController::Complete(const Eigen::Vector2d& field_m) {
  if (!pending_) return -1;
  Correspondence c;
  c.feature = vision::SnapToFeature(features_, field_m, snap_radius_m_);
  c.field_m = c.feature ? c.feature->position_m : field_m;
  c.name = c.feature ? c.feature->name()
                     : "(" + QString::number(field_m.x(), 'f', 2).toStdString() + ", " +
                           QString::number(field_m.y(), 'f', 2).toStdString() + ")";
  c.frame_index = pending_->frame_index;
  c.frame_name = pending_->frame_name;
  c.pixel = pending_->pixel;
  c.robot_pose = follow_frame_pose_ && pending_->frame_pose ? *pending_->frame_pose : pose_;
  c.ego_from_torso = pending_->ego_from_torso;
  c.head_yaw_rad = pending_->head_yaw_rad;
  c.head_pitch_rad = pending_->head_pitch_rad;
  pending_.reset();
  const int row = static_cast<int>(correspondences_.size());
  undo_.push(new LambdaCommand(
      tr("add %1").arg(RowTitle(c)), [this, row, c] { InsertRows(row, {c}); }, [this, row] { RemoveRows({row}); }));
  emit PendingChanged();
  return row;
}

void KinematicsController::Remove(std::vector<int> rows) {
  std::sort(rows.begin(), rows.end());
  rows.erase(std::unique(rows.begin(), rows.end()), rows.end());
  rows.erase(std::remove_if(rows.begin(), rows.end(), [&](int r) { return r < 0 || r >= static_cast<int>(correspondences_.size()); }),
             rows.end());
  if (rows.empty()) return;
  std::vector<Correspondence> removed;
  for (const int r : rows) removed.push_back(correspondences_[static_cast<size_t>(r)]);
  const QString text = rows.size() == 1 ? tr("delete %1").arg(RowTitle(removed[0])) : tr("delete %n correspondences", nullptr, static_cast<int>(rows.size()));
  undo_.push(new LambdaCommand(
      text, [this, rows] { RemoveRows(rows); },
      [this, rows, removed] {
        for (size_t i = 0; i < rows.size(); ++i) InsertRows(rows[i], {removed[i]});
      }));
}

void KinematicsController::Edit(int row, Correspondence c) {
  if (row < 0 || row >= static_cast<int>(correspondences_.size())) return;
  const Correspondence before = correspondences_[static_cast<size_t>(row)];
  auto set = [this, row](const Correspondence& v) {
    correspondences_.Replace(static_cast<size_t>(row), v);
    UpdateResiduals();
    emit RowChanged(row);
    emit OverlayChanged();
  };
  undo_.push(new LambdaCommand(tr("edit %1").arg(RowTitle(c)), [set, c] { set(c); }, [set, before] { set(before); }));
}

void KinematicsController::Clear() {
  if (correspondences_.empty()) return;
  const Correspondences before = correspondences_;
  undo_.push(new LambdaCommand(tr("clear the correspondences"), [this] { ReplaceAll({}); }, [this, before] { ReplaceAll(before); }));
}

bool KinematicsController::JumpTo(int row) {
  if (row < 0 || row >= static_cast<int>(correspondences_.size())) return false;
  const int64_t frame = correspondences_[static_cast<size_t>(row)].frame_index;
  if (frame < 0 || !live_ || !live_->seekable()) return false;
  live_->Pause();
  live_->Seek(frame);
  return true;
}

void KinematicsController::InsertRows(int at, std::vector<Correspondence> rows) {
  for (size_t i = 0; i < rows.size(); ++i) correspondences_.Insert(static_cast<size_t>(at) + i, std::move(rows[i]));
  residuals_.insert(residuals_.begin() + at, rows.size(), std::nullopt);
  emit RowsInserted(at, at + static_cast<int>(rows.size()) - 1);
  UpdateResiduals();
  emit OverlayChanged();
}

void KinematicsController::RemoveRows(const std::vector<int>& sorted_rows) {
  for (auto it = sorted_rows.rbegin(); it != sorted_rows.rend(); ++it) {
    correspondences_.Remove(static_cast<size_t>(*it));
    residuals_.erase(residuals_.begin() + *it);
    emit RowsRemoved(*it, *it);
  }
  UpdateResiduals();
  emit OverlayChanged();
}

void KinematicsController::ReplaceAll(Correspondences next) {
  correspondences_ = std::move(next);
  residuals_.assign(correspondences_.size(), std::nullopt);
  emit RowsReset();
  UpdateResiduals();
  emit OverlayChanged();
}

void KinematicsController::UpdateResiduals() {
  residuals_.assign(correspondences_.size(), std::nullopt);
  if (result_ && camera_) {
    const std::vector<calibration::KinematicSample> samples = correspondences_.Samples(robot_.description);
    for (size_t i = 0; i < samples.size(); ++i) {
      Eigen::Vector2d e;
      if (calibration::KinematicResidual(*camera_, samples[i]).Evaluate(result_->offset, e, result_->focal_scale))
        residuals_[i] = e.norm();
    }
  }
  emit ResidualsChanged();
}

int KinematicsController::worst_row() const {
  int worst = -1;
  for (size_t i = 0; i < residuals_.size(); ++i)
    if (residuals_[i] && (worst < 0 || *residuals_[i] > *residuals_[static_cast<size_t>(worst)])) worst = static_cast<int>(i);
  return worst;
}

// ---- solving ----

void KinematicsController::SetStart(const vision::KinematicOffset& start) {
  start_ = start;
  emit StartChanged();
  emit OverlayChanged();
}

QString KinematicsController::Solve() {
  if (job_.running()) return tr("A solve is running.");
  if (!camera_) return tr("No correspondences yet: click a point in the image, then its place on the field.");
  options_.initial = start_;
  std::string why;
  if (!options_.Check(&why)) return tr("The solver options are not valid: %1").arg(QString::fromStdString(why));
  const vision::CameraModel camera = *camera_;
  const std::vector<calibration::KinematicSample> samples = correspondences_.Samples(robot_.description);
  const calibration::KinematicOptions options = options_;
  auto outcome = std::make_shared<JobOutcome>();
  outcome->source = KinematicResult::Source::kClicks;
  outcome_ = outcome;
  rms_history_.clear();
  job_.Start([outcome, camera, samples, options](const calibration::JobCallbacks& callbacks,
                                                 const calibration::KinematicIterationCallback& on_iteration) {
    outcome->clicks = calibration::CalibrateKinematics(camera, samples, options, callbacks, on_iteration);
  });
  emit JobStarted();
  return {};
}

QString KinematicsController::SolveFromLines() {
  if (job_.running()) return tr("A solve is running.");
  if (recording_folder_.empty() || !live_) return tr("Calibration from field lines needs a recording with the robot's pose on the field.");
  const fs::path folder = recording_folder_;
  const vision::RobotDescription robot = robot_.description;
  const vision::PipelineConfig config = live_->config();
  calibration::LineCalibrationOptions options;
  options.field = field_;
  options.initial = start_;
  options.model_line_edges = true;  // the segments are Canny/Hough edges of the painted lines (as calibrate-lines)
  auto outcome = std::make_shared<JobOutcome>();
  outcome->source = KinematicResult::Source::kFieldLines;
  outcome_ = outcome;
  rms_history_.clear();
  job_.Start([outcome, folder, robot, config, options](const calibration::JobCallbacks& callbacks,
                                                      const calibration::KinematicIterationCallback&) {
    auto recording = vision::ReadRecording(folder);
    if (!recording) {
      outcome->lines = recording.failure();
      return;
    }
    calibration::JobCallbacks detecting = callbacks;
    detecting.progress = [&callbacks](double f, const std::string& stage) { callbacks.Report(0.8 * f, stage); };
    auto frames = calibration::LineFramesFromRecording(recording.value(), robot, config, 0, INT64_MAX, detecting);
    if (!frames) {
      outcome->lines = frames.failure();
      return;
    }
    calibration::JobCallbacks solving = callbacks;
    solving.progress = [&callbacks](double f, const std::string& stage) { callbacks.Report(0.8 + 0.2 * f, stage); };
    outcome->line_frames = static_cast<int>(frames->frames.size());
    outcome->camera = recording->camera;
    outcome->lines = calibration::CalibrateKinematicsFromLines(recording->camera, frames->frames, options, solving);
  });
  emit JobStarted();
  return {};
}

void KinematicsController::OnJobFinished() {
  for (const QPointF& p : job_.TakeIterations()) rms_history_.push_back(p);
  const std::shared_ptr<JobOutcome> outcome = std::move(outcome_);
  if (!job_.failure().isEmpty() || !outcome) {
    emit JobFinished(tr("The solve stopped with an error: %1").arg(job_.failure()));
    return;
  }
  KinematicResult r;
  r.source = outcome->source;
  if (outcome->source == KinematicResult::Source::kClicks) {
    if (!outcome->clicks || !outcome->clicks->ok()) {
      const QString why = outcome->clicks ? ErrorText(*outcome->clicks) : QString();
      emit JobFinished(tr("The solve failed: %1").arg(why));
      return;
    }
    r.clicks = outcome->clicks->value();
    r.offset = r.clicks->offset;
    r.focal_scale = r.clicks->focal_scale;
  } else {
    if (!outcome->lines || !outcome->lines->ok()) {
      const QString why = outcome->lines ? ErrorText(*outcome->lines) : QString();
      emit JobFinished(why == QString::fromLatin1(calibration::kCancelledMessage) ? tr("Cancelled.")
                                                                                  : tr("The calibration from field lines failed: %1").arg(why));
      return;
    }
    r.lines = outcome->lines->value();
    r.offset = r.lines->offset;
    r.line_frames = outcome->line_frames;
    if (!camera_) camera_ = outcome->camera;
  }
  SetResult(std::move(r));
  emit JobFinished(QString());
}

void KinematicsController::SetResult(std::optional<KinematicResult> result) {
  result_ = std::move(result);
  result_camera_.reset();
  if (result_ && camera_ && result_->focal_scale != 1.0) {
    vision::CameraParameters p = camera_->parameters();
    p.fx *= result_->focal_scale;
    p.fy *= result_->focal_scale;
    result_camera_ = vision::CameraModel(p);
  }
  UpdateResiduals();
  emit ResultChanged();
  emit OverlayChanged();
}

void KinematicsController::UseResultAsStart() {
  if (!result_) return;
  SetStart(result_->offset);
  UpdateResiduals();
}

bool KinematicsController::offsets_unsaved() const { return result_ && !SameOffset(result_->offset, robot_.offset); }

// ---- overlay ----

void KinematicsController::SetShowBefore(bool on) {
  show_before_ = on;
  emit OverlayChanged();
}

void KinematicsController::SetShowAfter(bool on) {
  show_after_ = on;
  emit OverlayChanged();
}

std::vector<vision::OverlayShape> KinematicsController::Overlay(const LiveFrame& f) const {
  std::vector<vision::OverlayShape> out;
  const vision::CameraModel* camera = CameraFor(f);
  if (!camera || !f.frame.kinematics) return out;
  const vision::CameraModel& model = *camera;
  const Eigen::Isometry3d ego_from_torso = EgoFromTorsoOf(f.frame);
  const Eigen::Isometry3d torso_from_camera =
      vision::TorsoFromCamera(robot_.description, f.frame.kinematics->head_yaw_rad, f.frame.kinematics->head_pitch_rad);
  const vision::FieldPose pose = PoseFor(f);
  auto label = [&](const QString& text, const cv::Scalar& bgr, double y) {
    vision::OverlayShape s;
    s.kind = vision::OverlayShape::Kind::kLabel;
    s.layer = vision::OverlayLayer::kLines;
    s.points = {{8.0, y}};
    s.bgr = bgr;
    s.text = text.toStdString();
    out.push_back(std::move(s));
  };
  if (show_before_) {
    auto lines = ProjectFieldModel(model, vision::EgoFromCamera(ego_from_torso, start_, torso_from_camera), pose, field_, kBefore, 1);
    out.insert(out.end(), std::make_move_iterator(lines.begin()), std::make_move_iterator(lines.end()));
    label(tr("before: start offsets"), kBefore, 18.0);
  }
  if (show_after_ && result_) {
    const vision::CameraModel& after_model = result_camera_ ? *result_camera_ : model;
    auto lines = ProjectFieldModel(after_model, vision::EgoFromCamera(ego_from_torso, result_->offset, torso_from_camera), pose,
                                   field_, kAfter, 2);
    out.insert(out.end(), std::make_move_iterator(lines.begin()), std::make_move_iterator(lines.end()));
    label(result_->source == KinematicResult::Source::kClicks ? tr("after: solved from the clicks")
                                                              : tr("after: solved from the field lines"),
          kAfter, 36.0);
  }
  // This frame's clicks: a cross at the pixel, the number, and the residual to the predicted pixel.
  const int worst = worst_row();
  for (size_t i = 0; i < correspondences_.size(); ++i) {
    const Correspondence& c = correspondences_[i];
    if (c.frame_index != f.frame.index || (!c.frame_name.empty() && c.frame_name != f.frame.name)) continue;
    const cv::Scalar colour = static_cast<int>(i) == worst && residuals_[i] && *residuals_[i] > 3.0 ? kWorst : kClick;
    vision::OverlayShape cross;
    cross.kind = vision::OverlayShape::Kind::kCross;
    cross.layer = vision::OverlayLayer::kLines;
    cross.points = {c.pixel};
    cross.size_px = 7;
    cross.bgr = colour;
    cross.thickness = 1;
    out.push_back(cross);
    vision::OverlayShape number = cross;
    number.kind = vision::OverlayShape::Kind::kLabel;
    number.text = std::to_string(i + 1);
    out.push_back(number);
    if (result_ && camera_) {
      const vision::CameraModel& m = result_camera_ ? *result_camera_ : *camera_;
      const Eigen::Isometry3d ego_from_camera = vision::EgoFromCamera(
          c.ego_from_torso, result_->offset, vision::TorsoFromCamera(robot_.description, c.head_yaw_rad, c.head_pitch_rad));
      const Eigen::Vector2d g = c.ground_in_ego();
      if (const auto p = ProjectEgoPoint(m, ego_from_camera, {g.x(), g.y(), 0.0})) {
        vision::OverlayShape seg = cross;
        seg.kind = vision::OverlayShape::Kind::kSegment;
        seg.points = {c.pixel, *p};
        out.push_back(seg);
      }
    }
  }
  if (pending_ && pending_->frame_index == f.frame.index) {
    vision::OverlayShape s;
    s.kind = vision::OverlayShape::Kind::kCircle;
    s.layer = vision::OverlayLayer::kLines;
    s.points = {pending_->pixel};
    s.radius_px = 6;
    s.bgr = kClick;
    s.thickness = 2;
    out.push_back(s);
  }
  return out;
}

// ---- files ----

QString KinematicsController::Import(const fs::path& path) {
  auto set = calibration::ReadCorrespondenceFile(path);
  if (!set) return ErrorText(set);
  const fs::path base = path.has_parent_path() ? path.parent_path() : fs::path(".");
  auto resolve = [&](const fs::path& p) { return p.is_absolute() ? p : base / p; };
  auto camera = vision::ReadCameraFile(resolve(set->camera));
  if (!camera) return ErrorText(camera);
  std::optional<vision::RobotConfig> robot;
  if (set->robot) {
    auto r = vision::ReadRobotConfig(resolve(*set->robot));
    if (!r) return ErrorText(r);
    robot = r.value();
  }
  int refused = -1;
  Correspondences next = Correspondences::FromFile(set->samples, features_, &refused);
  if (refused >= 0)
    return tr("%1: sample %2 gives T_torso_camera instead of head angles; the panel keeps head angles, so it cannot import it.")
        .arg(QString::fromStdString(path.string()))
        .arg(refused);
  camera_ = camera->camera;
  camera_path_ = resolve(set->camera);
  if (robot) {
    robot_ = *robot;
    robot_path_ = resolve(*set->robot);
    robot_chosen_ = true;
    start_ = robot_.offset;
    emit RobotChanged();
    emit StartChanged();
  }
  const Correspondences before = correspondences_;
  undo_.push(new LambdaCommand(
      tr("import %1").arg(QString::fromStdString(path.filename().string())), [this, next] { ReplaceAll(next); },
      [this, before] { ReplaceAll(before); }));
  undo_.setClean();
  samples_path_ = path;
  SetResult(std::nullopt);
  return {};
}

QString KinematicsController::Export(const fs::path& path) {
  if (!camera_) return tr("Nothing to export yet.");
  const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
  const std::string stem = path.stem().string();
  calibration::CorrespondenceSet set;
  std::error_code ec;
  if (!camera_path_.empty() && fs::exists(camera_path_, ec)) {
    set.camera = RelativeTo(camera_path_, dir);
  } else {
    const fs::path written = dir / (stem + "_camera.yaml");
    if (auto s = vision::WriteCameraFile(written, *camera_); !s) return ErrorText(s);
    set.camera = written.filename();
  }
  // The robot config the solve starts from: the file itself when it holds these start offsets.
  if (!robot_path_.empty() && fs::exists(robot_path_, ec) && SameOffset(robot_.offset, start_)) {
    set.robot = RelativeTo(robot_path_, dir);
  } else {
    const fs::path written = dir / (stem + "_robot.yaml");
    if (auto s = vision::WriteRobotConfig(written, {robot_.description, start_}); !s) return ErrorText(s);
    set.robot = written.filename();
  }
  set.samples = correspondences_.FileSamples();
  if (auto s = calibration::WriteCorrespondenceFile(path, set); !s) return ErrorText(s);
  undo_.setClean();
  samples_path_ = path;
  return {};
}

QString KinematicsController::SaveOffsets(const fs::path& path) {
  vision::RobotConfig config = robot_;
  std::error_code ec;
  if (fs::exists(path, ec)) {
    auto existing = vision::ReadRobotConfig(path);
    if (!existing) return ErrorText(existing);
    config = existing.value();
  }
  config.offset = result_ ? result_->offset : start_;
  if (auto s = vision::WriteRobotConfig(path, config); !s) return ErrorText(s);
  robot_ = config;
  robot_path_ = path;
  robot_chosen_ = true;
  emit RobotChanged();
  emit ModifiedChanged();
  return {};
}

}  // namespace sv::widgets
