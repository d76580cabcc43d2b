#include "app/cli/cli_common.h"

#include <algorithm>

#include "vision/camera/camera.h"
#include "vision/camera/camera_file.h"

namespace sv::app {

vision::CameraModel LoadCameraOrDefault(const CliArgs& args, const std::string& option) {
  const auto path = args.Value(option);
  if (!path) return vision::DefaultWideAngleCamera();
  auto file = vision::ReadCameraFile(*path);
  if (!file) throw UsageError(file.error());
  return file->camera;
}

vision::PipelineConfig LoadPipelineConfigOrDefault(const CliArgs& args, const std::string& option) {
  vision::PipelineConfig config;
  if (const auto path = args.Value(option)) {
    auto read = vision::ReadPipelineConfig(*path);
    if (!read) throw UsageError(read.error());
    config = read.value();
  }
  if (const auto model = args.Value("--ball-model")) {
    auto read = vision::ReadBallModel(*model);
    if (!read) throw UsageError(read.error());
    config.ball_model = std::make_shared<const vision::BallModel>(std::move(read).value());
  } else if (config.ball.enabled) {
    // The shipped model: a missing or broken one is said here, naming the file, not deep inside.
    auto shipped = vision::DefaultBallModel();
    if (!shipped) throw UsageError(shipped.error() + " (the ball model that ships with the tool; or give --ball-model FILE)");
    config.ball_model = shipped.value();
  }
  return config;
}

double Median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

vision::Json JsonVector3(const Eigen::Vector3d& v) { return vision::Json(vision::Json::Array{v.x(), v.y(), v.z()}); }

void WriteOffsetInto(const std::filesystem::path& path, const vision::RobotConfig& base, const vision::KinematicOffset& offset,
                     const std::string& command) {
  vision::RobotConfig config = base;
  if (std::filesystem::exists(path)) {
    auto existing = vision::ReadRobotConfig(path);
    if (!existing) throw UsageError(command + ": --out: " + existing.error());
    config = existing.value();
  }
  config.offset = offset;
  if (auto s = vision::WriteRobotConfig(path, config); !s) throw UsageError(command + ": --out: " + s.error());
}

}  // namespace sv::app
