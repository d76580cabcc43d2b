#include "vision/pipeline/pipeline.h"

#include <chrono>

#include <opencv2/imgproc.hpp>

#include "vision/detectors/circle_detection.h"
#include "vision/detectors/circle_evidence.h"
#include "vision/detectors/paper_probabilities.h"
#include "vision/pipeline/frame_context.h"

namespace sv::vision {
namespace {

using Clock = std::chrono::steady_clock;

double Ms(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double, std::milli>(b - a).count(); }

// Lowers white's v_min to RelativeWhiteOptions::factor times the field's median V (see there).
void AdaptWhiteToTheField(FrameContext& ctx, const PipelineConfig& config) {
  cv::Mat grass;
  cv::bitwise_and(ctx.green_mask, ctx.field_mask, grass);
  const int channels[] = {0};
  const int bins[] = {256};
  const float range[] = {0, 256};
  const float* ranges[] = {range};
  cv::Mat hist;
  cv::calcHist(&ctx.planes[2], 1, channels, grass, hist, 1, bins, ranges);
  const double total = cv::sum(hist)[0];
  if (total < 100) return;
  double seen = 0;
  int median = 0;
  for (; median < 255 && seen + hist.at<float>(median) < total / 2; ++median) seen += hist.at<float>(median);
  const int v_min = std::clamp(static_cast<int>(config.relative_white.factor * median), config.relative_white.v_floor, config.white.v_min);
  if (v_min >= config.white.v_min) return;
  HsvRange white = config.white;
  white.v_min = v_min;
  InRange(ctx.planes, white, ctx.white_relative_mask);
}

}  // namespace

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
  if (config.relative_white.enabled && !ctx.field_mask.empty()) AdaptWhiteToTheField(ctx, config);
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

Pipeline::Pipeline(Camera camera, PipelineConfig config) : camera_(std::move(camera)), config_(std::move(config)) {
  std::string why;
  SV_REQUIRE(config_.Check(&why), why);
}

Detections Pipeline::Process(const Frame& frame) const {
  SV_REQUIRE(frame.bgr.type() == CV_8UC3, "frame " + frame.name + ": expected an 8-bit BGR image");
  SV_REQUIRE(frame.bgr.cols == camera_.width() && frame.bgr.rows == camera_.height(),
             "frame " + frame.name + ": " + std::to_string(frame.bgr.cols) + "x" + std::to_string(frame.bgr.rows) +
                 " does not match the camera's " + std::to_string(camera_.width()) + "x" + std::to_string(camera_.height()));
  SV_REQUIRE(!frame.has_pose || frame.ego_from_camera.matrix().allFinite(),
             "frame " + frame.name + ": the camera pose is not finite (NaN or infinity in T_ego_camera)");
  const auto t0 = Clock::now();
  Detections out;
  out.frame_index = frame.index;
  out.stamp_s = frame.stamp_s;
  out.frame_name = frame.name;

  const Projection projection(camera_, frame.ego_from_camera);
  FrameContext ctx(frame, projection);
  PrepareColours(ctx, config_);
  out.pose_known = frame.has_pose;
  auto t = Clock::now();
  out.times.hsv_ms = Ms(t0, t);
  auto lap = [&t](double& slot) {
    const auto now = Clock::now();
    slot = Ms(t, now);
    t = now;
  };

  // 1. Field boundary: its mask and polygon become part of the context for the others.
  out.field_boundary = PrepareField(ctx, config_).detection;
  lap(out.times.field_boundary_ms);

  // 2. Ball: candidates and the HOG/AdaBoost cascade come with the ball issue; nothing yet.
  lap(out.times.ball_ms);

  // 3. Field lines (on the ground: not without a pose).
  FieldLineResult lines = frame.has_pose ? DetectFieldLines(ctx, config_.field_lines) : FieldLineResult{};
  for (const LineDetection& l : lines.lines) ctx.field_lines_m.push_back({l.a_m, l.b_m});
  lap(out.times.lines_ms);

  // 4. Centre circle: Algorithm 1 over the short lines, eq. (2).
  out.centre_circle = DetectCentreCircle(ctx, lines, config_);
  out.lines = lines.Reported(config_.field_lines);
  lap(out.times.circle_ms);

  // 5. Goal posts.
  out.goal_posts = DetectGoalPosts(ctx, config_.goal_posts).posts;
  lap(out.times.goal_posts_ms);

  // 6. Obstacles (without a pose in image space only: obstacle_detector.h).
  out.obstacles = DetectObstacles(ctx, config_.obstacles).obstacles;
  // A "post" standing on a robot is its white body: known only now that the robots are (it needs
  // the robots' distances).
  if (frame.has_pose) DropPostsOnRobots(out.goal_posts, out.obstacles, projection, config_.goal_posts);
  lap(out.times.obstacles_ms);

  out.times.total_ms = Ms(t0, Clock::now());
  return out;
}

}  // namespace sv::vision
