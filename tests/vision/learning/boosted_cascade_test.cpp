// The cascade's run-time logic (boosted_cascade.h) on a hand-made cascade.
#include "vision/learning/boosted_cascade.h"

#include <gtest/gtest.h>

namespace sv::vision {
namespace {

BoostedCascade TwoStages() {
  BoostedCascade c;
  CascadeStage a;  // votes +1 when x0 > 0.5, -1 else; passes at >= 0, median 1
  a.stumps = {{0, 0.5f, -1.f, 1.f}};
  a.threshold = 0.f;
  a.positive_median = 1.f;
  CascadeStage b;  // two stumps on x1 and x2
  b.stumps = {{1, 0.2f, -0.5f, 0.5f}, {2, 0.8f, 0.5f, -0.5f}};
  b.threshold = 0.5f;
  b.positive_median = 1.f;
  c.stages = {a, b};
  return c;
}

TEST(BoostedCascadeTest, EveryStageMustPassAndTheProbabilityIsTheSmallestMargin) {
  const BoostedCascade c = TwoStages();
  EXPECT_EQ(c.WeakCount(), 3);
  EXPECT_EQ(c.FeatureSpan(), 3);
  {
    const float x[] = {0.9f, 0.5f, 0.1f};  // stage a: 1 (p 1); stage b: 1 (p 1)
    const CascadeVerdict v = c.Classify(x);
    EXPECT_TRUE(v.accepted);
    EXPECT_EQ(v.stages_passed, 2);
    EXPECT_DOUBLE_EQ(v.probability, 1.0);
  }
  {
    const float x[] = {0.9f, 0.1f, 0.1f};  // stage b: 0 < 0.5: rejected there
    const CascadeVerdict v = c.Classify(x);
    EXPECT_FALSE(v.accepted);
    EXPECT_EQ(v.stages_passed, 1);
    EXPECT_LT(v.probability, 0.5);
  }
  {
    const float x[] = {0.1f, 0.5f, 0.1f};  // stage a rejects: stage b is not evaluated
    const CascadeVerdict v = c.Classify(x);
    EXPECT_FALSE(v.accepted);
    EXPECT_EQ(v.stages_passed, 0);
  }
  {
    // At a stage's threshold exactly: passes with probability one half.
    BoostedCascade one;
    one.stages = {TwoStages().stages[0]};
    const float x[] = {0.9f};
    one.stages[0].threshold = 1.f;
    one.stages[0].positive_median = 2.f;
    const CascadeVerdict v = one.Classify(x);
    EXPECT_TRUE(v.accepted);
    EXPECT_DOUBLE_EQ(v.probability, 0.5);
  }
}

TEST(BoostedCascadeTest, AnEmptyCascadeAcceptsEverything) {
  const float x[] = {0.f};
  const CascadeVerdict v = BoostedCascade{}.Classify(x);
  EXPECT_TRUE(v.accepted);
  EXPECT_DOUBLE_EQ(v.probability, 1.0);
}

}  // namespace
}  // namespace sv::vision
