#include "vision/pipeline/pipeline.h"

#include <chrono>

#include <opencv2/imgproc.hpp>

#include "vision/pipeline/frame_context.h"

namespace sv::vision {
namespace {

using Clock = std::chrono::steady_clock;

double Ms(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double, std::milli>(b - a).count(); }

}  // namespace

Pipeline::Pipeline(Camera camera, PipelineConfig config) : camera_(std::move(camera)), config_(std::move(config)) {
  std::string why;
  SV_REQUIRE(config_.Check(&why), why);
}

Detections Pipeline::Process(const Frame& frame) const {
  SV_REQUIRE(frame.bgr.type() == CV_8UC3, "frame " + frame.name + ": expected an 8-bit BGR image");
  SV_REQUIRE(frame.bgr.cols == camera_.width() && frame.bgr.rows == camera_.height(),
             "frame " + frame.name + ": " + std::to_string(frame.bgr.cols) + "x" + std::to_string(frame.bgr.rows) +
                 " does not match the camera's " + std::to_string(camera_.width()) + "x" + std::to_string(camera_.height()));
  const auto t0 = Clock::now();
  Detections out;
  out.frame_index = frame.index;
  out.stamp_s = frame.stamp_s;
  out.frame_name = frame.name;

  const Projection projection(camera_, frame.ego_from_camera);
  FrameContext ctx(frame, projection);
  cv::cvtColor(frame.bgr, ctx.hsv, cv::COLOR_BGR2HSV);
  cv::split(ctx.hsv, ctx.planes);
  InRange(ctx.hsv, config_.green, ctx.green_mask);
  InRange(ctx.hsv, config_.white, ctx.white_mask);
  InRange(ctx.hsv, config_.black, ctx.black_mask);
  const auto t1 = Clock::now();
  out.times.hsv_ms = Ms(t0, t1);

  // The detectors run here, in the paper's order (field boundary, ball, lines, circle, goal
  // posts, obstacles). Until each exists its stage reports nothing.
  out.times.total_ms = Ms(t0, Clock::now());
  return out;
}

}  // namespace sv::vision
