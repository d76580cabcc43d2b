// sv_cli_fixtures DIR: writes the inputs scripts/sanitize.sh feeds the CLI that no CLI command makes:
// rendered chessboard views (DIR/boards/board*.png, 7x5 inner corners, 3 cm squares, the tests'
// small lens) for calibrate-intrinsics, and a correspondence problem (DIR/clicks/: camera.yaml,
// robot.yaml, samples.json, 20 clicks with 1 px noise) for calibrate-kinematics. Exit 2 on failure.
#include <filesystem>
#include <iostream>
#include <opencv2/imgcodecs.hpp>

#include "calibration/board_poses.h"
#include "calibration/board_renderer.h"
#include "calibration/correspondence_file.h"
#include "calibration/synthetic_samples.h"
#include "tests/support/small_lens.h"
#include "vision/camera/camera.h"
#include "vision/camera/camera_file.h"
#include "vision/geometry/robot_config.h"

namespace fs = std::filesystem;
using namespace sv;

namespace {

bool WriteBoards(const fs::path& dir) {
  fs::create_directories(dir);
  calibration::BoardSpec board;
  board.grid = {7, 5};
  board.square_size_m = 0.03;
  const calibration::BoardRenderer renderer(test::SmallLens(), board);
  const auto poses = calibration::PlanCalibrationPoses(renderer, 10, 4);
  for (size_t i = 0; i < poses.size(); ++i) {
    const fs::path file = dir / ("board" + std::to_string(i) + ".png");
    if (!cv::imwrite(file.string(), renderer.Render(poses[i], static_cast<uint32_t>(i + 1)))) {
      std::cerr << file.string() << ": cannot write\n";
      return false;
    }
  }
  return true;
}

bool WriteClicks(const fs::path& dir) {
  fs::create_directories(dir);
  const auto camera = vision::WriteCameraFile(dir / "camera.yaml", vision::DefaultWideAngleCamera());
  const auto robot = vision::WriteRobotConfig(dir / "robot.yaml", vision::RobotConfig{});
  calibration::SyntheticSampleOptions o;
  o.count = 20;
  o.head_poses = 5;
  calibration::CorrespondenceSet set;
  set.camera = "camera.yaml";
  set.robot = fs::path("robot.yaml");
  set.samples = calibration::MakeSyntheticSamples(vision::DefaultWideAngleCamera(), vision::RobotDescription{}, o);
  const auto samples = calibration::WriteCorrespondenceFile(dir / "samples.json", set);
  for (const auto* status : {&camera, &robot, &samples}) {
    if (!status->ok()) {
      std::cerr << dir.string() << ": " << status->error() << "\n";
      return false;
    }
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: sv_cli_fixtures DIR\n";
    return 2;
  }
  const fs::path dir = argv[1];
  return WriteBoards(dir / "boards") && WriteClicks(dir / "clicks") ? 0 : 2;
}
