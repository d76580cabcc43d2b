#include "widgets/panels/colours/colour_tuning.h"

#include <algorithm>

namespace sv::widgets {

const ColourSamples& ColourTuning::Samples(const std::string& c) const {
  static const ColourSamples kNone;
  const auto it = samples_.find(c);
  return it == samples_.end() ? kNone : it->second;
}

vision::HsvRange ColourTuning::RangeAfter(const std::string& c, const vision::HsvRange& range, const std::vector<cv::Vec3b>& pixels,
                                          bool negative) const {
  if (pixels.empty()) return range;
  const ColourSamples& s = Samples(c);
  if (!negative) {
    // Grown to take the new pixels in; earlier negatives stay out where that costs no new positive.
    vision::HsvRange grown = calibration::GrowToInclude(range, pixels, fit_);
    std::vector<cv::Vec3b> positives = s.positives;
    positives.insert(positives.end(), pixels.begin(), pixels.end());
    return s.negatives.empty() ? grown : calibration::ShrinkToExclude(grown, s.negatives, positives);
  }
  std::vector<cv::Vec3b> negatives = s.negatives;
  negatives.insert(negatives.end(), pixels.begin(), pixels.end());
  return calibration::ShrinkToExclude(range, negatives, s.positives);
}

vision::HsvRange ColourTuning::FitToSamples(const std::string& c, const vision::HsvRange& range) const {
  const ColourSamples& s = Samples(c);
  if (s.positives.empty()) return range;
  const vision::HsvRange fitted = calibration::FitHsvRange(s.positives, fit_);
  return s.negatives.empty() ? fitted : calibration::ShrinkToExclude(fitted, s.negatives, s.positives);
}

void ColourTuning::Add(const std::string& c, const std::vector<cv::Vec3b>& pixels, bool negative) {
  auto& list = negative ? samples_[c].negatives : samples_[c].positives;
  list.insert(list.end(), pixels.begin(), pixels.end());
}

void ColourTuning::RemoveLast(const std::string& c, size_t count, bool negative) {
  auto& list = negative ? samples_[c].negatives : samples_[c].positives;
  list.resize(list.size() - std::min(count, list.size()));
}

void ColourTuning::Clear(const std::string& c) { samples_.erase(c); }

ColourTuning::Histograms ColourTuning::Histogram(const std::vector<cv::Vec3b>& pixels) {
  Histograms h;
  h.h.assign(180, 0);
  h.s.assign(64, 0);
  h.v.assign(64, 0);
  for (const cv::Vec3b& p : pixels) {
    h.h[std::min<size_t>(p[0], 179)] += 1;
    h.s[p[1] / 4] += 1;
    h.v[p[2] / 4] += 1;
  }
  return h;
}

}  // namespace sv::widgets
