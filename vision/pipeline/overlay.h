#pragma once
// Drawing detections onto a frame, the same way for the GUI, the docs and the CLI's overlay command.
// Colours (BGR): field boundary yellow, lines green, centre circle magenta, goal posts blue,
// obstacles red, balls orange, horizon cyan.
#include <opencv2/core/mat.hpp>

#include "vision/geometry/projection.h"
#include "vision/percepts/detections.h"

namespace sv::vision {

struct OverlayOptions {
  bool horizon = true;
  bool field_boundary = true;
  bool lines = true;
  bool labels = true;  // probabilities next to the detections
  int thickness = 2;   // px; [1, 10]
};

// Draws onto `image` (CV_8UC3, the frame's size). Lines are drawn along the ground, so they bend
// with the lens as the real lines do; `projection` is the frame's.
void DrawDetections(cv::Mat& image, const Detections& detections, const Projection& projection,
                    const OverlayOptions& options = {});

}  // namespace sv::vision
