#pragma once
// Pipeline: one frame (BGR image, timestamp, T_ego_camera) in, one Detections value out. Runs the
// stage table (pipeline_stages.h: the detectors in the paper's order, field boundary, ball, lines,
// circle, goal posts, obstacles) on one thread, converting to HSV once, and records each stage's
// wall time.
#include <memory>
#include <optional>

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
  Pipeline(Camera camera, PipelineConfig config);

  // The frame must be CV_8UC3 of the camera's size, its pose (if any) finite. With `trace`, the
  // frame context's masks, the line stage's edges and every stage's time are handed out too
  // (pipeline_trace.h); without one nothing extra is copied or computed.
  Detections Process(const Frame& frame, PipelineTrace* trace = nullptr) const;

  const Camera& camera() const { return camera_; }
  const PipelineConfig& config() const { return config_; }

 private:
  Camera camera_;
  PipelineConfig config_;
};

}  // namespace sv::vision
