// soccer-vision-cli board, run as a user runs it: the PNG is the board at the dpi asked for, the
// detectors find it, and bad arguments exit 2 with one line.
#include <gtest/gtest.h>

#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "calibration/board_detector.h"
#include "tests/support/cli_runner.h"
#include "tests/support/test_paths.h"

namespace sv {
namespace {

std::string Bytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

TEST(BoardCommandTest, WritesAPrintableBoardTheDetectorsFind) {
  test::ScratchDir dir;
  const auto png = dir / "charuco.png";
  const test::CliRun run = test::RunCli({"board", "--board", "charuco:7x5", "--square", "0.03", "--marker", "0.022", "--out",
                                         png.string(), "--dpi", "150"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("150 dpi"), std::string::npos) << run.out;
  const cv::Mat image = cv::imread(png.string(), cv::IMREAD_GRAYSCALE);
  ASSERT_FALSE(image.empty());
  // 7 x 30 mm of squares and 2 x 30 mm of margin (one square, above the 10 mm asked) at 150 dpi.
  EXPECT_NEAR(image.cols, (0.21 + 0.06) / 0.0254 * 150, 1.0);
  // The PNG says its dpi: pHYs, 150 / 0.0254 = 5906 pixels per metre.
  const std::string bytes = Bytes(png);
  const size_t at = bytes.find("pHYs");
  ASSERT_NE(at, std::string::npos);
  const auto ppm = [&](size_t k) {
    return (static_cast<uint32_t>(static_cast<unsigned char>(bytes[k])) << 24) |
           (static_cast<uint32_t>(static_cast<unsigned char>(bytes[k + 1])) << 16) |
           (static_cast<uint32_t>(static_cast<unsigned char>(bytes[k + 2])) << 8) |
           static_cast<uint32_t>(static_cast<unsigned char>(bytes[k + 3]));
  };
  EXPECT_EQ(ppm(at + 4), 5906u);
  EXPECT_EQ(ppm(at + 8), 5906u);
  calibration::BoardSpec spec;
  spec.kind = calibration::BoardKind::kCharuco;
  spec.grid = {7, 5};
  spec.square_size_m = 0.03;
  spec.marker_size_m = 0.022;
  const calibration::ViewDetection d = calibration::DetectBoard(image, "print", calibration::BoardPattern(spec));
  ASSERT_TRUE(d.found()) << d.why;
  EXPECT_EQ(d.view.ids.size(), 24u);  // every inner corner

  const auto chess = dir / "chess.png";
  ASSERT_EQ(test::RunCli({"board", "--board", "9x6", "--square", "0.02", "--out", chess.string()}).exit_code, 0);
  calibration::BoardSpec nine;
  nine.grid = {9, 6};
  nine.square_size_m = 0.02;
  EXPECT_TRUE(calibration::DetectBoard(cv::imread(chess.string()), "print", calibration::BoardPattern(nine)).found());
}

TEST(BoardCommandTest, BadArgumentsExitWithTwo) {
  test::ScratchDir dir;
  const std::string out = (dir / "b.png").string();
  test::ExpectUsageError({"board", "--square", "0.03", "--out", out}, "--board is required");
  test::ExpectUsageError({"board", "--board", "9x6", "--out", out}, "--square is required");
  test::ExpectUsageError({"board", "--board", "9x6", "--square", "0.03"}, "--out is required");
  test::ExpectUsageError({"board", "--board", "9x6", "--square", "0.03", "--out", out, "--dpi", "20"}, "--dpi");
  test::ExpectUsageError({"board", "--board", "charuco:7x5", "--square", "0.03", "--out", out}, "--marker is required");
  test::ExpectUsageError({"board", "--board", "9x6", "--square", "0.5", "--out", out, "--dpi", "1200"}, "over 20000 px");
  test::ExpectUsageError({"board", "--board", "9x6", "--square", "0.03", "--out", (dir / "no/such/dir/b.png").string()},
                         "--out");
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace sv
