#pragma once
// The dense HOG descriptor (Dalal and Triggs; cv::HOGDescriptor) the ball cascade classifies
// (paper, "Ball Detection": HOG features of the regions the ball candidates suggest, no sliding
// window). A candidate's square crop (context times its diameter, centred on it) is resized to one
// window of window_px, whatever the ball's size: balls of 10-80 px across are all seen at the same
// scale. The layout is part of the model file: training and detection use the same one.
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

namespace sv::vision {

struct HogLayout {
  int window_px = 32;       // side of the square window the crop is resized to; [8, 128], a multiple of cell_px
  int cell_px = 8;          // HOG cell side; [2, window_px]
  int block_px = 16;        // block side, a multiple of cell_px; [cell_px, window_px]
  int block_stride_px = 8;  // a multiple of cell_px; (window_px - block_px) a multiple of it
  int bins = 9;             // orientation bins over 0..180 deg, or 0..360 with signed_gradient; [2, 36]
  // Gradients keep their sign (a bright disc on grass points its gradients outwards all round, a
  // bright bar both ways).
  bool signed_gradient = false;
  // Beyond the paper: after the HOG values, for each square of energy_cell_px in the window, its
  // gradient energy (the sum of gradient magnitudes) over the whole window's, and its mean
  // brightness over the window's. HOG normalises every block on its own, so a block of sensor noise
  // or of faint texture looks as structured as a ball's rim; these say where in the window the
  // gradients and the light are. 2 (window_px / energy_cell_px)^2 values; 0 = none; else it
  // divides window_px.
  int energy_cell_px = 8;
  // Side of the crop over the ball's diameter: a little context around the ball, so that the
  // shadow under it is in the window (the paper keeps rotations small for that shadow). [1, 1.5]
  // (a sample set keeps 1.5 times the diameter: sample_set.h)
  double context = 1.25;

  int FeatureCount() const;  // values per window
  bool operator==(const HogLayout& o) const = default;
  bool Check(std::string* why = nullptr) const;
};

// The square of side context * 2 * radius_px around center_px in `bgr` (CV_8UC3), resized to the
// window (INTER_AREA; parts outside the image replicate its border). A contract violation for a
// radius < 1 px or an empty image.
cv::Mat BallWindow(const cv::Mat& bgr, const Eigen::Vector2d& center_px, double radius_px, const HogLayout& layout);

// A stored sample crop (a square of `crop_context` times the ball's diameter around it: a sample
// set's crops) cut down to the layout's context and resized to the window.
cv::Mat WindowFromCrop(const cv::Mat& crop, double crop_context, const HogLayout& layout);

// The HOG descriptor of one window (window_px square, CV_8UC3 or CV_8UC1): FeatureCount() values,
// cv::HOGDescriptor's order and normalisation (L2-Hys).
std::vector<float> HogFeatures(const cv::Mat& window, const HogLayout& layout);

}  // namespace sv::vision
