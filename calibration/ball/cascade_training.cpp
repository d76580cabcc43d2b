#include "calibration/ball/cascade_training.h"

#include <algorithm>
#include <cmath>

#include "vision/core/check_fail.h"
#include "vision/core/error.h"

namespace sv::calibration {
namespace {

using vision::CascadeStage;
using vision::Stump;

}  // namespace

// Depth-1 trees: a root split on one ordered variable and two leaves (x <= c: left, unless the
// split is inversed).
std::vector<Stump> StumpsOf(const cv::ml::Boost& boost) {
  const std::vector<int>& roots = boost.getRoots();
  const std::vector<cv::ml::DTrees::Node>& nodes = boost.getNodes();
  const std::vector<cv::ml::DTrees::Split>& splits = boost.getSplits();
  std::vector<Stump> out;
  for (int r : roots) {
    const cv::ml::DTrees::Node& root = nodes[static_cast<size_t>(r)];
    Stump s;
    if (root.split < 0) {  // a tree that could not split: a constant vote
      s.feature = 0;
      s.threshold = 0;
      s.left = s.right = static_cast<float>(root.value);
    } else {
      const cv::ml::DTrees::Split& split = splits[static_cast<size_t>(root.split)];
      SV_REQUIRE(nodes[static_cast<size_t>(root.left)].split < 0 && nodes[static_cast<size_t>(root.right)].split < 0,
                 "StumpsOf: a tree deeper than one split");
      s.feature = split.varIdx;
      s.threshold = split.c;
      const auto lv = static_cast<float>(nodes[static_cast<size_t>(root.left)].value);
      const auto rv = static_cast<float>(nodes[static_cast<size_t>(root.right)].value);
      s.left = split.inversed ? rv : lv;
      s.right = split.inversed ? lv : rv;
    }
    out.push_back(s);
  }
  return out;
}

namespace {

// Running sums of the stumps' votes, one per row.
void AddVotes(const Stump& s, const cv::Mat& rows, std::vector<double>& sums) {
  for (int i = 0; i < rows.rows; ++i) sums[static_cast<size_t>(i)] += s.Vote(rows.ptr<float>(i));
}

cv::Mat RowsWhere(const cv::Mat& rows, const std::vector<bool>& keep) {
  cv::Mat out;
  for (int i = 0; i < rows.rows; ++i)
    if (keep[static_cast<size_t>(i)]) out.push_back(rows.row(i));
  return out;
}

}  // namespace

bool CascadeTrainingOptions::Check(std::string* why) const {
  if (weak_classifiers < 1 || weak_classifiers > 1000) return vision::CheckFail(why, "weak_classifiers: must be in [1, 1000]");
  if (max_stages < 1 || max_stages > 100) return vision::CheckFail(why, "max_stages: must be in [1, 100]");
  if (!(min_hit_rate > 0 && min_hit_rate <= 1)) return vision::CheckFail(why, "min_hit_rate: must be in (0, 1]");
  if (!(max_false_alarm_rate > 0 && max_false_alarm_rate <= 1)) return vision::CheckFail(why, "max_false_alarm_rate: must be in (0, 1]");
  if (min_negatives < 1 || min_negatives > 1000000) return vision::CheckFail(why, "min_negatives: must be in [1, 1000000]");
  return true;
}

CascadeTrainingResult TrainBoostedCascade(const cv::Mat& positives, const cv::Mat& negatives, const CascadeTrainingOptions& o,
                                          const CascadeProgress& progress, const std::function<bool()>& cancelled) {
  std::string why;
  SV_REQUIRE(o.Check(&why), why);
  SV_REQUIRE(positives.type() == CV_32F && negatives.type() == CV_32F && positives.rows > 0 && negatives.rows > 0 &&
                 positives.cols == negatives.cols,
             "TrainBoostedCascade: expected CV_32F rows of one length, some of each class");
  CascadeTrainingResult out;
  cv::Mat pos = positives, neg = negatives;
  int budget = o.weak_classifiers;
  while (budget > 0 && static_cast<int>(out.cascade.stages.size()) < o.max_stages && neg.rows >= o.min_negatives && pos.rows > 0) {
    if (cancelled && cancelled()) {
      out.cancelled = true;
      return out;
    }
    cv::Mat samples, labels;
    cv::vconcat(pos, neg, samples);
    labels = cv::Mat(pos.rows + neg.rows, 1, CV_32S, cv::Scalar(0));
    labels.rowRange(0, pos.rows).setTo(1);
    cv::Ptr<cv::ml::Boost> boost = cv::ml::Boost::create();
    boost->setBoostType(cv::ml::Boost::GENTLE);
    boost->setWeakCount(budget);
    boost->setMaxDepth(1);
    boost->setWeightTrimRate(0);  // every sample in every round: deterministic, and no stump misses the hard ones
    boost->setUseSurrogates(false);
    boost->setCVFolds(0);
    boost->setMinSampleCount(2);
    boost->train(cv::ml::TrainData::create(samples, cv::ml::ROW_SAMPLE, labels));
    const std::vector<Stump> stumps = StumpsOf(*boost);
    SV_REQUIRE(!stumps.empty(), "TrainBoostedCascade: cv::ml::Boost returned no trees");

    // The fewest stumps that meet the stage's false-alarm target at its hit-rate threshold.
    std::vector<double> ps(static_cast<size_t>(pos.rows), 0.0), ns(static_cast<size_t>(neg.rows), 0.0);
    CascadeStage stage;
    double fa = 1.0;
    for (const Stump& s : stumps) {
      stage.stumps.push_back(s);
      AddVotes(s, pos, ps);
      AddVotes(s, neg, ns);
      std::vector<double> sorted = ps;
      std::sort(sorted.begin(), sorted.end());
      const auto miss = static_cast<size_t>(std::floor((1.0 - o.min_hit_rate) * static_cast<double>(sorted.size())));
      // Strictly below every sum it must pass: the float stored rounds no positive out.
      const double t = sorted[std::min(miss, sorted.size() - 1)];
      stage.threshold = static_cast<float>(t - 1e-6 * std::max(1.0, std::abs(t)));
      stage.positive_median = static_cast<float>(sorted[sorted.size() / 2]);
      fa = static_cast<double>(std::count_if(ns.begin(), ns.end(), [&](double v) { return v >= stage.threshold; })) / ns.size();
      if (fa <= o.max_false_alarm_rate) break;
    }
    if (!(stage.positive_median > stage.threshold)) stage.positive_median = stage.threshold + 1.0f;
    std::vector<bool> pos_pass(ps.size()), neg_pass(ns.size());
    for (size_t i = 0; i < ps.size(); ++i) pos_pass[i] = ps[i] >= stage.threshold;
    for (size_t i = 0; i < ns.size(); ++i) neg_pass[i] = ns[i] >= stage.threshold;
    StageReport report;
    report.weak = static_cast<int>(stage.stumps.size());
    report.positives = pos.rows;
    report.negatives = neg.rows;
    report.hit_rate = static_cast<double>(std::count(pos_pass.begin(), pos_pass.end(), true)) / pos.rows;
    report.false_alarm_rate = static_cast<double>(std::count(neg_pass.begin(), neg_pass.end(), true)) / neg.rows;
    budget -= report.weak;
    out.cascade.stages.push_back(std::move(stage));
    out.stages.push_back(report);
    if (progress)
      progress(1.0 - static_cast<double>(budget) / o.weak_classifiers,
               "stage " + std::to_string(out.stages.size()) + ": " + std::to_string(report.weak) + " weak classifiers");
    pos = RowsWhere(pos, pos_pass);
    neg = RowsWhere(neg, neg_pass);
    if (neg.empty()) break;
  }
  return out;
}

}  // namespace sv::calibration
