#pragma once
// Field lines found in the image scored against a labelled line mask (the Bit-Bots segmentations'
// value 1), in pixels; used for real frames, which have no ground truth on the ground
// (docs/evaluation.md, "Real frames").
//
//   precision = the share of the detected segments' length that lies within tolerance_px of a
//               line-mask pixel (each segment sampled every 0.5 px; a sample counts at its nearest
//               pixel; samples outside the image count as off the mask);
//   recall    = the share of the mask's skeleton pixels (Zhang-Suen thinning, 8-connected, so a
//               painted line counts by its length, not its width) that lie within tolerance_px of
//               a detected segment (drawn 1 px wide).
// Both use Euclidean pixel distances (cv::distanceTransform, DIST_MASK_PRECISE).
#include <cstdint>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "vision/percepts/detections.h"

namespace sv::vision {

struct LineMaskOptions {
  double tolerance_px =
      3.0;  // how far from the mask (precision) or from a detection (recall) still counts, px; (0, 50]
  bool Check(std::string* why = nullptr) const;
};

// Sums over frames: the rates are taken over the sums.
struct LineMaskScore {
  int64_t segments = 0;             // detected segments scored
  double length_px = 0.0;           // their total length in the image
  double on_mask_length_px = 0.0;   // of it, within tolerance_px of the line mask
  int64_t skeleton_px = 0;          // the line mask's skeleton pixels
  int64_t covered_skeleton_px = 0;  // of them, within tolerance_px of a detected segment

  // on_mask_length_px / length_px; 0 when nothing was detected.
  double Precision() const { return length_px > 0 ? on_mask_length_px / length_px : 0.0; }
  // covered_skeleton_px / skeleton_px; 0 when the mask has no lines.
  double Recall() const {
    return skeleton_px > 0 ? static_cast<double>(covered_skeleton_px) / static_cast<double>(skeleton_px) : 0.0;
  }
  LineMaskScore& operator+=(const LineMaskScore& o);
};

// The one-pixel-wide skeleton of a binary mask (non-zero = set), Zhang-Suen thinning: CV_8U 0/255
// of the mask's size.
cv::Mat Skeleton(const cv::Mat& mask);

// Scores the segments' image endpoints (a_px, b_px) against `line_mask` (CV_8U, non-zero = line
// pixel). Contract: options checked, the mask CV_8UC1 and not empty.
LineMaskScore ScoreLinesAgainstMask(const std::vector<LineDetection>& lines, const cv::Mat& line_mask,
                                    const LineMaskOptions& options);

}  // namespace sv::vision
