#include "vision/pipeline/pipeline_stages.h"

#include <algorithm>
#include <tuple>

#include <opencv2/imgproc.hpp>

#include "vision/detectors/ball_detector.h"
#include "vision/detectors/circle_detection.h"
#include "vision/detectors/circle_evidence.h"
#include "vision/detectors/goal_post_detector.h"
#include "vision/detectors/masked_median.h"
#include "vision/detectors/obstacle_detector.h"
#include "vision/detectors/paper_probabilities.h"

namespace sv::vision {
namespace {

// The median S and V of the green pixels inside the field ({-1, -1} with fewer than 100 of them).
std::pair<int, int> GrassMedianSV(const FrameContext& ctx) {
  return MaskedMedians8U(ctx.planes[1], ctx.planes[2], ctx.green_mask, ctx.field_mask, 100);
}

// A colour class whose v_min follows the field's brightness (RelativeWhiteOptions): lowered to
// factor times the grass's median V, never below v_floor; nullopt when that lowers nothing.
std::optional<HsvRange> RelativeToTheField(const HsvRange& range, const FrameContext& ctx, const RelativeWhiteOptions& o) {
  if (!o.enabled || ctx.grass_median_v < 0) return std::nullopt;
  const int v_min = std::clamp(static_cast<int>(o.factor * ctx.grass_median_v), o.v_floor, range.v_min);
  if (v_min >= range.v_min) return std::nullopt;
  HsvRange r = range;
  r.v_min = v_min;
  return r;
}

// The rows' functions, in table order.

void ColoursStage(StageState& s, const PipelineConfig& config) { PrepareColours(s.ctx, config); }

// Its mask and polygon become part of the context for the others.
void FieldBoundaryStage(StageState& s, const PipelineConfig& config) { s.out.field_boundary = PrepareField(s.ctx, config).detection; }

// Candidates, colours and the cascade (the model is resolved when the Pipeline is built).
void BallStage(StageState& s, const PipelineConfig& config) {
  if (!config.ball.enabled || !config.ball_model || s.ctx.field_mask.empty()) return;
  InRange(s.ctx.planes, config.ball_colour, s.ctx.ball_mask);
  BallResult r = DetectBalls(s.ctx, s.ctx.ball_mask, config.ball, *config.ball_model);
  s.ctx.balls = r.balls;
  s.out.balls = std::move(r.balls);
  s.out.ball_candidates = std::move(r.candidates);
}

// On the ground with a pose; without one in image space (field_line_detector.h).
void LinesStage(StageState& s, const PipelineConfig& config) {
  s.lines = DetectFieldLines(s.ctx, config.field_lines, s.line_edges);
  if (!s.lines.image_space) {
    for (const LineDetection& l : s.lines.lines) s.ctx.field_lines_m.push_back({l.a_m, l.b_m});
    s.ctx.line_channel = s.lines.channel;
  }
  s.out.lines = s.lines.Reported(config.field_lines);
}

// Algorithm 1 works on the ground: not without a pose.
void CircleStage(StageState& s, const PipelineConfig& config) {
  if (!s.lines.image_space) s.out.centre_circle = DetectCentreCircle(s.ctx, s.lines, config);
}

void GoalPostsStage(StageState& s, const PipelineConfig& config) { s.out.goal_posts = DetectGoalPosts(s.ctx, config.goal_posts).posts; }

// Without a pose in image space only (obstacle_detector.h).
void ObstaclesStage(StageState& s, const PipelineConfig& config) { s.out.obstacles = DetectObstacles(s.ctx, config.obstacles).obstacles; }

// A "post" standing on a robot is its white body: known only once the robots are (it needs the
// robots' distances, so with a pose only).
void PostsOnRobotsStage(StageState& s, const PipelineConfig& config) {
  if (s.ctx.frame.has_pose) DropPostsOnRobots(s.out.goal_posts, s.out.obstacles, s.ctx.projection, config.goal_posts);
}

}  // namespace

const std::vector<PipelineStage>& PipelineStages() {
  static const std::vector<PipelineStage> kStages = {
      {"hsv", kSlotFrame, kSlotColours, &StageTimes::hsv_ms, ColoursStage},
      {"field boundary", kSlotFrame | kSlotColours, kSlotField, &StageTimes::field_boundary_ms, FieldBoundaryStage},
      {"ball", kSlotFrame | kSlotColours | kSlotField, kSlotBalls, &StageTimes::ball_ms, BallStage},
      {"lines", kSlotFrame | kSlotColours | kSlotField, kSlotLines, &StageTimes::lines_ms, LinesStage},
      {"circle", kSlotFrame | kSlotColours | kSlotField | kSlotLines, kSlotCircle, &StageTimes::circle_ms, CircleStage},
      {"goal posts", kSlotFrame | kSlotColours | kSlotField | kSlotLines, kSlotGoalPosts, &StageTimes::goal_posts_ms, GoalPostsStage},
      {"obstacles", kSlotFrame | kSlotColours | kSlotField | kSlotBalls, kSlotObstacles, &StageTimes::obstacles_ms, ObstaclesStage},
      {"posts on robots", kSlotFrame | kSlotGoalPosts | kSlotObstacles, kSlotGoalPosts, &StageTimes::obstacles_ms, PostsOnRobotsStage},
  };
  return kStages;
}

Detections RunStagesUpTo(const Camera& camera, const Frame& frame, const PipelineConfig& config, uint32_t slot) {
  const Projection projection(camera, frame.ego_from_camera);
  FrameContext ctx(frame, projection);
  Detections out;
  out.frame_index = frame.index;
  out.stamp_s = frame.stamp_s;
  out.frame_name = frame.name;
  out.pose_known = frame.has_pose;
  StageState state(ctx, out);
  for (const PipelineStage& stage : PipelineStages()) {
    stage.run(state, config);
    if (stage.writes & slot) break;
  }
  return out;
}

void PrepareColours(FrameContext& ctx, const PipelineConfig& config) {
  cv::cvtColor(ctx.frame.bgr, ctx.hsv, cv::COLOR_BGR2HSV);
  cv::split(ctx.hsv, ctx.planes);
  InRange(ctx.planes, config.green, ctx.green_mask);
  InRange(ctx.planes, config.white, ctx.white_mask);
  InRange(ctx.planes, config.black, ctx.black_mask);
}

FieldBoundaryResult PrepareField(FrameContext& ctx, const PipelineConfig& config) {
  FieldBoundaryResult field = DetectFieldBoundary(ctx, config.field_boundary);
  ctx.field_mask = std::move(field.field_mask);
  ctx.field_polygon = std::move(field.polygon);
  if (!ctx.field_mask.empty()) std::tie(ctx.grass_median_s, ctx.grass_median_v) = GrassMedianSV(ctx);
  if (const auto white = RelativeToTheField(config.white, ctx, config.relative_white)) InRange(ctx.planes, *white, ctx.white_relative_mask);
  if (config.relative_black.enabled && ctx.grass_median_v >= 0) {
    const int v_max = static_cast<int>(config.relative_black.factor * ctx.grass_median_v);
    if (v_max < config.black.v_max) {
      HsvRange black = config.black;
      black.v_max = std::max(v_max, black.v_min);
      InRange(ctx.planes, black, ctx.black_mask);
    }
  }
  return field;
}

std::optional<CircleDetection> DetectCentreCircle(const FrameContext& ctx, const FieldLineResult& lines, const PipelineConfig& config) {
  const CentreCircleOptions& cc = config.centre_circle;
  // The short merged lines (the paper), then the accepted segments before merging.
  std::vector<Segment2> short_lines;
  std::vector<const LineDetection*> short_sources;
  for (const LineDetection& l : lines.lines)
    if (l.length_m() < cc.max_segment_length_m) {
      short_lines.push_back({l.a_m, l.b_m});
      short_sources.push_back(&l);
    }
  std::vector<LineDetection> unmerged;  // the accepted segments' ground ends and check counts
  if (cc.unmerged_segments) {
    unmerged.reserve(lines.accepted.size());
    for (const LineCandidate& a : lines.accepted) {
      if (a.ground.Length() >= cc.max_segment_length_m) continue;
      LineDetection& d = unmerged.emplace_back();  // reserved: the addresses stay valid
      d.a_m = a.ground.a;
      d.b_m = a.ground.b;
      d.v_g = a.v_g;
      d.v_e = a.v_e;
      short_lines.push_back(a.ground);
      short_sources.push_back(&d);
    }
  }
  CircleCheck shows;
  if (cc.check_image)
    shows = [&](const Eigen::Vector2d& c) { return CircleEvidenceInImage(ctx, c, cc.fit.radius_m, cc.evidence).Shows(cc.evidence); };
  const auto fit = DetectCircle(short_lines, cc.fit, shows);
  if (!fit) return std::nullopt;
  CircleDetection c;
  c.center_m = fit->center;
  c.points = static_cast<int>(fit->points.size());
  std::vector<double> vg, ve;
  for (int i : fit->segments) {
    vg.push_back(short_sources[static_cast<size_t>(i)]->v_g);
    ve.push_back(short_sources[static_cast<size_t>(i)]->v_e);
  }
  const double vm = 2.0 * config.field_lines.check_points;
  c.probability = CircleProbability(vg, ve, vm, vm, fit->spread_m, cc.fit.radius_m);
  if (const auto px = ctx.projection.EgoToPixel({c.center_m.x(), c.center_m.y(), 0.0});
      px && ctx.projection.camera().model().InImage(*px)) {
    c.center_px = *px;
    c.center_in_image = true;
  }
  return c;
}

}  // namespace sv::vision
