#include "vision/learning/boosted_cascade.h"

#include <algorithm>

namespace sv::vision {

double CascadeStage::Sum(const float* x) const {
  double s = 0;
  for (const Stump& w : stumps) s += w.Vote(x);
  return s;
}

CascadeVerdict BoostedCascade::Classify(const float* x) const {
  CascadeVerdict v;
  v.probability = 1.0;
  for (const CascadeStage& stage : stages) {
    const double sum = stage.Sum(x);
    const double span = std::max(1e-6, static_cast<double>(stage.positive_median) - stage.threshold);
    v.probability = std::min(v.probability, std::clamp(0.5 + 0.5 * (sum - stage.threshold) / span, 0.0, 1.0));
    if (sum < stage.threshold) {
      v.probability = std::min(v.probability, 0.4999);  // rejected: below one half, however close
      return v;
    }
    ++v.stages_passed;
  }
  v.accepted = true;
  return v;
}

int BoostedCascade::WeakCount() const {
  int n = 0;
  for (const CascadeStage& s : stages) n += static_cast<int>(s.stumps.size());
  return n;
}

int BoostedCascade::FeatureSpan() const {
  int n = 0;
  for (const CascadeStage& s : stages)
    for (const Stump& w : s.stumps) n = std::max(n, w.feature + 1);
  return n;
}

}  // namespace sv::vision
