#pragma once
// Pipeline: one frame (BGR image, timestamp, T_ego_camera) in, one Detections value out. Runs the
// detectors in the paper's order (field boundary, ball, lines, circle, goal posts, obstacles) on
// one thread, converting to HSV once, and records each stage's wall time.
#include <memory>
#include <optional>

#include "vision/camera/camera.h"
#include "vision/detectors/field_boundary_detector.h"
#include "vision/detectors/field_line_detector.h"
#include "vision/io/frame.h"
#include "vision/pipeline/detections.h"
#include "vision/pipeline/frame_context.h"
#include "vision/pipeline/pipeline_config.h"

namespace sv::vision {

// The first stage, shared by every detector: the frame to HSV once, its planes, and the user's
// green, white and black masks (for tests and benchmarks that run one detector on its own).
void PrepareColours(FrameContext& ctx, const PipelineConfig& config);
// The second: the field boundary, whose mask and polygon move into the context for the stages
// after it (the returned result keeps the detection and the hull), and the white mask relative to
// that field's brightness (RelativeWhiteOptions).
FieldBoundaryResult PrepareField(FrameContext& ctx, const PipelineConfig& config);

// The fourth: the centre circle from the field-line stage's result (Algorithm 1 over the short
// merged lines and, beyond the paper, the unmerged segments, each candidate checked against the
// image; CentreCircleOptions), with eq. (2).
std::optional<CircleDetection> DetectCentreCircle(const FrameContext& ctx, const FieldLineResult& lines, const PipelineConfig& config);

class Pipeline {
 public:
  // The config is checked here (a bad one is a contract violation: check it with Check() first).
  Pipeline(Camera camera, PipelineConfig config);

  // The frame must be CV_8UC3 of the camera's size.
  Detections Process(const Frame& frame) const;

  const Camera& camera() const { return camera_; }
  const PipelineConfig& config() const { return config_; }

 private:
  Camera camera_;
  PipelineConfig config_;
};

}  // namespace sv::vision
