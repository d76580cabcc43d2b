// soccer-vision-cli bench, run as a user runs it: the JSON the issue specifies (frames, total_ms
// and floor_ms with median / min / max, every stage), --frames choosing frames spread over the
// recording, and bad arguments exiting 2 with one line naming the option. No time is asserted
// (timed tests flake on a shared machine); only the shape and consistency of the figures.
#include <gtest/gtest.h>

#include "tests/support/cli_runner.h"
#include "tests/support/test_paths.h"
#include "vision/core/json_reader.h"

namespace sv {
namespace {

namespace fs = std::filesystem;

class BenchCommandTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new test::ScratchDir();
    const test::CliRun r = test::RunCli({"synth", "--out", Recording(), "--frames", "6", "--seed", "3"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }
  static std::string Recording() { return (dir_->path() / "rec").string(); }
  static test::ScratchDir* dir_;
};
test::ScratchDir* BenchCommandTest::dir_ = nullptr;

void ExpectStat(vision::JsonReader& r, const vision::Json& j, const std::string& key) {
  const vision::Json* s = r.Field(j, key, "");
  ASSERT_NE(s, nullptr) << r.error();
  const double median = r.Number(*s, "median", key + "."), lo = r.Number(*s, "min", key + "."), hi = r.Number(*s, "max", key + ".");
  ASSERT_FALSE(r.failed()) << r.error();
  EXPECT_LE(lo, median) << key;
  EXPECT_LE(median, hi) << key;
  EXPECT_GE(lo, 0.0) << key;
}

TEST_F(BenchCommandTest, JsonHasEveryStageAndTheFloorOverTheChosenFrames) {
  const test::CliRun run = test::RunCli({"bench", Recording(), "--json", "--frames", "3"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto parsed = vision::Json::Parse(run.out);
  ASSERT_TRUE(parsed.ok()) << parsed.error() << "\n" << run.out;
  const vision::Json& j = parsed.value();
  vision::JsonReader r;
  EXPECT_EQ(r.Number(j, "frames", ""), 3.0);
  ExpectStat(r, j, "total_ms");
  ExpectStat(r, j, "floor_ms");
  EXPECT_GT(r.Number(*r.Field(j, "floor_ms", ""), "median", "floor_ms."), 0.0);
  const vision::Json* stages = r.Field(j, "stages", "");
  ASSERT_NE(stages, nullptr) << r.error();
  for (const char* stage : {"hsv", "field_boundary", "ball", "field_lines", "centre_circle", "goal_posts", "obstacles"})
    ExpectStat(r, *stages, stage);
  // Without --frames every frame is timed; more than the recording holds is all of them.
  for (const std::vector<std::string>& args : {std::vector<std::string>{"bench", Recording(), "--json"},
                                               {"bench", Recording(), "--json", "--frames", "50"}}) {
    const test::CliRun all = test::RunCli(args);
    ASSERT_EQ(all.exit_code, 0) << all.err;
    const auto p = vision::Json::Parse(all.out);
    ASSERT_TRUE(p.ok()) << p.error();
    EXPECT_EQ(r.Number(p.value(), "frames", ""), 6.0);
  }
  // The table for people: every stage, the total, the floor and their ratio.
  const test::CliRun table = test::RunCli({"bench", Recording(), "--frames", "2"});
  ASSERT_EQ(table.exit_code, 0) << table.err;
  for (const char* row : {"field_boundary", "goal_posts", "total", "floor", "total / floor"})
    EXPECT_NE(table.out.find(row), std::string::npos) << row << "\n" << table.out;
}

TEST_F(BenchCommandTest, BadArgumentsExitWithTwoAndNameTheProblem) {
  test::ExpectUsageError({"bench"}, "recording");
  test::ExpectUsageError({"bench", Recording(), "--frames", "0"}, "--frames");
  test::ExpectUsageError({"bench", Recording(), "--frames", "some"}, "--frames");
  test::ExpectUsageError({"bench", (dir_->path() / "absent").string()}, "absent");
  test::ExpectUsageError({"bench", Recording(), "--config", (dir_->path() / "none.yaml").string()}, "none.yaml");
  test::ExpectUsageError({"bench", Recording(), "--frobnicate"}, "--frobnicate");
}

}  // namespace
}  // namespace sv
