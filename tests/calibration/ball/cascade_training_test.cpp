// The cascade's training (cascade_training.h) on a toy problem whose classes a few stumps separate:
// each stage meets its hit rate, passes no more than its share of negatives (but the last), and
// trains on what the stages before it let through; the cascade as a whole then separates new
// samples; and the stumps read out of cv::ml::Boost vote as Boost predicts.
#include "calibration/ball/cascade_training.h"

#include <random>

#include <gtest/gtest.h>

namespace sv::calibration {
namespace {

// 6 features; a positive has x0 > 0.6 and x1 < 0.4 (a box), the other features noise.
cv::Mat Samples(int n, bool positive, std::mt19937& rng) {
  std::uniform_real_distribution<float> u(0.f, 1.f);
  cv::Mat m(0, 6, CV_32F);
  while (m.rows < n) {
    cv::Mat row(1, 6, CV_32F);
    for (int k = 0; k < 6; ++k) row.at<float>(k) = u(rng);
    const bool inside = row.at<float>(0) > 0.6f && row.at<float>(1) < 0.4f;
    if (inside == positive) m.push_back(row);
  }
  return m;
}

TEST(CascadeTrainingTest, StagesMeetTheirRatesOnBootstrappedNegativesAndSeparateNewSamples) {
  std::mt19937 rng(7);
  const cv::Mat pos = Samples(400, true, rng), neg = Samples(1200, false, rng);
  CascadeTrainingOptions o;
  o.weak_classifiers = 20;
  o.min_hit_rate = 0.99;
  o.max_false_alarm_rate = 0.5;
  const CascadeTrainingResult r = TrainBoostedCascade(pos, neg, o);
  ASSERT_FALSE(r.cancelled);
  ASSERT_GE(r.stages.size(), 2u);
  ASSERT_EQ(r.stages.size(), r.cascade.stages.size());
  EXPECT_LE(r.cascade.WeakCount(), o.weak_classifiers);
  int negatives_left = neg.rows;
  for (size_t k = 0; k < r.stages.size(); ++k) {
    const StageReport& s = r.stages[k];
    EXPECT_EQ(s.weak, static_cast<int>(r.cascade.stages[k].stumps.size()));
    EXPECT_GE(s.hit_rate, o.min_hit_rate) << "stage " << k;
    if (k + 1 < r.stages.size()) {
      EXPECT_LE(s.false_alarm_rate, o.max_false_alarm_rate) << "stage " << k;
    }
    // Bootstrapping: a stage trains on the negatives every stage before it let through.
    EXPECT_EQ(s.negatives, negatives_left) << "stage " << k;
    negatives_left = static_cast<int>(std::lround(s.false_alarm_rate * s.negatives));
  }
  std::mt19937 fresh(99);
  const cv::Mat test_pos = Samples(500, true, fresh), test_neg = Samples(500, false, fresh);
  int tp = 0, fp = 0;
  for (int i = 0; i < test_pos.rows; ++i) tp += r.cascade.Classify(test_pos.ptr<float>(i)).accepted;
  for (int i = 0; i < test_neg.rows; ++i) fp += r.cascade.Classify(test_neg.ptr<float>(i)).accepted;
  EXPECT_GE(tp, 470) << "of 500 new positives";
  EXPECT_LE(fp, 25) << "of 500 new negatives";
}

TEST(CascadeTrainingTest, StumpsVoteAsBoostPredicts) {
  std::mt19937 rng(3);
  const cv::Mat pos = Samples(200, true, rng), neg = Samples(300, false, rng);
  cv::Mat samples, labels(500, 1, CV_32S, cv::Scalar(0));
  cv::vconcat(pos, neg, samples);
  labels.rowRange(0, 200).setTo(1);
  cv::Ptr<cv::ml::Boost> boost = cv::ml::Boost::create();
  boost->setBoostType(cv::ml::Boost::GENTLE);
  boost->setWeakCount(8);
  boost->setMaxDepth(1);
  boost->setWeightTrimRate(0);
  boost->train(cv::ml::TrainData::create(samples, cv::ml::ROW_SAMPLE, labels));
  const std::vector<vision::Stump> stumps = StumpsOf(*boost);
  ASSERT_EQ(stumps.size(), 8u);
  for (int i = 0; i < samples.rows; i += 7) {
    double sum = 0;
    for (const vision::Stump& s : stumps) sum += s.Vote(samples.ptr<float>(i));
    const float raw = boost->predict(samples.row(i), cv::noArray(), static_cast<int>(cv::ml::DTrees::PREDICT_SUM) | static_cast<int>(cv::ml::StatModel::RAW_OUTPUT));
    EXPECT_NEAR(sum, raw, 1e-4) << "sample " << i;
  }
}

TEST(CascadeTrainingTest, CancelStopsBeforeTheFirstStage) {
  std::mt19937 rng(1);
  const CascadeTrainingResult r = TrainBoostedCascade(Samples(50, true, rng), Samples(50, false, rng), {}, {}, [] { return true; });
  EXPECT_TRUE(r.cancelled);
  EXPECT_TRUE(r.cascade.stages.empty());
}

}  // namespace
}  // namespace sv::calibration
