#include "widgets/panels/kinematics/field_projection.h"

#include <cmath>

namespace sv::widgets {
namespace {

// Samples a curve given as field points and cuts it into drawable runs.
class Tracer {
 public:
  Tracer(const vision::CameraModel& camera, const Eigen::Isometry3d& ego_from_camera, const vision::FieldPose& pose,
         const cv::Scalar& bgr, int thickness, double margin_px, std::vector<vision::OverlayShape>& out)
      : camera_(camera),
        camera_from_ego_(ego_from_camera.inverse()),
        ego_from_field_(pose.FieldFromEgo3d().inverse()),
        bgr_(bgr),
        thickness_(thickness),
        margin_px_(margin_px),
        out_(out) {}

  void Point(const Eigen::Vector3d& p_in_field) {
    const auto px = camera_.Project(camera_from_ego_ * (ego_from_field_ * p_in_field));
    if (!px || !camera_.InImage(*px, -margin_px_)) {
      End();
      return;
    }
    run_.push_back(*px);
  }
  void End() {
    if (run_.size() >= 2) {
      vision::OverlayShape s;
      s.kind = vision::OverlayShape::Kind::kPolyline;
      s.layer = vision::OverlayLayer::kLines;
      s.points = std::move(run_);
      s.bgr = bgr_;
      s.thickness = thickness_;
      out_.push_back(std::move(s));
    }
    run_.clear();
  }
  void Segment(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double step_m) {
    const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / step_m)));
    for (int i = 0; i <= n; ++i) Point(a + (b - a) * (static_cast<double>(i) / n));
    End();
  }

 private:
  const vision::CameraModel& camera_;
  Eigen::Isometry3d camera_from_ego_, ego_from_field_;
  cv::Scalar bgr_;
  int thickness_;
  double margin_px_;
  std::vector<vision::OverlayShape>& out_;
  std::vector<Eigen::Vector2d> run_;
};

Eigen::Vector3d Ground(const Eigen::Vector2d& p) { return {p.x(), p.y(), 0.0}; }

}  // namespace

std::optional<Eigen::Vector2d> ProjectEgoPoint(const vision::CameraModel& camera, const Eigen::Isometry3d& ego_from_camera,
                                               const Eigen::Vector3d& p_in_ego) {
  return camera.Project(ego_from_camera.inverse() * p_in_ego);
}

std::vector<vision::OverlayShape> ProjectFieldModel(const vision::CameraModel& camera, const Eigen::Isometry3d& ego_from_camera,
                                                    const vision::FieldPose& robot_pose, const vision::FieldDimensions& field,
                                                    const cv::Scalar& bgr, int thickness, double step_m, double margin_px) {
  std::vector<vision::OverlayShape> out;
  Tracer t(camera, ego_from_camera, robot_pose, bgr, thickness, margin_px, out);
  for (const vision::FieldSegment& s : vision::FieldLines(field)) t.Segment(Ground(s.a), Ground(s.b), step_m);
  for (const vision::FieldSegment& s : vision::FieldMarks(field)) t.Segment(Ground(s.a), Ground(s.b), step_m);
  const double r = vision::CentreCircleRadius(field);
  const int n = std::max(16, static_cast<int>(std::ceil(2 * M_PI * r / step_m)));
  for (int i = 0; i <= n; ++i) {
    const double a = 2 * M_PI * i / n;
    t.Point({r * std::cos(a), r * std::sin(a), 0.0});
  }
  t.End();
  // Goal posts: their axes from the ground to the crossbar, and the crossbars.
  const std::vector<Eigen::Vector2d> posts = vision::GoalPostPositions(field);
  for (const Eigen::Vector2d& p : posts)
    t.Segment(Ground(p), {p.x(), p.y(), field.goal_height_m}, step_m);
  for (size_t i = 0; i + 1 < posts.size(); i += 2)
    t.Segment({posts[i].x(), posts[i].y(), field.goal_height_m}, {posts[i + 1].x(), posts[i + 1].y(), field.goal_height_m},
              step_m);
  return out;
}

}  // namespace sv::widgets
