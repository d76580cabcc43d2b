#pragma once
// ColourTuning: the Colours panel's logic, Qt-free. Per colour class it keeps the pixels the user
// clicked as samples of the class (positives) and as not of the class (negatives), and computes
// the range a new sample leads to: positives grow the range to take them in, negatives shrink it
// to leave them out while keeping as many positives as it can (colour_range_fit.h); "fit" sets the
// range to the samples alone. Samples are added and removed last-in first-out, so undo can take
// back exactly what a click added.
#include <map>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "calibration/colour_range_fit.h"
#include "vision/pipeline/hsv_range.h"

namespace sv::widgets {

struct ColourSamples {
  std::vector<cv::Vec3b> positives, negatives;  // HSV
};

class ColourTuning {
 public:
  const ColourSamples& Samples(const std::string& colour_class) const;

  // The range after adding `pixels` (HSV) to the class as positives (grown) or negatives (shrunk).
  // Does not add them: Add does (so the caller can put both into one undo step).
  vision::HsvRange RangeAfter(const std::string& colour_class, const vision::HsvRange& range, const std::vector<cv::Vec3b>& pixels,
                              bool negative) const;
  // The range fitted to the class's samples alone (positives' percentiles, then the negatives
  // left out); `range` unchanged when there are no positives.
  vision::HsvRange FitToSamples(const std::string& colour_class, const vision::HsvRange& range) const;

  void Add(const std::string& colour_class, const std::vector<cv::Vec3b>& pixels, bool negative);
  // Takes back the last `count` pixels added to the class's positives (or negatives).
  void RemoveLast(const std::string& colour_class, size_t count, bool negative);
  void Clear(const std::string& colour_class);

  // Histograms of the class's positives: H in 180 bins of 1, S and V in 64 bins of 4.
  struct Histograms {
    std::vector<double> h, s, v;
  };
  static Histograms Histogram(const std::vector<cv::Vec3b>& pixels);

  calibration::HsvFitOptions& fit_options() { return fit_; }

 private:
  std::map<std::string, ColourSamples> samples_;
  calibration::HsvFitOptions fit_;
};

}  // namespace sv::widgets
