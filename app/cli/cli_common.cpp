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
  const auto path = args.Value(option);
  if (!path) return {};
  auto config = vision::ReadPipelineConfig(*path);
  if (!config) throw UsageError(config.error());
  return config.value();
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
