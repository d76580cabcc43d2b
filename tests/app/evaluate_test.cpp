// soccer-vision-cli evaluate, run as a user runs it, on hand-made recordings and detection files.
#include <gtest/gtest.h>

#include "tests/support/cli_runner.h"
#include "tests/support/evaluation_fixture.h"
#include "tests/support/test_paths.h"
#include "vision/core/json.h"

namespace sv {
namespace {

class EvaluateCliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    frames_ = test::SceneFrames(4, {"normal", "poor", "natural", "dark"});
    test::WriteHandMadeRecording(rec_, frames_, {"normal", "poor", "natural", "dark"});
  }
  // Perfect on normal and natural frames, nothing on the others, plus a stray ball in frame 0.
  void WriteHalfDetections() {
    std::vector<vision::Detections> d;
    for (const auto& f : frames_)
      d.push_back(f.truth.index % 2 == 0 ? test::PerfectDetections(f.truth) : test::EmptyDetections(f.truth.index));
    d[0].balls.push_back({{600, 40}, 10, {0, 0}, 0.5});
    test::WriteDetectionsFile(det_, d);
  }
  test::ScratchDir dir_;
  std::filesystem::path rec_ = dir_ / "rec";
  std::filesystem::path det_ = dir_ / "det.jsonl";
  std::vector<test::HandMadeFrame> frames_;
};

TEST_F(EvaluateCliTest, JsonHasExactlyTheDocumentedLayout) {
  WriteHalfDetections();
  const test::CliRun run = test::RunCli({"evaluate", rec_.string(), "--detections", det_.string(), "--json"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  auto j = vision::Json::Parse(run.out);
  ASSERT_TRUE(j.ok()) << j.error() << "\n" << run.out;
  const char* features[] = {"field_boundary", "ball", "field_lines", "centre_circle", "goal_posts", "robots"};
  auto check = [&](const vision::Json* table, double rate, const std::string& where) {
    ASSERT_NE(table, nullptr) << where;
    for (const char* f : features) {
      const vision::Json* s = table->Find(f);
      ASSERT_NE(s, nullptr) << where << "." << f;
      ASSERT_NE(s->Find("success_rate"), nullptr);
      ASSERT_NE(s->Find("false_positives"), nullptr);
      ASSERT_NE(s->Find("frames"), nullptr);
      EXPECT_DOUBLE_EQ(s->Find("success_rate")->as_number(), rate) << where << "." << f;
    }
  };
  check(j->Find("features"), 0.5, "features");
  EXPECT_EQ(j->Find("features")->Find("ball")->Find("false_positives")->as_number(), 1);
  EXPECT_EQ(j->Find("features")->Find("ball")->Find("frames")->as_number(), 4);
  EXPECT_EQ(j->Find("features")->Find("goal_posts")->Find("instances")->as_number(), 8);
  const vision::Json* by = j->Find("by_lighting");
  ASSERT_NE(by, nullptr);
  check(by->Find("normal"), 1.0, "normal");
  check(by->Find("poor"), 0.0, "poor");
  check(by->Find("natural"), 1.0, "natural");
  check(by->Find("dark"), 0.0, "dark");
  EXPECT_EQ(by->Find("normal")->Find("ball")->Find("false_positives")->as_number(), 1);
  EXPECT_EQ(by->Find("natural")->Find("ball")->Find("false_positives")->as_number(), 0);
}

TEST_F(EvaluateCliTest, TextPrintsTableTwoOverallAndPerLighting) {
  WriteHalfDetections();
  const test::CliRun run = test::RunCli({"evaluate", rec_.string(), "--detections", det_.string()});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("Feature          Success rate  False positives   Frames"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("Overall: 4 frames"), std::string::npos) << run.out;
  for (const char* l : {"Lighting normal: 1 frame\n", "Lighting poor: 1 frame\n", "Lighting natural: 1 frame\n",
                        "Lighting dark: 1 frame\n"})
    EXPECT_NE(run.out.find(l), std::string::npos) << l << "\n" << run.out;
  EXPECT_NE(run.out.find("Other robots"), std::string::npos);
  EXPECT_NE(run.out.find("50.0 %"), std::string::npos);
}

TEST_F(EvaluateCliTest, EmptyDetectionFileScoresZero) {
  test::WriteText(det_, "");
  const test::CliRun run = test::RunCli({"evaluate", rec_.string(), "--detections", det_.string(), "--json"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  auto j = vision::Json::Parse(run.out);
  ASSERT_TRUE(j.ok());
  for (const auto& [name, s] : j->Find("features")->as_object()) {
    EXPECT_EQ(s.Find("success_rate")->as_number(), 0.0) << name;
    EXPECT_EQ(s.Find("false_positives")->as_number(), 0.0) << name;
  }
}

TEST_F(EvaluateCliTest, BadInputExitsWithTwoAndNamesTheInput) {
  WriteHalfDetections();
  test::ExpectUsageError({"evaluate", (dir_ / "absent").string(), "--detections", det_.string()},
                   "absent: no such recording folder");
  std::filesystem::create_directories(dir_ / "plain");
  test::ExpectUsageError({"evaluate", (dir_ / "plain").string(), "--detections", det_.string()}, "plain: not a recording");
  test::ExpectUsageError({"evaluate", rec_.string(), "--detections", (dir_ / "none.jsonl").string()},
                   "none.jsonl: no such file");
  test::ExpectUsageError({"evaluate", rec_.string()}, "--detections is required");
  test::ExpectUsageError({"evaluate", "--detections", det_.string()}, "missing the recording folder");

  test::WriteText(dir_ / "broken.jsonl",
                  "{\"frame\": 0, \"field_boundary\": {\"found\": false, \"polygon_px\": []},\n");
  test::ExpectUsageError({"evaluate", rec_.string(), "--detections", (dir_ / "broken.jsonl").string()}, "broken.jsonl:1: ");

  auto other = test::EmptyDetections(12);
  test::WriteDetectionsFile(dir_ / "other.jsonl", {other});
  test::ExpectUsageError({"evaluate", rec_.string(), "--detections", (dir_ / "other.jsonl").string()},
                   "other.jsonl:1: frame 12 is not a frame of the recording");

  std::filesystem::remove(rec_ / "ground_truth.jsonl");
  test::ExpectUsageError({"evaluate", rec_.string(), "--detections", det_.string()}, "no ground truth");
}

}  // namespace
}  // namespace sv
