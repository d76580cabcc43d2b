#include "vision/detectors/obstacles/obstacle_rules.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <stdexcept>
#include <string>

#include "vision/detectors/obstacles/obstacle_measures.h"

namespace sv::vision::obstacles {

namespace {

using Candidate = FootCandidate;
using In = FootRuleInputs;

// ---- Both chains ----

// A dark patch of a ball the ball stage found: its box's centre inside the ball's circle
// (skip_balls); or, with ball_shadow_reach, a patch joined to the ball's shadow: the box starts
// inside the ball and stays within 1.5 radii of its centre sideways and ball_shadow_reach radii
// below it.
bool NotAFoundBallsPatch(Candidate& c, const In& in) {
  const ObstacleImageRuleOptions& o = in.options.image_rules;
  if (!o.skip_balls) return true;
  const Eigen::Vector2d centre(c.box.x + c.box.width / 2.0, c.box.y + c.box.height / 2.0);
  return std::none_of(in.ctx.balls.begin(), in.ctx.balls.end(), [&](const BallDetection& b) {
    if ((centre - b.center_px).norm() <= b.radius_px) return true;
    if (!(o.ball_shadow_reach > 0)) return false;
    const double r = b.radius_px, cx = b.center_px.x(), cy = b.center_px.y();
    return c.box.x >= cx - 1.5 * r && c.box.x + c.box.width <= cx + 1.5 * r && c.box.y >= cy - r && c.box.y <= cy + r &&
           c.box.y + c.box.height <= cy + o.ball_shadow_reach * r;
  });
}

// A foot stands on the grass: 2..6 px below its lowest row at least min_green_below is field green
// (a ball's or a body's dark pattern, or a dark torso above the legs, has something else under it).
bool GrassUnder(Candidate& c, const In& in) {
  const cv::Mat& green = in.ctx.green_mask;
  const int* lab = in.labels.ptr<int>(c.row);
  int green_below = 0, below = 0;
  for (int dv = 2; dv <= 6; ++dv) {
    const int v = c.row + in.roi.y + dv;
    if (v >= green.rows) break;
    const uint8_t* g = green.ptr<uint8_t>(v);
    for (int u = c.local.x; u < c.local.x + c.local.width; ++u)
      if (lab[u] == c.label) {
        ++below;
        green_below += g[u + in.roi.x] != 0;
      }
  }
  return !(below > 0 && green_below < in.options.image_rules.min_green_below * below);
}

// A foot has grass (or the other foot) to its left and right, 3 px off its box, on 30 % of its
// rows at least; a ball's dark patch has the ball, white or shaded grey, there.
bool GrassBeside(Candidate& c, const In& in) {
  const cv::Mat& green = in.ctx.green_mask;
  int ground_side = 0, side = 0;
  for (int v = c.box.y; v < c.box.y + c.box.height; ++v) {
    const uint8_t* g = green.ptr<uint8_t>(v);
    const uint8_t* b = in.ctx.black_mask.ptr<uint8_t>(v);
    for (const int u : {c.box.x - 3, c.box.x + c.box.width + 2}) {
      if (u < 0 || u >= green.cols) continue;
      ++side;
      ground_side += (g[u] | b[u]) != 0;
    }
  }
  return !(side > 0 && ground_side < 0.3 * side);
}

// Measures the component against the field around it (its box grown by half its size, at least
// 8 px): its mean V, the lit field's (green pixels), the white in the ring. Needs surround_min_px
// green pixels there.
bool LitFieldAround(Candidate& c, const In& in) {
  const FrameContext& ctx = in.ctx;
  const cv::Rect image(0, 0, ctx.field_mask.cols, ctx.field_mask.rows);
  const cv::Rect& box = c.box;
  const cv::Rect& roi = in.roi;
  const int grow = std::max(8, std::max(box.width, box.height) / 2);
  const cv::Rect around = cv::Rect(box.x - grow, box.y - grow, box.width + 2 * grow, box.height + 2 * grow) & image;
  double inside_v = 0, around_v = 0;
  int inside_n = 0, around_n = 0, white_n = 0, ring_n = 0;
  for (int v = around.y; v < around.y + around.height; ++v) {
    const uint8_t* value = ctx.planes[2].ptr<uint8_t>(v);
    const uint8_t* green = ctx.green_mask.ptr<uint8_t>(v);
    const uint8_t* white = in.white_mask.ptr<uint8_t>(v);
    const bool in_roi_row = v >= roi.y && v < roi.y + roi.height;
    const int* lab_row = in_roi_row ? in.labels.ptr<int>(v - roi.y) : nullptr;
    for (int u = around.x; u < around.x + around.width; ++u) {
      const bool mine = lab_row && u >= roi.x && u < roi.x + roi.width && lab_row[u - roi.x] == c.label;
      if (mine) {
        inside_v += value[u];
        ++inside_n;
        continue;
      }
      ++ring_n;
      white_n += white[u] != 0;
      if (green[u]) {
        around_v += value[u];
        ++around_n;
      }
    }
  }
  c.inside_v = inside_v;
  c.inside_n = inside_n;
  c.around_n = around_n;
  c.white_n = white_n;
  c.ring_n = ring_n;
  if (around_n < in.options.image_rules.surround_min_px || inside_n == 0) return false;
  c.grass_v = around_v / around_n;
  return true;
}

bool DarkEnough(Candidate& c, const In& in) { return !(c.inside_v / c.inside_n > in.options.image_rules.darkness_ratio * c.grass_v); }

bool NotInsideWhite(Candidate& c, const In& in) { return !(c.white_n > in.options.image_rules.max_white_surround * c.ring_n); }

// Black, not unlit: under one hard light a shadow is far darker than a lit black foot. In a dark
// hall the pixels darker than shadow_ratio of the lit grass around are left out of the foot (its
// lowest point and box); a component with fewer than min_area_px others is a shadow.
bool NotAShadow(Candidate& c, const In& in) {
  c.foot_row = c.row;
  c.foot_sum = c.sum;
  c.foot_count = c.count;
  c.foot_box = c.box;
  if (!(in.shadow_ratio > 0)) return true;
  const auto lit = LitPart(in.labels, c.label, c.local, in.ctx.planes[2](in.roi), in.shadow_ratio * c.grass_v, false);
  if (!lit || lit->pixels < in.options.candidates.min_area_px) return false;
  c.foot_row = lit->bottom_row;
  c.foot_sum = lit->bottom_sum;
  c.foot_count = lit->bottom_count;
  c.foot_box = lit->box + in.roi.tl();
  return true;
}

// The lowest point from the solid part, not from a shadow's rim (ObstacleImageRuleOptions::solid_ratio,
// in a dark hall): a component of 4 x min_area_px or more without min_area_px of solid part is a
// shadow whose rim only is as bright as a lit foot.
bool NotOnlyARim(Candidate& c, const In& in) {
  if (!(in.shadow_ratio > 0) || !(in.solid_ratio > 0)) return true;
  const int min_area = in.options.candidates.min_area_px;
  const auto solid = LitPart(in.labels, c.label, c.local, in.ctx.planes[2](in.roi), in.solid_ratio * c.grass_v, true);
  if (solid && solid->pixels >= min_area) {
    c.foot_row = solid->bottom_row;
    c.foot_sum = solid->bottom_sum;
    c.foot_count = solid->bottom_count;
    c.foot_box = solid->box + in.roi.tl();
    return true;
  }
  return c.area < 4 * min_area;
}

// The foot's lowest point in the image: the mean column of its lowest row (always passes).
bool FootPoint(Candidate& c, const In& in) {
  c.px = Eigen::Vector2d(c.foot_sum / c.foot_count + in.roi.x, c.foot_row + in.roi.y);
  return true;
}

// ---- Without a pose ----

// With no body mask, what reaches the image's bottom edge, or the field's, is the own body or its
// shadow (or a robot whose feet are below the image): a foot stands on the field, 4 px under
// each of the component's pixels in its lowest row.
bool FieldUnderIt(Candidate& c, const In& in) {
  const cv::Mat& field = in.ctx.field_mask;
  const int* lab = in.labels.ptr<int>(c.row);
  const int below = c.row + in.roi.y + 4;
  bool on_field = below < field.rows;
  for (int u = c.local.x; on_field && u < c.local.x + c.local.width; ++u)
    if (lab[u] == c.label && field.at<uint8_t>(below, u + in.roi.x) == 0) on_field = false;
  return on_field;
}

// ---- With a pose ----

bool OnTheGround(Candidate& c, const In& in) {
  const auto g = in.ctx.projection.PixelToGround(c.px, in.options.ground_rules.max_distance_m + 1.0);
  if (!g) return false;
  c.ground = *g;
  return true;
}

bool InDistanceInterval(Candidate& c, const In& in) {
  const double d = c.ground.norm();
  return !(d < in.options.ground_rules.min_distance_m || d > in.options.ground_rules.max_distance_m);
}

// The ground under the middle of the foot's box (a leg stands above the middle of the feet, not
// their front edge).
std::optional<Eigen::Vector2d> FootMiddle(const Candidate& c, const In& in) {
  return in.ctx.projection.PixelToGround({c.foot_box.x + 0.5 * c.foot_box.width, c.foot_box.y + 0.5 * c.foot_box.height},
                                         in.options.ground_rules.max_distance_m + 5.0);
}

bool SomethingStandsOnIt(Candidate& c, const In& in) {
  const ObstacleGroundRuleOptions& g = in.options.ground_rules;
  if (!(g.min_standing_fraction > 0)) return true;
  const auto middle = FootMiddle(c, in);
  return !middle || SomethingStandsOn(in.ctx, *middle, std::max(2, c.foot_box.width / 2), g);
}

bool NoBallOnIt(Candidate& c, const In& in) {
  const double diameter = in.options.ground_rules.ball_diameter_m;
  if (!(diameter > 0)) return true;
  const auto middle = FootMiddle(c, in);
  return !middle || !BallOn(in.ctx, in.white_mask, *middle, std::max(1, c.foot_box.width / 4), diameter);
}

bool NotABallsPatch(Candidate& c, const In& in) {
  const double diameter = in.options.ground_rules.ball_diameter_m;
  return !(diameter > 0) || !PatchOfABall(in.ctx, in.white_mask, c.foot_box, diameter);
}

// The widest span of the component over its lowest `rows` rows of foot box, on the ground (m), at
// the metres per pixel of the box's ends on its lowest row (c.width_m across c.foot_box).
double LowSpanWidthM(const Candidate& c, const In& in, int rows) {
  const int span = WidestLowSpan(in.labels, c.label, in.roi.tl(), c.foot_box, rows);
  return c.width_m / std::max(1, c.foot_box.width - 1) * std::max(0, span - 1);
}

// As wide on the ground as a robot's feet at most: the foot box's ends on its lowest row give the
// metres per pixel, its widest span up to feet_height_m the width.
bool NotWiderThanFeet(Candidate& c, const In& in) {
  const double reach = in.options.ground_rules.max_distance_m + 5.0;
  const auto left = in.ctx.projection.PixelToGround({c.foot_box.x, c.foot_row + in.roi.y}, reach);
  const auto right = in.ctx.projection.PixelToGround({c.foot_box.x + c.foot_box.width - 1, c.foot_row + in.roi.y}, reach);
  if (!left || !right) return false;
  c.width_m = (*left - *right).norm();
  const double feet_height = in.options.ground_rules.feet_height_m;
  // In a dark hall the unlit floor and cast shadows join feet into wide, ragged components whose
  // lowest rows are narrow: the box there.
  if (!(feet_height > 0) || in.shadow_ratio > 0) return !(c.width_m > in.options.ground_rules.max_width_m);
  const auto ankle = in.ctx.projection.EgoToPixel({c.ground.x(), c.ground.y(), feet_height});
  const int foot_v = c.foot_row + in.roi.y;
  const int rows = std::clamp(ankle ? foot_v - static_cast<int>(std::floor(ankle->y())) : c.foot_box.height, 3, std::max(3, c.foot_box.height));
  return !(LowSpanWidthM(c, in, rows) > in.options.ground_rules.max_width_m);
}

// Tall and thin (always passes; the grouping judges it): as wide as its widest span over its
// lowest sixth (not its box, which the lens widens where it bends a tall bar), at the foot row's
// metres per pixel, and as high as its top row at its foot's distance.
bool MeasurePostLike(Candidate& c, const In& in) {
  const ObstacleGroupingOptions& k = in.options.grouping;
  c.post_like = false;
  if (k.post_min_height_m > 0 && k.post_max_width_m > 0) {
    const double width_m = LowSpanWidthM(c, in, std::max(3, c.foot_box.height / 6));
    const auto height = in.ctx.projection.HeightAbove(c.ground, {c.px.x(), static_cast<double>(c.foot_box.y)});
    c.post_like = width_m <= k.post_max_width_m && height && *height >= k.post_min_height_m;
  }
  return true;
}

// The rules of both chains, then `tail`.
std::vector<FootRule> SharedRulesThen(std::initializer_list<FootRule> tail) {
  std::vector<FootRule> rules = {
      {"not_a_found_balls_patch", "a patch of a ball the ball stage found", NotAFoundBallsPatch},
      {"grass_under", "no grass under it", GrassUnder},
      {"grass_beside", "no grass beside it (a ball's patch)", GrassBeside},
      {"lit_field_around", "no lit field around it", LitFieldAround},
      {"dark_enough", "not dark enough against the field around (a shadow?)", DarkEnough},
      {"not_inside_white", "inside something white (a ball's or a body's pattern)", NotInsideWhite},
      {"not_a_shadow", "a shadow (darker than a lit black foot)", NotAShadow},
      {"not_only_a_rim", "a shadow (only its rim is as bright as a lit foot)", NotOnlyARim},
      {"foot_point", "", FootPoint},
  };
  rules.insert(rules.end(), tail.begin(), tail.end());
  return rules;
}

}  // namespace

const std::vector<FootRule>& ImageFootRules() {
  static const std::vector<FootRule> rules = SharedRulesThen({
      {"field_under_it", "no field under it (the own body?)", FieldUnderIt},
  });
  return rules;
}

const std::vector<FootRule>& PosedFootRules() {
  static const std::vector<FootRule> rules = SharedRulesThen({
      {"on_the_ground", "not on the ground", OnTheGround},
      {"in_distance_interval", "outside the distance interval", InDistanceInterval},
      {"something_stands_on_it", "nothing stands on it (a ball's patch or a shadow)", SomethingStandsOnIt},
      {"no_ball_on_it", "a ball stands on it (its shadow or patches)", NoBallOnIt},
      {"not_a_balls_patch", "a dark patch of a ball", NotABallsPatch},
      {"not_wider_than_feet", "wider than a robot's feet", NotWiderThanFeet},
      {"post_like", "", MeasurePostLike},
  });
  return rules;
}

const FootRule& FootRuleNamed(std::string_view name) {
  for (const auto* chain : {&PosedFootRules(), &ImageFootRules()})
    for (const FootRule& r : *chain)
      if (r.name == name) return r;
  throw std::invalid_argument(std::string(__FILE__) + ":" + std::to_string(__LINE__) + ": no obstacle rule " + std::string(name));
}

const FootRule* FirstFailedRule(const std::vector<FootRule>& rules, FootCandidate& candidate, const FootRuleInputs& in) {
  for (const FootRule& r : rules)
    if (!r.passes(candidate, in)) return &r;
  return nullptr;
}

}  // namespace sv::vision::obstacles
