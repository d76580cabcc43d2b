// The projection-uncertainty map of calibrate-intrinsics against mrcal's (Debian's python3-mrcal,
// the reference the intrinsics issue names): scripts/compare_uncertainty_mrcal.py solves the same
// points again with mrcal, from our solution, and evaluates mrcal's worst-direction standard
// deviation at infinity at every node of our map. Both propagate the same covariance (the poses'
// included); they differ by the noise estimate only: ours divides the residuals' sum of squares by
// 2M - P (M points, P unknowns), mrcal by 2M, so every node's ratio must be sqrt(2M / (2M - P)).
// Skipped, saying so, where mrcal is not installed (it is not among the README's packages).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <opencv2/imgcodecs.hpp>

#include "calibration/board_poses.h"
#include "calibration/board_renderer.h"
#include "tests/support/cli_runner.h"
#include "tests/support/test_paths.h"
#include "vision/camera/camera.h"
#include "vision/core/json.h"

namespace sv {
namespace {

namespace fs = std::filesystem;

double Num(const vision::Json& j, const std::string& key) {
  const vision::Json* v = j.Find(key);
  return v && v->is_number() ? v->as_number() : std::nan("");
}

std::string Str(const vision::Json& j, const std::string& key) {
  const vision::Json* v = j.Find(key);
  return v && v->is_string() ? v->as_string() : "";
}

bool MrcalInstalled() { return std::system("/usr/bin/python3 -c 'import mrcal' > /dev/null 2>&1") == 0; }

// Runs the comparison on a calibrate-intrinsics JSON; its last line, parsed.
vision::Json Compare(const fs::path& calibration_json) {
  const std::string command = (test::SourceDir() / "scripts" / "compare_uncertainty_mrcal.py").string() + " '" +
                              calibration_json.string() + "' 2>&1";
  std::FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return vision::Json();
  std::string out, last;
  char buffer[4096];
  while (std::fgets(buffer, sizeof buffer, pipe)) out += buffer;
  const int status = pclose(pipe);
  EXPECT_EQ(status, 0) << out;
  std::printf("%s", out.c_str());
  const size_t end = out.find_last_not_of('\n');
  const size_t start = out.rfind('\n', end);
  last = out.substr(start == std::string::npos ? 0 : start + 1);
  auto j = vision::Json::Parse(last);
  EXPECT_TRUE(j.ok()) << out;
  return j.ok() ? j.value() : vision::Json();
}

void ExpectTheSameMap(const vision::Json& ours, const vision::Json& compared) {
  const double two_m = Num(ours, "observations"), p = Num(ours, "unknowns");
  ASSERT_GT(two_m, p);
  const double expected = std::sqrt(two_m / (two_m - p));
  EXPECT_GT(Num(compared, "nodes"), 100);
  // The same optimum: mrcal, started from ours, stays there.
  EXPECT_NEAR(Num(compared, "fx_mrcal"), Num(compared, "fx_ours"), 1e-3 * Num(compared, "fx_ours"));
  EXPECT_NEAR(Num(compared, "rms_mrcal_px") * std::sqrt(2.0), Num(compared, "rms_ours_px"),
              0.01 * Num(compared, "rms_ours_px"));
  // Every node, not only on average.
  EXPECT_NEAR(Num(compared, "ratio_p5"), expected, 0.01 * expected);
  EXPECT_NEAR(Num(compared, "ratio_p95"), expected, 0.01 * expected);
  EXPECT_NEAR(Num(compared, "ratio_median"), expected, 0.005 * expected);
}

vision::Json CalibrateWithJson(const std::vector<std::string>& head, const std::vector<std::string>& images, const fs::path& json_path) {
  std::vector<std::string> args = head;
  args.insert(args.end(), images.begin(), images.end());
  const test::CliRun run = test::RunCli(args);
  EXPECT_EQ(run.exit_code, 0) << run.err;
  test::WriteText(json_path, run.out);
  auto j = vision::Json::Parse(run.out);
  EXPECT_TRUE(j.ok()) << run.out;
  return j.ok() ? j.value() : vision::Json();
}

// The default 150 deg lens, rational model, 20 rendered chessboard views.
TEST(UncertaintyMrcalTest, RationalModelOnTheWideLensMatchesMrcal) {
  if (!MrcalInstalled()) GTEST_SKIP() << "mrcal not installed (apt-get install python3-mrcal); skipping";
  test::ScratchDir dir;
  calibration::BoardSpec board;
  board.grid = {9, 6};
  board.square_size_m = 0.03;
  const calibration::BoardRenderer renderer(vision::DefaultWideAngleCamera(), board);
  std::vector<std::string> images;
  const auto poses = calibration::PlanCalibrationPoses(renderer, 20, 3);
  for (size_t i = 0; i < poses.size(); ++i) {
    images.push_back((dir / ("view" + std::to_string(i) + ".png")).string());
    ASSERT_TRUE(cv::imwrite(images.back(), renderer.Render(poses[i], static_cast<uint32_t>(i + 1))));
  }
  const fs::path json = dir / "calibration.json";
  const vision::Json ours = CalibrateWithJson({"calibrate-intrinsics", "--board", "chessboard:9x6", "--square", "0.03", "--out",
                                               (dir / "camera.yaml").string(), "--json"},
                                              images, json);
  ASSERT_EQ(Str(ours, "model"), "rational");
  ExpectTheSameMap(ours, Compare(json));
}

// OpenCV's own sample views (Debian's opencv-doc), plumb_bob.
TEST(UncertaintyMrcalTest, PlumbBobOnOpenCvsSampleViewsMatchesMrcal) {
  if (!MrcalInstalled()) GTEST_SKIP() << "mrcal not installed (apt-get install python3-mrcal); skipping";
  const fs::path samples = "/usr/share/doc/opencv-doc/examples/data";
  std::vector<std::string> images;
  for (int i = 1; i <= 14; ++i) {
    const fs::path f = samples / (std::string(i < 10 ? "left0" : "left") + std::to_string(i) + ".jpg");
    if (fs::exists(f)) images.push_back(f.string());
  }
  if (images.size() < 13) GTEST_SKIP() << samples << ": OpenCV's left*.jpg not found (apt-get install opencv-doc); skipping";
  test::ScratchDir dir;
  const fs::path json = dir / "calibration.json";
  const vision::Json ours = CalibrateWithJson({"calibrate-intrinsics", "--board", "9x6", "--square", "0.025", "--model", "plumb_bob",
                                               "--out", (dir / "camera.yaml").string(), "--json"},
                                              images, json);
  ExpectTheSameMap(ours, Compare(json));
}

}  // namespace
}  // namespace sv
