// Automatic kinematic calibration from field lines. The second translation unit that instantiates
// ceres::Jet (its own point-to-line functor).
#include "calibration/line_calibration.h"

#include <ceres/ceres.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>

#include "calibration/ceres_job_callback.h"
#include "calibration/kinematic_residual.h"
#include "vision/core/check_fail.h"
#include "vision/core/error.h"

namespace sv::calibration {
namespace {

using Clock = std::chrono::steady_clock;

// A segment endpoint, prepared once: its normalized point (exact Newton undistortion) and the
// inverse transpose of the lens Jacobian there, which turns normalized-plane normals into pixels.
struct Endpoint {
  Eigen::Vector2d pixel{0, 0};
  Eigen::Vector2d normalized{0, 0};
  Eigen::Matrix2d inv_jt = Eigen::Matrix2d::Identity();
};

struct Segment {
  size_t frame = 0;
  Endpoint a, b;
};

// The distance, px, from an endpoint to the image of a field line at the given offsets (see the
// header). Parameters as KinematicResidual: [tx, ty, tz, roll, pitch, yaw].
class LinePointResidual {
 public:
  LinePointResidual(const Endpoint& e, const Eigen::Vector3d& a_in_torso, const Eigen::Vector3d& b_in_torso,
                    const Eigen::Isometry3d& torso_from_camera)
      : n_(e.normalized),
        inv_jt_(e.inv_jt),
        a_(a_in_torso),
        b_(b_in_torso),
        camera_from_offset_(torso_from_camera.inverse().matrix().topLeftCorner<3, 4>()) {}

  template <typename T>
  bool operator()(const T* const x, T* residual) const {
    const Eigen::Matrix<T, 3, 3> r = vision::RotationFromRollPitchYaw(x[3], x[4], x[5]);
    const Eigen::Matrix<T, 3, 1> t(x[0], x[1], x[2]);
    const Eigen::Matrix<T, 3, 3> rc = camera_from_offset_.leftCols<3>().cast<T>();
    const Eigen::Matrix<T, 3, 1> tc = camera_from_offset_.col(3).cast<T>();
    const Eigen::Matrix<T, 3, 1> pa = rc * (r.transpose() * (a_.cast<T>() - t)) + tc;
    const Eigen::Matrix<T, 3, 1> pb = rc * (r.transpose() * (b_.cast<T>() - t)) + tc;
    const Eigen::Matrix<T, 3, 1> normal = pa.cross(pb);  // of the plane through the centre and the line
    const T c = normal.x() * n_.x() + normal.y() * n_.y() + normal.z();
    const Eigen::Matrix<T, 2, 1> m = inv_jt_.cast<T>() * normal.template head<2>();
    const T norm2 = m.squaredNorm();
    if (!(norm2 > T(1e-300))) return false;
    using std::sqrt;
    residual[0] = c / sqrt(norm2);
    return true;
  }

 private:
  Eigen::Vector2d n_;
  Eigen::Matrix2d inv_jt_;
  Eigen::Vector3d a_, b_;
  Eigen::Matrix<double, 3, 4> camera_from_offset_;
};

double PointToSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d d = b - a;
  const double t = std::clamp((p - a).dot(d) / std::max(d.squaredNorm(), 1e-12), 0.0, 1.0);
  return (a + t * d - p).norm();
}

// Where the ray through a normalized point meets the ground (ego), or nothing above the horizon.
std::optional<Eigen::Vector2d> ToGround(const Eigen::Isometry3d& ego_from_camera, const Eigen::Vector2d& n) {
  const Eigen::Vector3d ray = ego_from_camera.linear() * Eigen::Vector3d(n.x(), n.y(), 1.0);
  const Eigen::Vector3d o = ego_from_camera.translation();
  if (!(ray.z() < -1e-9)) return std::nullopt;
  return (o - o.z() / ray.z() * ray).head<2>();
}

std::array<double, kNumOffsetParameters> ToParameters(const vision::KinematicOffset& o) {
  return {o.translation_m.x(), o.translation_m.y(), o.translation_m.z(),
          o.rotation_rad.x(),  o.rotation_rad.y(),  o.rotation_rad.z()};
}

vision::KinematicOffset ToOffset(const std::array<double, kNumOffsetParameters>& x) {
  vision::KinematicOffset o;
  o.translation_m = {x[0], x[1], x[2]};
  o.rotation_rad = {x[3], x[4], x[5]};
  return o;
}

}  // namespace

bool LineCalibrationOptions::Check(std::string* why) const {
  if (!field.Check(why)) return false;
  if (!initial.translation_m.allFinite() || !initial.rotation_rad.allFinite()) return vision::CheckFail(why, "initial: must be finite");
  if (gates_m.empty() || gates_m.size() > 20) return vision::CheckFail(why, "gates_m: 1 to 20 rounds");
  for (double g : gates_m)
    if (!(g > 0.0 && g <= 10.0)) return vision::CheckFail(why, "gates_m: each must be in (0, 10] m");
  if (!(max_angle_rad > 0.0 && max_angle_rad <= M_PI / 2)) return vision::CheckFail(why, "max_angle_rad: must be in (0, pi/2]");
  if (!(max_range_m > 0.0 && max_range_m <= 50.0)) return vision::CheckFail(why, "max_range_m: must be in (0, 50]");
  if (!(min_segment_px >= 0.0 && min_segment_px <= 1000.0)) return vision::CheckFail(why, "min_segment_px: must be in [0, 1000]");
  if (!(huber_px > 0.0 && huber_px <= 1000.0)) return vision::CheckFail(why, "huber_px: must be in (0, 1000]");
  if (max_iterations < 1 || max_iterations > 10000) return vision::CheckFail(why, "max_iterations: must be in [1, 10000]");
  if (min_matched_segments < 3 || min_matched_segments > 1000000)
    return vision::CheckFail(why, "min_matched_segments: must be in [3, 1e6]");
  return true;
}

vision::Result<LineCalibration> CalibrateKinematicsFromLines(const vision::CameraModel& camera,
                                                             const std::vector<LineFrame>& frames,
                                                             const LineCalibrationOptions& options,
                                                             const JobCallbacks& callbacks) {
  std::string why;
  SV_REQUIRE(options.Check(&why), why);
  const auto t0 = Clock::now();
  LineCalibration out;
  out.matched_per_frame.assign(frames.size(), 0);

  // Endpoints, undistorted once.
  std::vector<Segment> segments;
  auto prepare = [&](const Eigen::Vector2d& px, Endpoint& e) {
    if (!px.allFinite() || !camera.InImage(px)) return false;
    const vision::UndistortResult u = camera.Undistort(px);
    if (!u.ok()) return false;
    Eigen::Matrix2d j;
    camera.Distort(u.normalized, j);
    if (std::abs(j.determinant()) < 1e-12) return false;
    e.pixel = px;
    e.normalized = u.normalized;
    e.inv_jt = j.inverse().transpose();
    return true;
  };
  for (size_t f = 0; f < frames.size(); ++f)
    for (const ImageSegment& s : frames[f].segments) {
      if ((s.b_px - s.a_px).norm() < options.min_segment_px) continue;
      Segment seg;
      seg.frame = f;
      if (prepare(s.a_px, seg.a) && prepare(s.b_px, seg.b)) segments.push_back(seg);
    }
  out.segments = static_cast<int>(segments.size());

  // The field lines in each frame's torso frame (the robot pose is known).
  // The model: each line's centre line, or with model_line_edges its two painted edges (where an
  // edge detector puts its segments), half a line width to either side.
  std::vector<vision::FieldSegment> lines;
  for (const vision::FieldSegment& l : vision::FieldLines(options.field)) {
    if (!options.model_line_edges) {
      lines.push_back(l);
      continue;
    }
    const Eigen::Vector2d d = (l.b - l.a).normalized(), n(-d.y(), d.x());
    for (const double side : {-0.5, 0.5}) {
      vision::FieldSegment e = l;
      e.a = l.a + side * options.field.line_width_m * n;
      e.b = l.b + side * options.field.line_width_m * n;
      lines.push_back(e);
    }
  }
  std::vector<std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>>> lines_in_torso(frames.size());
  for (size_t f = 0; f < frames.size(); ++f) {
    const Eigen::Isometry3d torso_from_field =
        frames[f].ego_from_torso.inverse() * frames[f].robot_pose.FieldFromEgo3d().inverse();
    for (const vision::FieldSegment& l : lines)
      lines_in_torso[f].emplace_back(torso_from_field * Eigen::Vector3d(l.a.x(), l.a.y(), 0.0),
                                     torso_from_field * Eigen::Vector3d(l.b.x(), l.b.y(), 0.0));
  }

  std::array<double, kNumOffsetParameters> x = ToParameters(options.initial);
  std::vector<int> match(segments.size(), -1);
  ceres::HuberLoss loss(options.huber_px);
  bool cancelled = false;
  for (size_t round = 0; round < options.gates_m.size(); ++round) {
    if (callbacks.Cancelled()) {
      cancelled = true;
      break;
    }
    callbacks.Report(static_cast<double>(round) / static_cast<double>(options.gates_m.size()), "matching lines");
    // Associate under the current offsets.
    const vision::KinematicOffset current = ToOffset(x);
    std::vector<Eigen::Isometry3d> ego_from_camera;
    for (const LineFrame& fr : frames)
      ego_from_camera.push_back(vision::EgoFromCamera(fr.ego_from_torso, current, fr.torso_from_camera));
    for (size_t i = 0; i < segments.size(); ++i) {
      match[i] = -1;
      const Segment& s = segments[i];
      const auto ga = ToGround(ego_from_camera[s.frame], s.a.normalized);
      const auto gb = ToGround(ego_from_camera[s.frame], s.b.normalized);
      if (!ga || !gb) continue;
      const double range = std::max(ga->norm(), gb->norm());
      if (range > options.max_range_m) continue;
      const Eigen::Isometry2d field_from_ego = frames[s.frame].robot_pose.FieldFromEgo();
      const Eigen::Vector2d fa = field_from_ego * *ga, fb = field_from_ego * *gb;
      const double gate = options.gates_m[round] * std::max(1.0, range / 2.0);
      double best = std::numeric_limits<double>::infinity();
      for (size_t l = 0; l < lines.size(); ++l) {
        const Eigen::Vector2d d = lines[l].b - lines[l].a;
        if ((fb - fa).norm() > 0.1) {
          const double cosine = std::abs((fb - fa).normalized().dot(d.normalized()));
          if (cosine < std::cos(options.max_angle_rad)) continue;
        }
        const double score =
            std::max(PointToSegment(fa, lines[l].a, lines[l].b), PointToSegment(fb, lines[l].a, lines[l].b));
        if (score < gate && score < best) {
          best = score;
          match[i] = static_cast<int>(l);
        }
      }
    }
    // Solve over the matched endpoints.
    ceres::Problem::Options problem_options;
    problem_options.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    ceres::Problem problem(problem_options);
    int blocks = 0;
    for (size_t i = 0; i < segments.size(); ++i) {
      if (match[i] < 0) continue;
      const auto& [a, b] = lines_in_torso[segments[i].frame][static_cast<size_t>(match[i])];
      for (const Endpoint* e : {&segments[i].a, &segments[i].b}) {
        problem.AddResidualBlock(new ceres::AutoDiffCostFunction<LinePointResidual, 1, kNumOffsetParameters>(
                                     new LinePointResidual(*e, a, b, frames[segments[i].frame].torso_from_camera)),
                                 &loss, x.data());
        ++blocks;
      }
    }
    ++out.rounds;
    if (blocks < 2 * options.min_matched_segments) continue;  // nothing to solve yet; the next gate is tighter
    ceres::Solver::Options so;
    so.linear_solver_type = ceres::DENSE_QR;
    so.max_num_iterations = options.max_iterations;
    so.function_tolerance = 1e-10;
    so.parameter_tolerance = 1e-10;
    so.num_threads = 1;
    so.logging_type = ceres::SILENT;
    so.minimizer_progress_to_stdout = false;
    CeresJobCallback cancel(callbacks, cancelled);
    so.callbacks.push_back(&cancel);
    ceres::Solver::Summary summary;
    ceres::Solve(so, &problem, &summary);
    out.iterations += static_cast<int>(summary.iterations.size()) - 1;
    out.solver_message = summary.message;
    if (cancelled) break;
    if (summary.termination_type == ceres::FAILURE) {
      out.termination = SolverTermination::kFailed;
      break;
    }
  }

  out.offset = ToOffset(x);
  double before2 = 0.0, after2 = 0.0;
  int points = 0;
  const std::array<double, kNumOffsetParameters> x0 = ToParameters(options.initial);
  for (size_t i = 0; i < segments.size(); ++i) {
    if (match[i] < 0) continue;
    ++out.matched;
    ++out.matched_per_frame[segments[i].frame];
    const auto& [a, b] = lines_in_torso[segments[i].frame][static_cast<size_t>(match[i])];
    for (const Endpoint* e : {&segments[i].a, &segments[i].b}) {
      const LinePointResidual r(*e, a, b, frames[segments[i].frame].torso_from_camera);
      double before = 0.0, after = 0.0;
      if (r(x0.data(), &before)) before2 += before * before;
      if (r(x.data(), &after)) after2 += after * after;
      ++points;
    }
  }
  out.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  if (cancelled) out.termination = SolverTermination::kCancelled;
  if (out.matched < options.min_matched_segments && !cancelled)
    return vision::Error{"line calibration matched " + std::to_string(out.matched) + " of " +
                         std::to_string(out.segments) + " usable segments to field lines, needs at least " +
                         std::to_string(options.min_matched_segments) +
                         " (wrong robot poses, or offsets too far off?)"};
  out.rms_before_px = points ? std::sqrt(before2 / points) : 0.0;
  out.rms_after_px = points ? std::sqrt(after2 / points) : 0.0;
  callbacks.Report(1.0, "done");
  return out;
}

}  // namespace sv::calibration
