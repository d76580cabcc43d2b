// soccer-vision-cli score-real, run as a user runs it, on small datasets laid out as the Bit-Bots'
// and the MSL frames are (rendered frames standing in for the real ones, with hand-made labels):
// the table and the JSON count what the labels hold, and bad inputs exit 2 with one line naming
// the input and the problem. (The real frames themselves: tests/vision/pipeline/real_images_test.cpp.)
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "tests/support/cli_runner.h"
#include "tests/support/test_paths.h"
#include "vision/core/json_reader.h"

namespace sv {
namespace {

namespace fs = std::filesystem;

class ScoreRealCommandTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new test::ScratchDir();
    const fs::path rec = dir_->path() / "rec";
    const test::CliRun r = test::RunCli({"synth", "--out", rec.string(), "--frames", "2", "--seed", "7"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    // Bit-Bots layout: images/, labels/, yoeo_segmentations/ (the renderer's field mask as class 2,
    // a painted band as class 1).
    const fs::path bb = BitBots();
    for (const char* sub : {"images", "labels", "yoeo_segmentations"}) fs::create_directories(bb / sub);
    for (int i = 0; i < 2; ++i) {
      const std::string stem = "f" + std::to_string(i);
      const cv::Mat bgr = cv::imread((rec / "frames" / ("00000" + std::to_string(i) + ".png")).string());
      const cv::Mat field = cv::imread((rec / "labels" / "field" / ("00000" + std::to_string(i) + ".png")).string(),
                                       cv::IMREAD_GRAYSCALE);
      ASSERT_FALSE(bgr.empty());
      ASSERT_FALSE(field.empty());
      ASSERT_TRUE(cv::imwrite((bb / "images" / (stem + ".png")).string(), bgr));
      cv::Mat seg = cv::Mat::zeros(field.size(), CV_8U);
      seg.setTo(2, field > 127);
      cv::line(seg, {20, bgr.rows - 20}, {bgr.cols - 20, bgr.rows - 20}, cv::Scalar(1), 5);
      ASSERT_TRUE(cv::imwrite((bb / "yoeo_segmentations" / (stem + ".png")).string(), seg));
      // A ball, a post and two robots (Bit-Bots classes 0, 1, 2).
      test::WriteText(bb / "labels" / (stem + ".txt"),
                      "0 0.5 0.8 0.05 0.05\n1 0.1 0.3 0.02 0.3\n2 0.7 0.6 0.1 0.3\n2 0.3 0.6 0.1 0.3\n");
    }
    // MSL layout: a .jpg with its .txt beside it, below a day's folder.
    const fs::path msl = Msl() / "20240222" / "r1";
    fs::create_directories(msl);
    ASSERT_TRUE(cv::imwrite((msl / "cam0.jpg").string(), cv::imread((rec / "frames" / "000000.png").string())));
    test::WriteText(msl / "cam0.txt",
                    "0 0.5 0.8 0.05 0.05\n1 0.7 0.6 0.1 0.3\n4 0.1 0.3 0.02 0.3\n3 0.5 0.5 0.1 0.1\n");
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }
  static fs::path BitBots() { return dir_->path() / "bitbots"; }
  static fs::path Msl() { return dir_->path() / "msl"; }
  static test::ScratchDir* dir_;
};
test::ScratchDir* ScoreRealCommandTest::dir_ = nullptr;

TEST_F(ScoreRealCommandTest, BitBotsJsonCountsTheLabelsAndScoresBoundaryAndLines) {
  const test::CliRun r = test::RunCli({"score-real", "--dataset", "bitbots", BitBots().string(), "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto parsed = vision::Json::Parse(r.out);
  ASSERT_TRUE(parsed.ok()) << parsed.error() << "\n" << r.out;
  const vision::Json& j = parsed.value();
  vision::JsonReader rd;
  EXPECT_EQ(rd.String(j, "dataset", ""), "bitbots");
  EXPECT_EQ(rd.Number(j, "frames", ""), 2.0);
  const vision::Json* fb = rd.Field(j, "field_boundary", "");
  ASSERT_NE(fb, nullptr);
  EXPECT_EQ(rd.Number(*fb, "with_mask", ""), 2.0);
  EXPECT_EQ(rd.Number(*fb, "objects", ""), 6.0);  // balls and robots
  // The rendered field is found where its mask is.
  EXPECT_GE(rd.Number(*fb, "mean_iou", ""), 0.8);
  for (const auto& [key, labelled] :
       std::vector<std::pair<std::string, double>>{{"ball", 2}, {"goal_posts", 2}, {"robots", 4}}) {
    const vision::Json* s = rd.Field(j, key, "");
    ASSERT_NE(s, nullptr) << key;
    EXPECT_EQ(rd.Number(*s, "labelled", ""), labelled) << key;
    EXPECT_LE(rd.Number(*s, "found", ""), labelled) << key;
    EXPECT_LE(rd.Number(*s, "false", ""), rd.Number(*s, "detections", "")) << key;
  }
  const vision::Json* lines = rd.Field(j, "field_lines", "");
  ASSERT_NE(lines, nullptr);
  EXPECT_EQ(rd.Number(*lines, "frames", ""), 2.0);
  EXPECT_GT(rd.Number(*lines, "skeleton_px", ""), 500.0);  // two bands nearly the image's width
  EXPECT_EQ(rd.Number(*lines, "tolerance_px", ""), 3.0);
  ASSERT_FALSE(rd.failed()) << rd.error();

  // The table for people.
  const test::CliRun table =
      test::RunCli({"score-real", "--dataset", "bitbots", BitBots().string(), "--line-tolerance-px", "2"});
  ASSERT_EQ(table.exit_code, 0) << table.err;
  for (const char* row : {"Field boundary", "Goal posts", "Robots", "Ball candidates", "False share", "mean IoU",
                          "Field lines", "within 2.0 px"})
    EXPECT_NE(table.out.find(row), std::string::npos) << row << "\n" << table.out;
}

TEST_F(ScoreRealCommandTest, MslUsesItsClassMapAndHasNoMasks) {
  const test::CliRun r = test::RunCli({"score-real", "--dataset", "msl", Msl().string(), "--json", "--config",
                                       (test::SourceDir() / "resources" / "configs" / "robocup_ml_msl.yaml").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const vision::Json j = vision::Json::Parse(r.out).value();
  vision::JsonReader rd;
  EXPECT_EQ(rd.Number(j, "frames", ""), 1.0);
  EXPECT_EQ(rd.Number(*rd.Field(j, "ball", ""), "labelled", ""), 1.0);
  EXPECT_EQ(rd.Number(*rd.Field(j, "robots", ""), "labelled", ""), 1.0);      // class 1
  EXPECT_EQ(rd.Number(*rd.Field(j, "goal_posts", ""), "labelled", ""), 1.0);  // class 4
  EXPECT_EQ(rd.Number(*rd.Field(j, "field_boundary", ""), "with_mask", ""), 0.0);
  EXPECT_EQ(rd.Number(*rd.Field(j, "field_lines", ""), "frames", ""), 0.0);
  ASSERT_FALSE(rd.failed()) << rd.error();
  const test::CliRun table = test::RunCli({"score-real", "--dataset", "msl", Msl().string()});
  ASSERT_EQ(table.exit_code, 0) << table.err;
  EXPECT_NE(table.out.find("no segmentation masks"), std::string::npos) << table.out;
  EXPECT_EQ(table.out.find("Field lines"), std::string::npos) << table.out;
}

TEST_F(ScoreRealCommandTest, BadInputsExitWithTwoAndNameTheProblem) {
  test::ExpectUsageError({"score-real", BitBots().string()}, "--dataset");
  test::ExpectUsageError({"score-real", "--dataset", "spl", BitBots().string()}, "spl");
  test::ExpectUsageError({"score-real", "--dataset", "bitbots"}, "DIR");
  test::ExpectUsageError({"score-real", "--dataset", "bitbots", (dir_->path() / "absent").string()},
                         "absent: no such folder");
  test::ExpectUsageError({"score-real", "--dataset", "bitbots", Msl().string()}, "not a Bit-Bots dataset folder");
  test::ExpectUsageError({"score-real", "--dataset", "bitbots", BitBots().string(), "--line-tolerance-px", "0"},
                         "--line-tolerance-px");
  test::ExpectUsageError(
      {"score-real", "--dataset", "bitbots", BitBots().string(), "--camera", (dir_->path() / "no.yaml").string()},
      "no.yaml");
  // A broken label line and a missing mask, each named.
  test::ScratchDir broken;
  fs::copy(BitBots(), broken.path() / "bb", fs::copy_options::recursive);
  test::WriteText(broken.path() / "bb" / "labels" / "f1.txt", "0 0.5 0.5\n");
  test::ExpectUsageError({"score-real", "--dataset", "bitbots", (broken.path() / "bb").string()}, "f1.txt:1:");
  fs::remove(broken.path() / "bb" / "yoeo_segmentations" / "f0.png");
  test::ExpectUsageError({"score-real", "--dataset", "bitbots", (broken.path() / "bb").string()},
                         "no segmentation mask");
}

}  // namespace
}  // namespace sv
