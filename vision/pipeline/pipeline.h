#pragma once
// Pipeline: one frame (BGR image, timestamp, T_ego_camera) in, one Detections value out. Runs the
// stage table (pipeline_stages.h: the detectors in the paper's order, field boundary, ball, lines,
// circle, goal posts, obstacles) on one thread, converting to HSV once, and records each stage's
// wall time.
#include <memory>
#include <optional>
#include <string>

#include "vision/camera/camera.h"
#include "vision/detectors/field_boundary_detector.h"
#include "vision/detectors/field_line_detector.h"
#include "vision/io/frame.h"
#include "vision/percepts/detections.h"
#include "vision/percepts/frame_context.h"
#include "vision/pipeline/pipeline_config.h"
#include "vision/pipeline/pipeline_stages.h"
#include "vision/pipeline/pipeline_trace.h"

namespace sv::vision {

class Pipeline {
 public:
  // The config is checked here (a bad one is a contract violation: check it with Check() first).
  // Without a config.ball_model the ball stage uses the shipped one (DefaultBallModel()); when that
  // file is missing or broken the pipeline runs without the ball stage and ball_model_problem()
  // says why (naming the file), for the CLI and the GUI to show.
  Pipeline(Camera camera, PipelineConfig config);
  // Empty unless the ball stage is enabled but has no model (see the constructor).
  const std::string& ball_model_problem() const { return ball_model_problem_; }

  // The frame must be CV_8UC3 of the camera's size, its pose (if any) finite. With `trace`, the
  // frame context's masks, the line stage's edges and every stage's time are handed out too
  // (pipeline_trace.h); without one nothing extra is copied or computed.
  Detections Process(const Frame& frame, PipelineTrace* trace = nullptr) const;

  const Camera& camera() const { return camera_; }
  const PipelineConfig& config() const { return config_; }

 private:
  Camera camera_;
  PipelineConfig config_;
  std::string ball_model_problem_;
};

}  // namespace sv::vision
