#pragma once
// Colour histograms of a ball candidate and their comparison with the ball's (paper, "Ball
// Detection": histograms of the detected circle for each of the three HSV channels, compared to the
// expected ball histograms by the Bhattacharyya distance). The ball's histograms are learned: the
// mean over the training positives (calibration/ball_training.h), stored in the model file.
#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

namespace sv::vision {

struct HistogramBins {
  int h = 30, s = 16, v = 16;  // bins over H 0..179, S 0..255, V 0..255; each [2, 256]
  // Beyond the paper: the hue of an unsaturated pixel is noise (a white or black ball's hue
  // histogram would compare the camera's noise), so pixels with S below grey_s count into one
  // extra "grey" hue bin after the h bins. 0: no grey bin; [0, 255]
  int grey_s = 48;
  int hue_length() const { return h + (grey_s > 0 ? 1 : 0); }
  bool operator==(const HistogramBins& o) const = default;
  bool Check(std::string* why = nullptr) const;
};

// One histogram per HSV channel (h: HistogramBins::hue_length() entries), each normalised to sum 1
// (all zero for no pixels).
struct HsvHistograms {
  std::vector<float> h, s, v;
};

// The pixels of the disc of `radius_px` around `center_px` (clipped to the image) in OpenCV 8-bit HSV
// planes (H, S, V).
HsvHistograms DiscHistograms(const std::array<cv::Mat, 3>& hsv_planes, const Eigen::Vector2d& center_px, double radius_px,
                             const HistogramBins& bins);
// The same for the ball in a sample crop (BGR, the ball's centre at the crop's centre and its
// diameter 1 / crop_context of the crop's side), over the disc of disc_fraction of its radius.
HsvHistograms CropHistograms(const cv::Mat& bgr_crop, double crop_context, double disc_fraction, const HistogramBins& bins);

// OpenCV's HISTCMP_BHATTACHARYYA (Hellinger) distance of two histograms of the same length:
// sqrt(1 - sum_i sqrt(a_i b_i) / sqrt(sum a * sum b)), in [0, 1]; 1 when either is empty.
double BhattacharyyaDistance(const std::vector<float>& a, const std::vector<float>& b);
// The mean of the three channels' distances.
double ColourDistance(const HsvHistograms& a, const HsvHistograms& b);

// The ball's colour as learned from samples, and how far a candidate may be from it. A ball looks
// different under each light (tinted in poor light, grey in a dark hall), so there are several
// prototypes (the means of clusters of the positives' histograms) and a candidate's distance is
// that to the nearest.
struct BallColourModel {
  HistogramBins bins;
  std::vector<HsvHistograms> prototypes;  // none: no colour check
  double disc_fraction = 0.9;  // the disc the histograms are taken over, a fraction of the radius; (0, 1]
  double max_distance = 1.0;   // Distance above this: not a ball; [0, 1]
  bool empty() const { return prototypes.empty(); }
  // ColourDistance to the nearest prototype (1 with none).
  double Distance(const HsvHistograms& h) const;
};

}  // namespace sv::vision
