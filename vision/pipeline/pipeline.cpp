#include "vision/pipeline/pipeline.h"

#include <chrono>

namespace sv::vision {
namespace {

using Clock = std::chrono::steady_clock;

double Ms(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double, std::milli>(b - a).count(); }

}  // namespace

Pipeline::Pipeline(Camera camera, PipelineConfig config) : camera_(std::move(camera)), config_(std::move(config)) {
  std::string why;
  SV_REQUIRE(config_.Check(&why), why);
  if (config_.ball.enabled && !config_.ball_model) {
    auto model = DefaultBallModel();
    if (model.ok()) config_.ball_model = model.value();
    else ball_model_problem_ = "no ball detection: the ball model that ships with the tool is unusable: " + model.error();
  }
}

Detections Pipeline::Process(const Frame& frame, PipelineTrace* trace) const {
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
  out.pose_known = frame.has_pose;

  const Projection projection(camera_, frame.ego_from_camera);
  FrameContext ctx(frame, projection);
  StageState state(ctx, out);
  if (trace) {
    *trace = PipelineTrace{};
    state.line_edges = &trace->line_edges;
  }
  auto t = Clock::now();
  for (const PipelineStage& stage : PipelineStages()) {
    stage.run(state, config_);
    const auto now = Clock::now();
    // The first row's time includes the projection and the context set up before it.
    const double ms = Ms(&stage == &PipelineStages().front() ? t0 : t, now);
    out.times.*stage.time_slot += ms;
    if (trace) trace->stage_ms.emplace_back(stage.name, ms);
    t = now;
  }
  if (trace) {
    trace->green_mask = ctx.green_mask;
    trace->white_mask = ctx.white_mask;
    trace->white_relative_mask = ctx.white_relative_mask;
    trace->black_mask = ctx.black_mask;
    trace->field_mask = ctx.field_mask;
    trace->ball_mask = ctx.ball_mask;
  }
  out.times.total_ms = Ms(t0, Clock::now());
  return out;
}

}  // namespace sv::vision
