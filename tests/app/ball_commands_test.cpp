// soccer-vision-cli samples and train-ball, run as a user runs them: harvest from a rendered
// recording, augment, preview, list, train (the JSON keys the docs promise), detect with the new
// model; bad input is exit 2 and one line naming it.
#include <filesystem>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "tests/support/cli_runner.h"
#include "tests/support/test_paths.h"
#include "vision/core/json.h"

namespace sv {
namespace {

TEST(BallCommandsTest, HarvestAugmentPreviewTrainAndDetect) {
  test::ScratchDir dir;
  const std::string rec = (dir / "rec").string(), set = (dir / "set").string(), model = (dir / "model.yaml").string();
  ASSERT_EQ(test::RunCli({"synth", "--out", rec, "--frames", "12", "--seed", "3"}).exit_code, 0);
  const test::CliRun harvest = test::RunCli({"samples", "harvest", rec, "--out", set, "--quiet"});
  ASSERT_EQ(harvest.exit_code, 0) << harvest.err;
  EXPECT_NE(harvest.out.find("positives"), std::string::npos);
  ASSERT_EQ(test::RunCli({"samples", "augment", set}).exit_code, 0);
  const test::CliRun list = test::RunCli({"samples", "list", set, "--json"});
  ASSERT_EQ(list.exit_code, 0) << list.err;
  auto j = vision::Json::Parse(list.out);
  ASSERT_TRUE(j.ok()) << list.out;
  const double positives = j->Find("positives")->as_number(), augmented = j->Find("augmented")->as_number();
  ASSERT_GT(positives, 0);
  EXPECT_EQ(augmented, 9 * positives);
  // The first sample's ten, side by side.
  const double first = j->Find("samples")->as_array().front().Find("id")->as_number();
  const std::string png = (dir / "preview.png").string();
  const test::CliRun preview = test::RunCli({"samples", "preview", set, std::to_string(static_cast<int>(first)), "--out", png, "--size", "32"});
  ASSERT_EQ(preview.exit_code, 0) << preview.err;
  const cv::Mat strip = cv::imread(png);
  EXPECT_EQ(strip.rows, 32);
  EXPECT_EQ(strip.cols, 320);

  const test::CliRun train = test::RunCli({"train-ball", set, "--out", model, "--weak", "6", "--json"});
  ASSERT_EQ(train.exit_code, 0) << train.err;
  EXPECT_NE(train.err.find("train-ball ["), std::string::npos) << "a progress bar on stderr";
  auto t = vision::Json::Parse(train.out);
  ASSERT_TRUE(t.ok()) << train.out;
  for (const char* key : {"seconds", "positives", "negatives", "stages", "test_tpr", "test_fpr"}) EXPECT_NE(t->Find(key), nullptr) << key;
  EXPECT_EQ(t->Find("positives")->as_number(), positives + augmented);
  ASSERT_TRUE(t->Find("stages")->is_array());
  for (const vision::Json& s : t->Find("stages")->as_array()) {
    EXPECT_NE(s.Find("hit_rate"), nullptr);
    EXPECT_NE(s.Find("false_alarm_rate"), nullptr);
  }
  const test::CliRun detect = test::RunCli({"detect", rec, "--out", (dir / "det.jsonl").string(), "--ball-model", model});
  EXPECT_EQ(detect.exit_code, 0) << detect.err;
}

TEST(BallCommandsTest, BadInputIsExitTwoAndOneLineNamingIt) {
  test::ScratchDir dir;
  test::ExpectUsageError({"train-ball", (dir / "none").string(), "--out", (dir / "m.yaml").string()}, "none");
  test::ExpectUsageError({"samples", "augment", (dir / "none").string()}, "none");
  test::ExpectUsageError({"samples", "frobnicate"}, "frobnicate");
  test::ExpectUsageError({"samples"}, "samples");
  test::WriteText(dir / "bad.yaml", "format: soccer-vision-ball-model\nversion: 1\n");
  const std::string rec = (dir / "rec").string();
  ASSERT_EQ(test::RunCli({"synth", "--out", rec, "--frames", "1"}).exit_code, 0);
  test::ExpectUsageError({"detect", rec, "--out", (dir / "d.jsonl").string(), "--ball-model", (dir / "bad.yaml").string()}, "bad.yaml");
  test::ExpectUsageError({"samples", "harvest", (dir / "none").string(), "--out", (dir / "set").string(), "--quiet"}, "none");
  ASSERT_EQ(test::RunCli({"samples", "harvest", rec, "--out", (dir / "set").string(), "--quiet"}).exit_code, 0);
  test::ExpectUsageError({"samples", "preview", (dir / "set").string(), "99999", "--out", (dir / "p.png").string()}, "99999");
}

}  // namespace
}  // namespace sv
