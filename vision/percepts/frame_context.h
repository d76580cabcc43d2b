#pragma once
// The shared per-frame state the detectors read (DESIGN.md, "Data flow of one frame"): the frame,
// its projection, the HSV image converted once, and the colour masks. The pipeline's stage table
// (vision/pipeline/pipeline_stages.h) fills each stage's outputs in after it; every detector sees
// the context as const.
#include <array>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "vision/geometry/segment_geometry.h"
#include "vision/geometry/projection.h"
#include "vision/io/frame.h"
#include "vision/percepts/detections.h"

namespace sv::vision {

struct FrameContext {
  FrameContext(const Frame& f, const Projection& p) : frame(f), projection(p) {}

  const Frame& frame;
  const Projection& projection;   // this frame's camera and pose
  cv::Mat hsv;                    // CV_8UC3, OpenCV's 8-bit HSV
  std::array<cv::Mat, 3> planes;  // H, S, V (CV_8U each)
  cv::Mat green_mask;             // CV_8U 0/255: the user's green range
  cv::Mat white_mask;             // CV_8U 0/255: the user's white range
  // CV_8U 0/255: white with v_min following the field's brightness (RelativeWhiteOptions), set
  // after the field boundary for the goal posts; empty when off (then white_mask serves).
  cv::Mat white_relative_mask;
  cv::Mat black_mask;             // CV_8U 0/255: the user's black range (v_max lowered after the field
                                  // boundary in dim light: RelativeBlackOptions)
  cv::Mat below_horizon;          // CV_8U 0/255: rays pointing below the horizontal; may be empty
                                  // (the field boundary then computes it at its own scale)

  // Set by the field boundary stage:
  cv::Mat field_mask;                    // CV_8U 0/255 inside the field boundary polygon
  std::vector<cv::Point> field_polygon;  // the polygon, image pixels
  int grass_median_v = -1;               // median V of the green pixels inside it; -1: not measured
  int grass_median_s = -1;               // their median S; -1: not measured

  // Set by the ball stage: its colour mask (CV_8U 0/255, the ball's colour class relative to the
  // field's brightness) and the balls found (the obstacle stage leaves their dark patches alone).
  cv::Mat ball_mask;
  std::vector<BallDetection> balls;

  // Set by the field-line stage (posed frames): the merged lines on the ground, ego metres, and the
  // channel it read, unblurred (FieldLineOptions::saturation_weight: V, or W where paint is pale).
  std::vector<Segment2> field_lines_m;
  cv::Mat line_channel;
};

}  // namespace sv::vision
