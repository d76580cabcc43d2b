#include "vision/evaluation/frame_scorer.h"

#include <cmath>
#include <optional>
#include <string>

#include "vision/core/error.h"
#include "vision/evaluation/matching.h"

namespace sv::vision {
namespace {

constexpr double kDegToRad = M_PI / 180.0;

// Adds the outcome of a point matching to `score`: `observable[t]` says which truths count.
void CountPointMatches(const PointMatching& m, const std::vector<bool>& observable, FeatureScore& score) {
  std::vector<bool> found(observable.size(), false);
  for (size_t d = 0; d < m.truth_of_detection.size(); ++d) {
    if (m.truth_of_detection[d] >= 0)
      found[static_cast<size_t>(m.truth_of_detection[d])] = true;
    else if (!m.near_any_truth[d])
      ++score.false_positives;
  }
  for (size_t t = 0; t < observable.size(); ++t) {
    if (!observable[t]) continue;
    ++score.instances;
    if (found[t]) ++score.found;
  }
  score.frames = score.instances > 0 ? 1 : 0;
  score.detections = static_cast<int64_t>(m.truth_of_detection.size());
}

FeatureScore ScoreBoundary(const FrameTruth& truth, const Detections& det, const cv::Mat& mask,
                           const EvaluationOptions& o, std::optional<double>& iou_out) {
  FeatureScore s;
  const bool observable = truth.field_boundary.observable;
  s.instances = s.frames = observable ? 1 : 0;
  if (!det.field_boundary.found) return s;
  SV_REQUIRE(!mask.empty(), "a found field boundary needs the true field mask of its frame");
  s.detections = 1;
  const double iou = PolygonMaskIoU(det.field_boundary.polygon_px, mask);
  iou_out = iou;
  if (observable && iou >= o.boundary_min_iou) s.found = 1;
  if (iou < o.boundary_false_positive_iou) s.false_positives = 1;
  return s;
}

FeatureScore ScoreBalls(const FrameTruth& truth, const Detections& det, const EvaluationOptions& o) {
  std::vector<Eigen::Vector2d> d, t;
  std::vector<double> tol;
  std::vector<bool> obs;
  for (const auto& b : det.balls) d.push_back(b.center_px);
  for (const auto& b : truth.balls) {
    t.push_back(b.center_px);
    tol.push_back(b.projected ? o.ball_radius_fraction * b.radius_px : -1.0);  // unprojected: matches nothing
    obs.push_back(b.observable);
  }
  FeatureScore s;
  CountPointMatches(MatchNearest(d, t, tol), obs, s);
  return s;
}

namespace {

// Point features matched in the ground plane within one radius: each detection is mapped to its
// ego point, each true object to its ego point and observability.
template <typename Detected, typename True, typename DetPoint, typename TruePoint>
FeatureScore ScoreGroundPoints(const std::vector<Detected>& detected, const std::vector<True>& truth, double radius_m,
                               DetPoint&& det_point, TruePoint&& true_point) {
  std::vector<Eigen::Vector2d> d, t;
  std::vector<bool> obs;
  for (const auto& x : detected) d.push_back(det_point(x));
  for (const auto& x : truth) {
    t.push_back(true_point(x));
    obs.push_back(x.observable);
  }
  FeatureScore s;
  CountPointMatches(MatchNearest(d, t, std::vector<double>(t.size(), radius_m)), obs, s);
  return s;
}

template <typename T>
std::vector<T> AsList(const std::optional<T>& x) {
  return x ? std::vector<T>{*x} : std::vector<T>{};
}

}  // namespace

FeatureScore ScoreCircle(const FrameTruth& truth, const Detections& det, const EvaluationOptions& o) {
  return ScoreGroundPoints(AsList(det.centre_circle), AsList(truth.centre_circle), o.circle_max_distance_m,
                           [](const CircleDetection& c) { return c.center_m; }, [](const TruthCircle& c) { return c.center_m; });
}

FeatureScore ScorePosts(const FrameTruth& truth, const Detections& det, const EvaluationOptions& o) {
  return ScoreGroundPoints(det.goal_posts, truth.goal_posts, o.goal_post_max_distance_m,
                           [](const GoalPostDetection& g) { return g.base_m; }, [](const TruthGoalPost& g) { return g.base_m; });
}

FeatureScore ScoreRobots(const FrameTruth& truth, const Detections& det, const EvaluationOptions& o) {
  return ScoreGroundPoints(det.obstacles, truth.robots, o.robot_max_distance_m,
                           [](const ObstacleDetection& ob) { return ob.ego_m; }, [](const TruthRobot& r) { return r.ego_m; });
}

FeatureScore ScoreLines(const FrameTruth& truth, const Detections& det, const std::vector<FieldSegment>& marks,
                        const EvaluationOptions& o) {
  const double max_angle = o.line_max_angle_deg * kDegToRad;
  // Success: credit each detection to the painted line whose piece it covers the most (ties: the
  // lower index), and there to every piece it covers: a line the merge bridged across an occluder
  // (the paper merges "to cover those line segments that might be partially occluded by another
  // robot") finds both visible pieces of that one line, never pieces of another line.
  std::vector<std::vector<Interval>> credited(truth.lines.size());
  for (const auto& l : det.lines) {
    int best = -1;
    Interval best_interval;
    std::vector<std::optional<Interval>> covered(truth.lines.size());
    for (size_t i = 0; i < truth.lines.size(); ++i) {
      covered[i] = CoveredInterval(truth.lines[i].a_m, truth.lines[i].b_m, l.a_m, l.b_m, o.line_max_distance_m, max_angle);
      if (covered[i] && (best < 0 || covered[i]->length() > best_interval.length())) {
        best = static_cast<int>(i);
        best_interval = *covered[i];
      }
    }
    if (best < 0) continue;
    for (size_t i = 0; i < truth.lines.size(); ++i)
      if (covered[i] && truth.lines[i].name == truth.lines[static_cast<size_t>(best)].name) credited[i].push_back(*covered[i]);
  }
  FeatureScore s;
  for (size_t i = 0; i < truth.lines.size(); ++i) {
    const TruthLine& piece = truth.lines[i];
    if (!piece.observable) continue;
    ++s.instances;
    const double length = (piece.b_m - piece.a_m).norm();
    if (length > 0 && UnionLength(credited[i]) >= o.line_min_coverage * length) ++s.found;
  }
  s.frames = s.instances > 0 ? 1 : 0;

  // False positives: detections mostly off every true marking.
  TrueLineMarkings markings;
  for (const auto& l : truth.field_lines) markings.straight_lines.push_back({l.a_m, l.b_m, l.name});
  if (truth.centre_circle) {
    markings.circle_center_m = truth.centre_circle->center_m;
    markings.circle_radius_m = truth.centre_circle->radius_m;
  }
  markings.marks = marks;
  for (const auto& l : det.lines) {
    const double share =
        OnMarkingsShare(l.a_m, l.b_m, markings, o.line_max_distance_m, max_angle, o.mark_max_distance_m);
    if (share < o.line_min_on_field_share) ++s.false_positives;
  }
  s.detections = static_cast<int64_t>(det.lines.size());
  return s;
}

}  // namespace

std::vector<FieldSegment> MarksInEgo(const FieldDimensions& field, const FieldPose& pose) {
  const Eigen::Isometry2d ego_from_field = pose.FieldFromEgo().inverse();
  std::vector<FieldSegment> out = FieldMarks(field);
  for (auto& m : out) {
    m.a = ego_from_field * m.a;
    m.b = ego_from_field * m.b;
  }
  return out;
}

FrameScore ScoreFrame(const FrameTruth& truth, const Detections& given, const cv::Mat& field_mask,
                      const std::vector<FieldSegment>& marks_in_ego, const EvaluationOptions& options) {
  std::string why;
  SV_REQUIRE(options.Check(&why), why);
  const Detections* use = &given;
  Detections image_only;
  if (!given.pose_known) {  // ego coordinates are not meaningful: score only the image-space features
    image_only = given;
    image_only.lines.clear();
    image_only.centre_circle.reset();
    image_only.goal_posts.clear();
    image_only.obstacles.clear();
    use = &image_only;
  }
  const Detections& detections = *use;
  FrameScore out;
  out.features[Feature::kFieldBoundary] = ScoreBoundary(truth, detections, field_mask, options, out.boundary_iou);
  out.features[Feature::kBall] = ScoreBalls(truth, detections, options);
  out.features[Feature::kFieldLines] = ScoreLines(truth, detections, marks_in_ego, options);
  out.features[Feature::kCentreCircle] = ScoreCircle(truth, detections, options);
  out.features[Feature::kGoalPosts] = ScorePosts(truth, detections, options);
  out.features[Feature::kRobots] = ScoreRobots(truth, detections, options);
  return out;
}

}  // namespace sv::vision
