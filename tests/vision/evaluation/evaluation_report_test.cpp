// The JSON object of `evaluate --json` (keys fixed by issue 3) and the Table II text layout.
#include "vision/evaluation/evaluation_report.h"

#include <gtest/gtest.h>

namespace sv {
namespace {

using vision::Feature;

vision::EvaluationResult Sample() {
  vision::EvaluationResult r;
  vision::FeatureScores normal, dark;
  normal[Feature::kBall] = {4, 3, 1, 4, 5};
  dark[Feature::kBall] = {4, 1, 0, 3, 2};
  normal[Feature::kFieldBoundary] = {4, 4, 0, 4, 4};
  r.by_lighting = {{"normal", normal}, {"dark", dark}};
  r.overall = normal;
  r.overall += dark;
  for (int i = 0; i < 8; ++i) r.frames.push_back({i, i < 4 ? "normal" : "dark", i % 2 == 0, {}});
  r.detection_lines = 4;
  return r;
}

TEST(EvaluationReportTest, JsonHasTheIssuesKeys) {
  const vision::Json j = vision::EvaluationToJson(Sample());
  const char* keys[] = {"field_boundary", "ball", "field_lines", "centre_circle", "goal_posts", "robots"};
  auto check_table = [&](const vision::Json* t, const std::string& where) {
    ASSERT_NE(t, nullptr) << where;
    ASSERT_TRUE(t->is_object()) << where;
    ASSERT_EQ(t->as_object().size(), 6u) << where;
    for (size_t i = 0; i < 6; ++i) {
      EXPECT_EQ(t->as_object()[i].first, keys[i]) << where;
      const vision::Json& s = t->as_object()[i].second;
      for (const char* k : {"success_rate", "false_positives", "frames"}) {
        ASSERT_NE(s.Find(k), nullptr) << where << "." << keys[i] << "." << k;
        EXPECT_TRUE(s.Find(k)->is_number());
      }
      const double rate = s.Find("success_rate")->as_number();
      EXPECT_GE(rate, 0.0);
      EXPECT_LE(rate, 1.0);
    }
  };
  check_table(j.Find("features"), "features");
  const vision::Json* by = j.Find("by_lighting");
  ASSERT_NE(by, nullptr);
  ASSERT_EQ(by->as_object().size(), 2u);
  EXPECT_EQ(by->as_object()[0].first, "normal");
  EXPECT_EQ(by->as_object()[1].first, "dark");
  check_table(by->Find("normal"), "normal");
  check_table(by->Find("dark"), "dark");

  const vision::Json& ball = *j.Find("features")->Find("ball");
  EXPECT_DOUBLE_EQ(ball.Find("success_rate")->as_number(), 4.0 / 8.0);
  EXPECT_EQ(ball.Find("false_positives")->as_number(), 1);
  EXPECT_EQ(ball.Find("frames")->as_number(), 7);
  EXPECT_EQ(ball.Find("instances")->as_number(), 8);
  EXPECT_EQ(ball.Find("found")->as_number(), 4);
  EXPECT_EQ(ball.Find("detections")->as_number(), 7);
  const vision::Json& none = *j.Find("features")->Find("robots");
  EXPECT_EQ(none.Find("success_rate")->as_number(), 0.0);
  EXPECT_EQ(none.Find("frames")->as_number(), 0);
  EXPECT_EQ(j.Find("frames_evaluated")->as_number(), 8);
  EXPECT_EQ(j.Find("detection_lines")->as_number(), 4);
  // Round trip through text.
  EXPECT_TRUE(vision::Json::Parse(j.Dump()).ok());
}

TEST(EvaluationReportTest, TextHasTableTwoLayoutOverallThenPerLighting) {
  const std::string t = vision::FormatEvaluationTables(Sample());
  const size_t overall = t.find("Overall: 8 frames, 4 with a detection line\n");
  const size_t normal = t.find("Lighting normal: 4 frames\n");
  const size_t dark = t.find("Lighting dark: 4 frames\n");
  ASSERT_NE(overall, std::string::npos) << t;
  ASSERT_NE(normal, std::string::npos) << t;
  ASSERT_NE(dark, std::string::npos) << t;
  EXPECT_LT(overall, normal);
  EXPECT_LT(normal, dark);
  EXPECT_NE(t.find("Feature          Success rate  False positives   Frames   Found / instances"), std::string::npos)
      << t;
  for (const char* row : {"Field boundary", "Ball", "Field lines", "Centre circle", "Goal posts", "Other robots"})
    EXPECT_NE(t.find(row), std::string::npos) << row;
  // Overall ball row: 50.0 %, 1 false positive, 7 frames, 4 / 8.
  EXPECT_NE(t.find("Ball                   50.0 %                1        7               4 / 8\n"), std::string::npos)
      << t;
}

}  // namespace
}  // namespace sv
