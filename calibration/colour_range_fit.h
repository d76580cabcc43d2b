#pragma once
// Colour tuning from clicked samples (the GUI's Colours panel): HSV ranges fitted to sample pixels
// robustly, grown to take in new positives, shrunk to leave out pixels marked as not of the class,
// and a suggestion for field green from a frame. Pixels are OpenCV 8-bit HSV (H 0..179, S and V
// 0..255); hue is circular, so a fitted hue range may wrap (h_min > h_max, see HsvRange).
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "vision/pipeline/hsv_range.h"

namespace sv::calibration {

struct HsvFitOptions {
  double low_percentile = 1.0;    // the range's lower bound per channel, percentile of the samples; [0, 50)
  double high_percentile = 99.0;  // upper bound; (50, 100]
  int margin = 2;                 // each bound widened by this much (H, S, V units); [0, 50]
  bool Check(std::string* why = nullptr) const;
};

// The range holding the samples' [low, high] percentiles of H (circularly: the cut is placed in the
// largest gap of the hue histogram), S and V, widened by the margin. Needs at least one pixel.
vision::HsvRange FitHsvRange(const std::vector<cv::Vec3b>& hsv_pixels, const HsvFitOptions& options = {});

// `range` grown just enough to take in the robust extent (FitHsvRange) of `new_pixels`; never
// smaller than `range` on any side. Hue grows the shorter way round.
vision::HsvRange GrowToInclude(const vision::HsvRange& range, const std::vector<cv::Vec3b>& new_pixels,
                               const HsvFitOptions& options = {});

// `range` shrunk until none of `negatives` lies in it: each step moves the one bound that leaves
// out the most negatives per positive lost (`positives`: the class's samples so far, may be
// empty), the smallest move first among equals. A negative that cannot be left out without
// emptying the range stays in.
vision::HsvRange ShrinkToExclude(const vision::HsvRange& range, const std::vector<cv::Vec3b>& negatives,
                                 const std::vector<cv::Vec3b>& positives);

struct GreenSuggestion {
  vision::HsvRange range;
  double share = 0;      // of the looked-at pixels that the range holds, 0..1
  int mode_hue = 0;      // the dominant hue found
  int pixels = 0;        // pixels looked at
};

// Field green from the frame itself: the dominant mode of saturated, lit hues between yellow and
// cyan (H 20..100) among the pixels where `where` is set (below the horizon; CV_8U, may be empty:
// the whole frame), and the range of the pixels around that mode. nullopt when too few pixels are
// green-ish (under 2 % of those looked at).
std::optional<GreenSuggestion> SuggestFieldGreen(const cv::Mat& hsv, const cv::Mat& where = {});

// The HSV pixels of `hsv` (CV_8UC3) inside a disc (radius 0: the one pixel) or a rectangle, clipped
// to the image.
std::vector<cv::Vec3b> PixelsInDisc(const cv::Mat& hsv, cv::Point centre, int radius_px);
std::vector<cv::Vec3b> PixelsInRect(const cv::Mat& hsv, cv::Rect rect);

}  // namespace sv::calibration
