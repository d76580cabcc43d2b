// The detectors' option tables (VisitBallOptions, VisitFieldLineOptions, VisitGoalPostOptions,
// VisitObstacleOptions) state each range once; Check() must refuse a value just outside every one
// of them, naming its key, and take the defaults.
#include <cmath>
#include <functional>
#include <gtest/gtest.h>
#include <string>
#include <vector>

#include "vision/detectors/ball_detector.h"
#include "vision/detectors/field_line_detector.h"
#include "vision/detectors/goal_post_options.h"
#include "vision/detectors/obstacle_options.h"

namespace sv::vision {
namespace {

// Collects, for every ranged field, a way to set it just below and just above its range.
struct OutOfRange {
  struct Case {
    std::string key;
    std::function<void()> below, above;
  };
  std::vector<Case> cases;
  void Int(const char* key, int& v, int lo, int hi, const char*) {
    cases.push_back({key, [&v, lo] { v = lo - 1; }, [&v, hi] { v = hi + 1; }});
  }
  void Real(const char* key, double& v, double lo, double hi, const char*) {
    cases.push_back({key, [&v, lo] { v = lo - 1e-6 - 1e-6 * std::abs(lo); }, [&v, hi] { v = hi + 1e-6 + 1e-6 * std::abs(hi); }});
  }
  void Bool(const char*, bool&, const char*) {}
  void Vec3(const char*, Eigen::Vector3d&, const char*) {}
};

template <typename Options, typename Visit>
void ExpectEveryRangeChecked(Visit visit) {
  std::string why;
  ASSERT_TRUE(Options{}.Check(&why)) << why;
  Options probe;
  OutOfRange ranges;
  visit(probe, ranges);
  ASSERT_FALSE(ranges.cases.empty());
  for (size_t i = 0; i < ranges.cases.size(); ++i) {
    for (const bool above : {false, true}) {
      // Back to the defaults before each case (the setters point into `probe`).
      probe = Options{};
      (above ? ranges.cases[i].above : ranges.cases[i].below)();
      why.clear();
      EXPECT_FALSE(probe.Check(&why)) << ranges.cases[i].key << (above ? " above" : " below") << " its range was taken";
      EXPECT_EQ(why.rfind(ranges.cases[i].key, 0), 0u) << "the reason names " << ranges.cases[i].key << ": " << why;
    }
  }
}

TEST(OptionRangesTest, BallOptionsRefuseEveryValueOutsideTheTablesRange) {
  ExpectEveryRangeChecked<BallOptions>([](BallOptions& o, OutOfRange& r) { VisitBallOptions(o, r); });
}

TEST(OptionRangesTest, FieldLineOptionsRefuseEveryValueOutsideTheTablesRange) {
  ExpectEveryRangeChecked<FieldLineOptions>([](FieldLineOptions& o, OutOfRange& r) { VisitFieldLineOptions(o, r); });
}

TEST(OptionRangesTest, GoalPostOptionsRefuseEveryValueOutsideTheTablesRange) {
  ExpectEveryRangeChecked<GoalPostOptions>([](GoalPostOptions& o, OutOfRange& r) { VisitGoalPostOptions(o, r); });
}

TEST(OptionRangesTest, ObstacleOptionsRefuseEveryValueOutsideTheTablesRange) {
  ExpectEveryRangeChecked<ObstacleOptions>([](ObstacleOptions& o, OutOfRange& r) { VisitObstacleOptions(o, r); });
}

TEST(OptionRangesTest, BallOptionsCheckWhatRelatesTwoFields) {
  BallOptions o;
  o.candidates.max_radius_px = o.candidates.min_radius_px - 1;
  std::string why;
  EXPECT_FALSE(o.Check(&why));
  EXPECT_EQ(why.rfind("max_radius_px", 0), 0u) << why;
}

TEST(OptionRangesTest, FieldLineOptionsCheckWhatRelatesTwoFields) {
  FieldLineOptions o;
  o.canny_low = o.canny_high + 1;
  std::string why;
  EXPECT_FALSE(o.Check(&why));
  EXPECT_EQ(why.rfind("canny_low", 0), 0u) << why;
  o = {};
  o.min_v_w = o.check_points + 1;
  EXPECT_FALSE(o.Check(&why));
  EXPECT_EQ(why.rfind("min_v_w", 0), 0u) << why;
  o = {};
  o.blur_px = 4;
  EXPECT_FALSE(o.Check(&why));
  EXPECT_EQ(why.rfind("blur_px", 0), 0u) << why;
}

}  // namespace
}  // namespace sv::vision
