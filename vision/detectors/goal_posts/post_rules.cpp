#include "vision/detectors/goal_posts/post_rules.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <opencv2/imgproc.hpp>

#include "vision/detectors/goal_post_detector.h"
#include "vision/detectors/goal_posts/base.h"
#include "vision/detectors/goal_posts/post_measures.h"

namespace sv::vision::goal_posts {

namespace {

using Candidate = PostCandidate;
using In = PostRuleInputs;

// ---- Both chains ----

// Base inside the field: within base_field_margin_px of the field mask (the mask dilated by a
// square, tested only where the base is).
bool BaseInField(Candidate& c, const In& in) {
  const cv::Mat& field = in.ctx.field_mask;
  if (field.empty() || !in.ctx.projection.camera().model().InImage(c.base_px)) return false;
  const int m = in.options.base.base_field_margin_px;
  const cv::Point p(cvRound(std::clamp(c.base_px.x(), 0.0, field.cols - 1.0)), cvRound(std::clamp(c.base_px.y(), 0.0, field.rows - 1.0)));
  const cv::Rect window = cv::Rect(p.x - m, p.y - m, 2 * m + 1, 2 * m + 1) & cv::Rect(0, 0, field.cols, field.rows);
  return cv::countNonZero(field(window)) > 0;
}

// Hue homogeneity: white robots have coloured parts, posts do not. The window stays inside the
// post: its half-size and the shift into the post follow the post's expected width in the image
// (without a pose: the configured window).
bool HueHomogeneous(Candidate& c, const In& in) {
  const GoalPostAppearanceOptions& a = in.options.appearance;
  const Camera& cam = in.ctx.projection.camera();
  int window = a.hue_window_px, shift = a.hue_window_px;
  if (in.ctx.frame.has_pose) {
    // (Still fx * diameter / distance, not the width through the lens: that would change detections.)
    const double pinhole_width_px = cam.model().fx() * in.options.post_diameter_m / std::max(0.3, c.base_m.norm());
    window = std::clamp(static_cast<int>(0.3 * pinhole_width_px), 1, a.hue_window_px);
    shift = std::clamp(static_cast<int>(std::lround(0.5 * pinhole_width_px)), 1, 3 * a.hue_window_px);
  }
  int changes = 0;
  for (int k = 0; k < a.hue_points; ++k) {
    const Eigen::Vector2d q = c.bottom_n + (c.top_n - c.bottom_n) * ((k + 0.5) / a.hue_points);
    const auto q_px = cam.NormalizedToPixel(q);
    if (!q_px || !cam.model().InImage(*q_px)) continue;
    const cv::Point p = IntoThePost(in.white_mask, cv::Point(cvRound(q_px->x()), cvRound(q_px->y())), shift, window + shift);
    if (WindowShowsColour(in.ctx.frame.bgr, in.ctx.planes, p, window, in.options)) ++changes;
  }
  return changes <= a.max_hue_changes;
}

// A bright bar as wide as a post (min_bar_fraction; 0 = off). With a pose the width is the one
// at the base; without one (no_pose_bar_test; off: passes) the crossbar test has made the
// candidate span the post from base to crossbar: its width is its length times the post's
// diameter over the goal's height.
bool BrightBar(Candidate& c, const In& in) {
  const GoalPostOptions& o = in.options;
  const bool posed = in.ctx.frame.has_pose;
  if (!posed && o.image_rules.no_pose_bar_test)
    c.width_px = std::max(2.0, (c.top_px - c.base_px).norm() * o.post_diameter_m / o.goal_height_m);
  if (!(posed || o.image_rules.no_pose_bar_test) || !(o.appearance.min_bar_fraction > 0)) return true;
  return BarFraction(in.ctx.planes[2], in.ctx.projection.camera(), c.base_px, c.top_px, c.width_px, o.appearance.bar_contrast) >=
         o.appearance.min_bar_fraction;
}

// ---- With a pose ----

bool BaseOnGround(Candidate& c, const In& in) {
  const auto base = in.ctx.projection.NormalizedToPlane(c.bottom_n, 0.0, in.options.max_distance_m + 1.0);
  if (!base) return false;
  c.base_m = base->head<2>();
  return true;
}

bool BaseNearEnough(Candidate& c, const In& in) { return c.base_m.norm() <= in.options.max_distance_m; }

// Where a post standing at the base would have its top (dropped without a record when that does
// not project), and how long it would be: full, and as far as it is in the image.
bool ExpectedTopProjects(Candidate& c, const In& in) {
  const Eigen::Vector3d base3(c.base_m.x(), c.base_m.y(), 0.0);
  const auto top_expected_n = in.ctx.projection.EgoToNormalized(base3 + Eigen::Vector3d(0, 0, in.options.goal_height_m));
  if (!top_expected_n) return false;
  c.top_expected_n = *top_expected_n;
  return true;
}

// Hough often finds only part of a post (its top against a white wall, its middle crossed by the
// net): walk on up it, at most to the top of a post standing at this base (extend_up; always passes).
bool ExtendUp(Candidate& c, const In& in) {
  const GoalPostOptions& o = in.options;
  const Camera& cam = in.ctx.projection.camera();
  if (o.posed_rules.extend_up) {
    if (const auto top_expected_px = cam.NormalizedToPixel(c.top_expected_n)) {
      const int steps = static_cast<int>((*top_expected_px - c.base_px).norm() - (c.top_px - c.base_px).norm());
      if (steps > 0) {
        const Eigen::Vector2d up_px = ExtendDown(in.white_mask, in.ctx.planes[2], in.ctx.planes[1], c.top_px, c.base_px,
                                                 o.base.base_search_gap_px, o.base.extend_max_saturation, steps);
        if (const auto n = cam.PixelToNormalized(up_px)) {
          c.top_px = up_px;
          c.top_n = *n;
        }
      }
    }
    c.length_n = (c.top_n - c.bottom_n).norm();
  }
  c.full_n = (c.top_expected_n - c.bottom_n).norm();
  c.visible_n = 0.0;
  for (int k = 1; k <= 24; ++k) {
    const Eigen::Vector2d q = c.bottom_n + (c.top_expected_n - c.bottom_n) * (k / 24.0);
    const auto q_px = cam.NormalizedToPixel(q);
    if (!q_px || !cam.model().InImage(*q_px)) break;
    c.visible_n = c.full_n * k / 24.0;
  }
  return true;
}

bool LongEnoughForItsDistance(Candidate& c, const In& in) {
  return !(c.length_n < in.options.posed_rules.min_length_ratio * std::max(c.visible_n, 1e-9));
}

// Not longer than max_length_ratio of the full post; with trim_long a longer one (that ran on up
// past the crossbar into a white wall above the goal) is cut at the expected top and passes.
bool NotTooLongForItsDistance(Candidate& c, const In& in) {
  const GoalPostPosedRuleOptions& p = in.options.posed_rules;
  if (!(c.length_n > p.max_length_ratio * c.full_n)) return true;
  if (!p.trim_long) return false;
  const Eigen::Vector2d cut_n = c.bottom_n + (c.top_n - c.bottom_n) * (c.full_n / c.length_n);
  const auto cut_px = in.ctx.projection.camera().NormalizedToPixel(cut_n);
  if (!cut_px) return false;
  c.top_n = cut_n;
  c.top_px = *cut_px;
  c.length_n = c.full_n;
  return true;
}

bool TopAtImageEdge(const Candidate& c, const In& in) { return !in.ctx.projection.camera().model().InImage(c.top_px, 4.0); }

// The top reaches min_height_ratio of the goal's height (its ray's closest approach to the vertical
// through the base), unless the image edge cuts it; a post seen only in part (its top lost against
// a white wall or in the dark) still has its crossbar: one found near the expected top rescues it.
bool TopHighEnough(Candidate& c, const In& in) {
  if (TopAtImageEdge(c, in)) return true;
  const GoalPostOptions& o = in.options;
  const double height = in.ctx.projection.HeightAboveNormalized(c.base_m, c.top_n).value_or(0.0);
  const Eigen::Vector3d base3(c.base_m.x(), c.base_m.y(), 0.0);
  return !(height < o.posed_rules.min_height_ratio * o.goal_height_m) ||
         CrossbarNear(in.crossbar_ends_px, in.ctx.projection, base3, c.base_px, o);
}

bool TopAboveHorizon(Candidate& c, const In& in) {
  return TopAtImageEdge(c, in) || in.ctx.projection.NormalizedToRay(c.top_n)->z() > 0.0;
}

// A painted line crosses the ground ring around the post's middle at its base (require_line_at_base),
// clearly, or faintly where the field-line stage found one; sets the post's width in the image.
// Without it the candidate may still pass by a line through its base (LineThroughBase, last in
// the chain for it costs most): rejected here only when that test is off.
bool LineAtBaseOrLater(Candidate& c, const In& in) {
  const GoalPostOptions& o = in.options;
  const GoalPostPosedRuleOptions& p = o.posed_rules;
  const Projection& proj = in.ctx.projection;
  c.width_px = PostWidthPx(proj, c.base_m, o.post_diameter_m);
  c.line_at_base = !p.require_line_at_base;
  c.centre_px = c.base_px;
  c.centre_m = c.base_m;
  if (!c.line_at_base) {
    // The segment may run along one side of the post: the ring is centred on the post's middle.
    if (const auto to_middle = ShiftToPostMiddle(in.white_mask, c.base_px, c.top_px, c.width_px); to_middle) {
      const Eigen::Vector2d centre(c.base_px.x() + *to_middle, c.base_px.y());
      if (const auto g = proj.PixelToGround(centre, o.max_distance_m + 1.0)) {
        c.centre_px = centre;
        c.centre_m = *g;
      }
    }
    const int contrast = LineAtBase(in.ctx, c.centre_m, c.centre_px, c.top_px + (c.centre_px - c.base_px), c.width_px, o);
    c.line_at_base = contrast >= p.base_line_contrast ||
                     (contrast >= p.found_line_contrast &&
                      std::any_of(in.ctx.field_lines_m.begin(), in.ctx.field_lines_m.end(),
                                  [&](const Segment2& l) { return DistanceToSegment(c.centre_m, l) < p.base_on_found_line_m; }));
  }
  return c.line_at_base || p.line_through_min_t > 0;
}

// A post stands on the field: just under its base (2..5 px, as wide as the post) at least
// min_field_under_base is grass or the painted line, not the grey leg of a white robot whose body
// the candidate ran down (0 = off).
bool FieldUnderBase(Candidate& c, const In& in) {
  const double min_share = in.options.posed_rules.min_field_under_base;
  if (!(min_share > 0)) return true;
  const cv::Mat& green = in.ctx.green_mask;
  const int half = std::max(1, static_cast<int>(std::lround(0.5 * c.width_px)));
  const int u0 = cvRound(c.base_px.x()), v0 = cvRound(c.base_px.y());
  int under = 0, field_under = 0;
  for (int v = v0 + 2; v <= v0 + 5 && v < green.rows; ++v)
    for (int u = std::max(0, u0 - half); u <= std::min(green.cols - 1, u0 + half); ++u) {
      ++under;
      field_under += (green.at<uint8_t>(v, u) | in.white_mask.at<uint8_t>(v, u)) != 0;
    }
  return !(under > 0 && field_under < min_share * under);
}

// Beyond crossbar_distance_m a crossbar end is near where a post standing at the base has its top.
bool CrossbarNearExpectedTop(Candidate& c, const In& in) {
  if (!(c.base_m.norm() > in.options.posed_rules.crossbar_distance_m)) return true;
  return CrossbarNear(in.crossbar_ends_px, in.ctx.projection, Eigen::Vector3d(c.base_m.x(), c.base_m.y(), 0.0), c.base_px, in.options);
}

bool LineThroughTheBase(Candidate& c, const In& in) {
  const double min_t = in.options.posed_rules.line_through_min_t;
  return c.line_at_base || !(LineThroughBase(in.ctx, c.centre_m, c.centre_px, c.width_px, in.options, min_t) < min_t);
}

// ---- Without a pose ----

bool LongEnoughInPixels(Candidate& c, const In& in) {
  return !((c.top_px - c.base_px).norm() < in.options.image_rules.no_pose_min_length_px);
}

// The top stands above the field's edge (the horizon's stand-in).
bool TopOutsideField(Candidate& c, const In& in) {
  const cv::Mat& field = in.ctx.field_mask;
  const cv::Point top(cvRound(std::clamp(c.top_px.x(), 0.0, field.cols - 1.0)), cvRound(std::clamp(c.top_px.y(), 0.0, field.rows - 1.0)));
  return field.at<uint8_t>(top) == 0;
}

// A post stands at the field's far edge and rises above it: at least no_pose_min_above_field of ten
// points along it are outside the field (a line painted on the field, near-vertical in the image,
// lies inside it). 0 = off.
bool MostlyAboveField(Candidate& c, const In& in) {
  const double min_share = in.options.image_rules.no_pose_min_above_field;
  if (!(min_share > 0)) return true;
  const cv::Mat& field = in.ctx.field_mask;
  const Tally outside = TallyAlong(c.base_px, c.top_px, [&](const Eigen::Vector2d& q) -> std::optional<bool> {
    const int u = cvRound(q.x()), v = cvRound(q.y());
    if (u < 0 || v < 0 || u >= field.cols || v >= field.rows) return std::nullopt;
    return field.at<uint8_t>(v, u) == 0;
  });
  return !(outside.seen > 0 && outside.held < min_share * outside.seen);
}

// No distance to judge the length by: the goal's crossbar must be there instead, an end within
// crossbar_search_ratio of the candidate's length of its top (no_pose_require_crossbar).
bool CrossbarAtTop(Candidate& c, const In& in) {
  if (!in.options.image_rules.no_pose_require_crossbar) return true;
  const double radius = in.options.appearance.crossbar_search_ratio * (c.top_px - c.base_px).norm();
  return std::any_of(in.crossbar_ends_px.begin(), in.crossbar_ends_px.end(),
                     [&](const Eigen::Vector2d& e) { return (e - c.top_px).norm() < radius; });
}

// Its base stands on the field boundary or inside the field (no_pose_base_on_field): not above the
// field polygon's top edge at its column by more than no_pose_base_tolerance of its length.
bool BaseNotAboveField(Candidate& c, const In& in) {
  const GoalPostImageRuleOptions& i = in.options.image_rules;
  if (!i.no_pose_base_on_field) return true;
  const cv::Mat& field = in.ctx.field_mask;
  const int u = std::clamp(cvRound(c.base_px.x()), 0, field.cols - 1);
  int top = 0;
  while (top < field.rows && field.at<uint8_t>(top, u) == 0) ++top;
  return top < field.rows && c.base_px.y() >= top - i.no_pose_base_tolerance * (c.top_px - c.base_px).norm();
}

// It meets its crossbar (no_pose_crossbar_bar): along a crossbar candidate with an end near its top
// (as crossbar_at_top), from one post width beyond the top over no_pose_min_crossbar_ratio of its
// length, a bright bar as thick as the post (BarFraction >= min_bar_fraction).
bool CrossbarIsABar(const Candidate& c, const In& in) {
  const GoalPostOptions& o = in.options;
  const double length = (c.top_px - c.base_px).norm();
  const double radius = o.appearance.crossbar_search_ratio * length;
  const double width = std::max(2.0, length * o.post_diameter_m / o.goal_height_m);
  const double reach = o.image_rules.no_pose_min_crossbar_ratio * length;
  for (const Segment2& s : in.crossbars_px)
    for (const bool a_near : {true, false}) {
      const Eigen::Vector2d near = a_near ? s.a : s.b, far = a_near ? s.b : s.a;
      if (!((near - c.top_px).norm() < radius) || (far - near).norm() < 1.0) continue;
      const Eigen::Vector2d along = (far - near).normalized();
      const Eigen::Vector2d from = c.top_px + along * width;
      if (BarFraction(in.ctx.planes[2], in.ctx.projection.camera(), from, from + along * reach, width, o.appearance.bar_contrast) >=
          o.appearance.min_bar_fraction)
        return true;
    }
  return false;
}

// It has a partner among the candidates that passed the rules before this one.
bool HasPartner(const Candidate& c, const In& in) {
  return in.peers && std::any_of(in.peers->begin(), in.peers->end(), [&](const PostCandidate& p) { return GoalPartners(c, p, in.options); });
}

// What makes a goal: with no_pose_crossbar_bar its crossbar is a bright bar as thick as the post,
// with no_pose_require_partner it has a partner; with both, either does (a post whose partner is
// hidden or out of the image still meets its crossbar; a crossbar lost against a white wall still
// spans to the partner). Passes with neither on.
bool CrossbarBarOrPartner(Candidate& c, const In& in) {
  const GoalPostImageRuleOptions& i = in.options.image_rules;
  if (!i.no_pose_crossbar_bar && !i.no_pose_require_partner) return true;
  return (i.no_pose_crossbar_bar && CrossbarIsABar(c, in)) || (i.no_pose_require_partner && HasPartner(c, in));
}

constexpr std::string_view kOutside = "base outside the field";
constexpr std::string_view kHue = "hue not homogeneous (a white robot?)";
constexpr std::string_view kBar = "not a bright bar as wide as a post";
constexpr std::string_view kNoLine = "no field line at the base (a net frame?)";
constexpr std::string_view kNoCrossbar = "no crossbar near the top";

}  // namespace

const std::vector<PostRule>& PosedPostRules() {
  static const std::vector<PostRule> rules = {
      {"base_in_field", kOutside, BaseInField},
      {"base_on_ground", "base above the horizon", BaseOnGround},
      {"base_near_enough", "base too far", BaseNearEnough},
      {"expected_top_projects", "", ExpectedTopProjects},
      {"extend_up", "", ExtendUp},
      {"long_enough_for_its_distance", "too short for its distance", LongEnoughForItsDistance},
      {"not_too_long_for_its_distance", "too long for its distance", NotTooLongForItsDistance},
      {"top_high_enough", "top too low for a post (a robot?)", TopHighEnough},
      {"top_above_horizon", "top below the horizon", TopAboveHorizon},
      {"line_at_base", kNoLine, LineAtBaseOrLater},
      {"field_under_base", "not standing on the field (a robot's body?)", FieldUnderBase},
      {"crossbar_near_expected_top", kNoCrossbar, CrossbarNearExpectedTop},
      {"hue_homogeneous", kHue, HueHomogeneous},
      {"bright_bar", kBar, BrightBar},
      {"line_through_base", kNoLine, LineThroughTheBase},
  };
  return rules;
}

const std::vector<PostRule>& ImagePostRules() {
  static const std::vector<PostRule> rules = {
      {"base_in_field", kOutside, BaseInField},
      {"base_not_above_field", "base above the field's edge", BaseNotAboveField},
      {"long_enough_in_pixels", "too short", LongEnoughInPixels},
      {"top_outside_field", "top inside the field", TopOutsideField},
      {"mostly_above_field", "mostly inside the field (a painted line?)", MostlyAboveField},
      {"crossbar_at_top", kNoCrossbar, CrossbarAtTop},
      {"hue_homogeneous", kHue, HueHomogeneous},
      {"bright_bar", kBar, BrightBar},
      {"crossbar_bar_or_partner", "neither a crossbar bar nor a partner post (no goal)", CrossbarBarOrPartner, /*needs_peers=*/true},
  };
  return rules;
}

const std::vector<PostRule>& PostRulesFor(const FrameContext& ctx) { return ctx.frame.has_pose ? PosedPostRules() : ImagePostRules(); }

const PostRule& PostRuleNamed(std::string_view name) {
  for (const auto* chain : {&PosedPostRules(), &ImagePostRules()})
    for (const PostRule& r : *chain)
      if (r.name == name) return r;
  throw std::invalid_argument(std::string(__FILE__) + ":" + std::to_string(__LINE__) + ": no goal-post rule " + std::string(name));
}

const PostRule* FirstFailedRule(const std::vector<PostRule>& rules, size_t begin, size_t end, PostCandidate& candidate,
                                const PostRuleInputs& in) {
  for (size_t k = begin; k < end && k < rules.size(); ++k)
    if (!rules[k].passes(candidate, in)) return &rules[k];
  return nullptr;
}

bool GoalPartners(const PostCandidate& a, const PostCandidate& b, const GoalPostOptions& o) {
  const GoalPostImageRuleOptions& i = o.image_rules;
  const double la = (a.top_px - a.base_px).norm(), lb = (b.top_px - b.base_px).norm();
  const double longer = std::max(la, lb), shorter = std::min(la, lb);
  if (!(shorter > 0) || longer > i.no_pose_partner_max_length_ratio * shorter) return false;
  const double gap = std::abs(a.base_px.x() - b.base_px.x());
  if (gap < 2.0 * longer * o.post_diameter_m / o.goal_height_m || gap < o.set_filters.duplicate_distance_px) return false;
  const double tolerance = i.no_pose_partner_tolerance * longer;
  if (gap > o.goal_width_m / o.goal_height_m * longer + tolerance) return false;
  return std::abs(a.base_px.y() - b.base_px.y()) <= i.no_pose_partner_camera_ratio * (longer - shorter) + tolerance;
}

}  // namespace sv::vision::goal_posts
