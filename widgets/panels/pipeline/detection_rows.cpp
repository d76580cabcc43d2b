#include "widgets/panels/pipeline/detection_rows.h"

namespace sv::widgets {

std::vector<DetectionRow> DetectionRows(const vision::Detections& d) {
  using L = vision::OverlayLayer;
  std::vector<DetectionRow> rows;
  const bool ego = d.pose_known;
  auto add = [&](L layer, int index, const Eigen::Vector2d& px, const std::optional<Eigen::Vector2d>& m, double p) {
    rows.push_back({layer, index, px, ego ? m : std::nullopt, p});
  };
  if (d.field_boundary.found && !d.field_boundary.polygon_px.empty()) {
    Eigen::Vector2d c = Eigen::Vector2d::Zero();
    for (const auto& p : d.field_boundary.polygon_px) c += p;
    add(L::kFieldBoundary, 0, c / static_cast<double>(d.field_boundary.polygon_px.size()), std::nullopt, d.field_boundary.probability);
  }
  for (size_t i = 0; i < d.balls.size(); ++i) add(L::kBall, static_cast<int>(i), d.balls[i].center_px, d.balls[i].ego_m, d.balls[i].probability);
  for (size_t i = 0; i < d.lines.size(); ++i) {
    const auto& l = d.lines[i];
    add(L::kLines, static_cast<int>(i), 0.5 * (l.a_px + l.b_px), Eigen::Vector2d(0.5 * (l.a_m + l.b_m)), l.probability);
  }
  if (d.centre_circle) add(L::kCircle, 0, d.centre_circle->center_px, d.centre_circle->center_m, d.centre_circle->probability);
  for (size_t i = 0; i < d.goal_posts.size(); ++i)
    add(L::kGoalPosts, static_cast<int>(i), d.goal_posts[i].base_px, d.goal_posts[i].base_m, d.goal_posts[i].probability);
  for (size_t i = 0; i < d.obstacles.size(); ++i)
    add(L::kObstacles, static_cast<int>(i), d.obstacles[i].foot_px, d.obstacles[i].ego_m, d.obstacles[i].probability);
  return rows;
}

}  // namespace sv::widgets
