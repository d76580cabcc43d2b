#include "vision/synth/truth_builder.h"

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>

#include "vision/core/check_fail.h"
#include "vision/core/error.h"

namespace sv::vision {
namespace {

class Visibility {
 public:
  Visibility(const Projection& projection, const RenderOutput& render)
      : projection_(projection), model_(projection.camera().model()), ids_(render.object_ids), lit_(render.field_mask) {}

  // The pixel of an ego point, when it is in front of the camera and within the lens model.
  std::optional<Eigen::Vector2d> Pixel(const Eigen::Vector3d& p_in_ego) const {
    return projection_.EgoToPixel(p_in_ego);
  }
  bool InImage(const Eigen::Vector2d& px, double margin = 0.0) const { return model_.InImage(px, margin); }
  // The id at the nearest pixel (kIdNone outside the image).
  uint16_t IdAt(const Eigen::Vector2d& px) const {
    const int u = static_cast<int>(std::lround(px.x())), v = static_cast<int>(std::lround(px.y()));
    if (u < 0 || v < 0 || u >= ids_.cols || v >= ids_.rows) return kIdNone;
    return ids_.at<uint16_t>(v, u);
  }
  // True when the pixel shows lit carpet (the field where it can be seen).
  bool LitCarpetAt(const Eigen::Vector2d& px) const {
    const int u = static_cast<int>(std::lround(px.x())), v = static_cast<int>(std::lround(px.y()));
    if (u < 0 || v < 0 || u >= ids_.cols || v >= ids_.rows) return false;
    return ids_.at<uint16_t>(v, u) == kIdCarpet && lit_.at<uint8_t>(v, u) != 0;
  }
  // Whether the ground around an ego ground point is lit, from the carpet visible on a ring of the
  // given radius around it; nullopt when no carpet of the ring is in view (then nothing is known).
  std::optional<bool> GroundLitAround(const Eigen::Vector2d& centre, double radius) const {
    bool any = false;
    for (int k = 0; k < 12; ++k) {
      const double a = 2 * M_PI * k / 12;
      const auto px = Pixel(Eigen::Vector3d(centre.x() + radius * std::cos(a), centre.y() + radius * std::sin(a), 0.0));
      if (!px || !InImage(*px) || IdAt(*px) != kIdCarpet) continue;
      if (LitCarpetAt(*px)) return true;
      any = true;
    }
    if (any) return false;
    return std::nullopt;
  }
  // True when the ego point is in the image and the id buffer shows `id` there.
  bool Shows(const Eigen::Vector3d& p_in_ego, uint16_t id) const {
    const auto px = Pixel(p_in_ego);
    return px && InImage(*px) && IdAt(*px) == id;
  }

 private:
  const Projection& projection_;
  const CameraModel& model_;
  const cv::Mat& ids_;
  const cv::Mat& lit_;
};

Eigen::Vector3d Ground(const Eigen::Vector2d& p) { return {p.x(), p.y(), 0.0}; }

}  // namespace

bool TruthOptions::Check(std::string* why) const {
  auto unit = [](double v) { return v >= 0.0 && v <= 1.0; };
  if (!unit(field_min_area_fraction)) return CheckFail(why, "field_min_area_fraction: must be in [0, 1]");
  if (!unit(ball_min_visible_fraction)) return CheckFail(why, "ball_min_visible_fraction: must be in [0, 1]");
  if (!(ball_max_distance_m > 0)) return CheckFail(why, "ball_max_distance_m: must be positive");
  if (!(line_max_distance_m > 0)) return CheckFail(why, "line_max_distance_m: must be positive");
  if (!(line_min_length_m >= 0)) return CheckFail(why, "line_min_length_m: must be >= 0");
  if (!(line_step_m > 0 && line_step_m <= 0.5)) return CheckFail(why, "line_step_m: must be in (0, 0.5]");
  if (!unit(circle_min_visible_fraction)) return CheckFail(why, "circle_min_visible_fraction: must be in [0, 1]");
  if (!(circle_samples >= 8 && circle_samples <= 100000)) return CheckFail(why, "circle_samples: must be in [8, 100000]");
  if (!(goal_post_max_distance_m > 0)) return CheckFail(why, "goal_post_max_distance_m: must be positive");
  if (!(goal_post_margin_px >= 0)) return CheckFail(why, "goal_post_margin_px: must be >= 0");
  return true;
}

FrameTruth BuildFrameTruth(const Scene& scene, const Projection& projection, const FieldPose& robot_pose,
                           const RenderOutput& render, const TruthOptions& o) {
  std::string why;
  SV_REQUIRE(o.Check(&why), why);
  const CameraModel& model = projection.camera().model();
  SV_REQUIRE(render.object_ids.type() == CV_16U && render.object_ids.cols == model.width() &&
                 render.object_ids.rows == model.height(),
             "render.object_ids must be the camera's size, CV_16U");
  SV_REQUIRE(render.field_mask.type() == CV_8U && render.field_mask.size() == render.object_ids.size(),
             "render.field_mask must be the camera's size, CV_8U");
  const Visibility vis(projection, render);
  const FieldDimensions& field = scene.field;
  const Eigen::Isometry3d ego_from_field = robot_pose.FieldFromEgo3d().inverse();
  const Eigen::Isometry2d ego_from_field_2d = robot_pose.FieldFromEgo().inverse();
  auto to_ego = [&](const Eigen::Vector2d& p_in_field) { return Eigen::Vector2d(ego_from_field_2d * p_in_field); };
  FrameTruth t;

  // Field boundary.
  t.field_boundary.area_fraction =
      static_cast<double>(cv::countNonZero(render.field_mask)) / static_cast<double>(render.field_mask.total());
  t.field_boundary.observable = t.field_boundary.area_fraction >= o.field_min_area_fraction;

  // Balls.
  const Eigen::Vector3d camera_in_ego = projection.camera_position_in_ego();
  const double hx = field.length_m / 2 + field.line_width_m / 2, hy = field.width_m / 2 + field.line_width_m / 2;
  for (const SceneBall& b : scene.balls) {
    TruthBall tb;
    const Eigen::Vector3d c = ego_from_field * b.center_in_field;
    tb.ego_m = c.head<2>();
    tb.distance_m = tb.ego_m.norm();
    tb.in_field =
        std::abs(b.center_in_field.x()) + b.radius_m <= hx && std::abs(b.center_in_field.y()) + b.radius_m <= hy;
    const auto centre_px = vis.Pixel(c);
    const Eigen::Vector3d view = (c - camera_in_ego).normalized();
    Eigen::Vector3d e1 = view.cross(Eigen::Vector3d::UnitZ());
    if (e1.norm() < 1e-9) e1 = Eigen::Vector3d::UnitX();
    e1.normalize();
    const Eigen::Vector3d e2 = view.cross(e1).normalized();
    tb.projected = centre_px.has_value();
    if (centre_px) {
      tb.center_px = *centre_px;
      double sum = 0;
      int n = 0;
      for (const Eigen::Vector3d& e :
           {Eigen::Vector3d(e1), Eigen::Vector3d(-e1), Eigen::Vector3d(e2), Eigen::Vector3d(-e2)}) {
        if (const auto px = vis.Pixel(c + b.radius_m * e)) {
          sum += (*px - *centre_px).norm();
          ++n;
        }
      }
      tb.radius_px = n > 0 ? sum / n : 0.0;
    }
    constexpr int kSamples = 64;
    const double golden = M_PI * (3.0 - std::sqrt(5.0));
    int seen = 0;
    for (int i = 0; i < kSamples; ++i) {
      const double r = 0.9 * b.radius_m * std::sqrt((i + 0.5) / kSamples), a = i * golden;
      if (vis.Shows(c + r * (std::cos(a) * e1 + std::sin(a) * e2), b.id)) ++seen;
    }
    tb.visible_fraction = static_cast<double>(seen) / kSamples;
    tb.observable = tb.visible_fraction >= o.ball_min_visible_fraction && tb.in_field &&
                    tb.distance_m <= o.ball_max_distance_m && vis.GroundLitAround(tb.ego_m, 1.5 * b.radius_m).value_or(true);
    t.balls.push_back(tb);
  }

  // Field lines: visible runs, and every line for false-positive matching.
  for (const FieldSegment& seg : FieldLines(field)) {
    const Eigen::Vector2d a = to_ego(seg.a), b = to_ego(seg.b);
    t.field_lines.push_back({seg.name, a, b});
    const int n = std::max(1, static_cast<int>(std::ceil(seg.length() / o.line_step_m)));
    int run_start = -1;
    Eigen::Vector2d start_px{0, 0}, last_px{0, 0};
    auto close_run = [&](int last) {
      if (run_start < 0) return;
      TruthLine l;
      l.name = seg.name;
      l.a_m = a + (b - a) * (static_cast<double>(run_start) / n);
      l.b_m = a + (b - a) * (static_cast<double>(last) / n);
      l.a_px = start_px;
      l.b_px = last_px;
      l.length_m = (l.b_m - l.a_m).norm();
      l.observable = l.length_m >= o.line_min_length_m;
      if (last > run_start) t.lines.push_back(l);
      run_start = -1;
    };
    for (int i = 0; i <= n; ++i) {
      const Eigen::Vector2d p = a + (b - a) * (static_cast<double>(i) / n);
      bool ok = p.norm() <= o.line_max_distance_m;
      std::optional<Eigen::Vector2d> px;
      if (ok) {
        px = vis.Pixel(Ground(p));
        ok = px && vis.InImage(*px) && vis.LitCarpetAt(*px);
      }
      if (ok) {
        if (run_start < 0) {
          run_start = i;
          start_px = *px;
        }
        last_px = *px;
      } else {
        close_run(i - 1);
      }
    }
    close_run(n);
  }

  // Centre circle.
  {
    TruthCircle c;
    c.radius_m = CentreCircleRadius(field);
    c.center_m = to_ego(Eigen::Vector2d::Zero());
    if (const auto px = vis.Pixel(Ground(c.center_m)); px && vis.InImage(*px)) {
      c.center_in_image = true;
      c.center_px = *px;
    }
    int seen = 0;
    for (int i = 0; i < o.circle_samples; ++i) {
      const double a = 2 * M_PI * i / o.circle_samples;
      const Eigen::Vector2d p = to_ego(Eigen::Vector2d(c.radius_m * std::cos(a), c.radius_m * std::sin(a)));
      const auto px = vis.Pixel(Ground(p));
      if (px && vis.InImage(*px) && vis.LitCarpetAt(*px)) ++seen;
    }
    c.visible_fraction = static_cast<double>(seen) / o.circle_samples;
    c.observable = c.visible_fraction >= o.circle_min_visible_fraction;
    t.centre_circle = c;
  }

  // Goal posts.
  for (const SceneGoalPost& g : scene.goal_posts) {
    TruthGoalPost tg;
    tg.base_m = to_ego(g.base_in_field);
    tg.distance_m = tg.base_m.norm();
    const auto base_px = vis.Pixel(Ground(tg.base_m));
    const auto top_px = vis.Pixel(Eigen::Vector3d(tg.base_m.x(), tg.base_m.y(), g.height_m));
    tg.projected = base_px && top_px;
    if (tg.projected) {
      tg.base_px = *base_px;
      tg.top_px = *top_px;
    }
    tg.base_visible = base_px && vis.InImage(*base_px) &&
                      vis.Shows(Eigen::Vector3d(tg.base_m.x(), tg.base_m.y(), std::min(0.04, g.height_m / 2)), g.id);
    constexpr int kAxisSamples = 200;
    bool any_in = false, margin = true;
    for (int i = 0; i <= kAxisSamples; ++i) {
      const auto px = vis.Pixel(Eigen::Vector3d(tg.base_m.x(), tg.base_m.y(), g.height_m * i / kAxisSamples));
      if (!px || !vis.InImage(*px)) continue;
      any_in = true;
      if (!vis.InImage(*px, o.goal_post_margin_px)) margin = false;
    }
    tg.margin_ok = any_in && margin;
    tg.observable = tg.distance_m <= o.goal_post_max_distance_m && tg.base_visible && tg.margin_ok &&
                    vis.GroundLitAround(tg.base_m, 0.2).value_or(true);
    t.goal_posts.push_back(tg);
  }

  // Other robots.
  for (const SceneRobot& r : scene.robots) {
    TruthRobot tr;
    tr.ego_m = to_ego(Eigen::Vector2d(r.pose.x_m, r.pose.y_m));
    tr.distance_m = tr.ego_m.norm();
    bool visible = true;
    std::vector<Eigen::Vector2d> feet;
    for (size_t f = 0; f < 2; ++f) {
      const Eigen::Isometry3d ego_from_foot = ego_from_field * r.field_from_foot[f];
      const Eigen::Vector3d centre = ego_from_foot.translation();
      if (const auto px = vis.Pixel(centre)) feet.push_back(*px);
      // The robot's own leg stands on the foot and hides part of it from above, and one foot can
      // hide part of the other: that is the robot itself, not an occlusion. Every sample must show
      // the foot or its own robot, and at least a third the foot itself (from above the shank
      // covers up to half of it).
      int foot = 0, samples = 0;
      auto sample = [&](const Eigen::Vector3d& p_in_foot) {
        const auto px = vis.Pixel(ego_from_foot * p_in_foot);
        const uint16_t id = px && vis.InImage(*px) ? vis.IdAt(*px) : kIdNone;
        ++samples;
        if (id == r.foot_ids[f])
          ++foot;
        else if (id != r.body_id && id != r.foot_ids[1 - f])
          visible = false;
      };
      sample(Eigen::Vector3d::Zero());
      for (int k = 0; k < 8; ++k) {
        const Eigen::Vector3d corner((k & 1) ? r.foot_half_size.x() : -r.foot_half_size.x(),
                                     (k & 2) ? r.foot_half_size.y() : -r.foot_half_size.y(),
                                     (k & 4) ? r.foot_half_size.z() : -r.foot_half_size.z());
        const auto px = vis.Pixel(ego_from_foot * corner);
        visible = visible && px && vis.InImage(*px);
        sample(0.5 * corner);
      }
      visible = visible && 3 * foot >= samples;
    }
    if (feet.size() == 2) tr.feet_px = feet;
    // Black feet on unlit grass are not visible at all.
    for (size_t f = 0; f < 2 && visible; ++f)
      visible = vis.GroundLitAround((ego_from_field * r.field_from_foot[f]).translation().head<2>(), 0.16).value_or(true);
    tr.feet_visible = visible;
    tr.observable = tr.feet_visible;
    t.robots.push_back(tr);
  }
  return t;
}

}  // namespace sv::vision
