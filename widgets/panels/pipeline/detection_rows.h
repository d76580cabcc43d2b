#pragma once
// One frame's detections as rows of a list (the Pipeline panel): what, where in the image, where
// on the ground, how probable; each row knows its overlay layer and index, so selecting it can
// highlight it in the image. Qt-free.
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "vision/percepts/detections.h"
#include "vision/pipeline/overlay.h"

namespace sv::widgets {

struct DetectionRow {
  vision::OverlayLayer layer = vision::OverlayLayer::kFieldBoundary;
  int index = 0;                           // in its Detections vector
  Eigen::Vector2d image_px{0, 0};          // a representative point: a line's middle, a post's base, a foot
  std::optional<Eigen::Vector2d> ego_m;    // on the ground, when the frame has a pose
  double probability = 0;
};

// In the pipeline's order: boundary, balls, lines, circle, goal posts, obstacles.
std::vector<DetectionRow> DetectionRows(const vision::Detections& detections);

}  // namespace sv::widgets
