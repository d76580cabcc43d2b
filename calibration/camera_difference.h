#pragma once
// How far apart two camera models are, in pixels, over the whole image: every pixel of a grid is
// undistorted with the reference model and the normalized point distorted again with the other
// model (the same normalized points through both models). This is the measure a re-calibration is
// judged by: a difference of 0.5 px anywhere in the image is 0.5 px of projection error there.
#include <Eigen/Core>
#include <opencv2/core/types.hpp>
#include <vector>

#include "vision/camera/camera_model.h"

namespace sv::calibration {

struct CameraDifference {
  double max_px = 0.0;                // largest pixel difference
  double mean_px = 0.0;               // mean over the points compared
  double rms_px = 0.0;                // RMS over the points compared
  Eigen::Vector2d worst_pixel{0, 0};  // reference pixel of the largest difference
  int points = 0;                     // grid pixels compared (invertible under the reference)
  int skipped = 0;                    // grid pixels the reference cannot undistort, or beyond `other`'s lens
};

// Grid of pixels every step_px (>= 1) over [0, w-1] x [0, h-1], the last row and column included
// (the image corners are where models part most). With a `region` (a polygon in pixels, e.g.
// CoveredRegion()), only grid pixels inside it are compared. Both models must have the same image
// size.
CameraDifference CompareCameras(const vision::CameraModel& reference, const vision::CameraModel& other, int step_px = 4,
                                const std::vector<cv::Point2f>& region = {});

// The convex hull of a set of image points (e.g. every chessboard corner of a calibration): the
// part of the image a calibration has seen, beyond which the lens model is extrapolated.
std::vector<cv::Point2f> ConvexRegion(const std::vector<cv::Point2f>& points);

}  // namespace sv::calibration
