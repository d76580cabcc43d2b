#include "app/cli/cli_common.h"

#include <algorithm>
#include <cmath>
#include <ostream>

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

std::vector<CliArgs::Option> FrameInputOptions() {
  return {{"--camera", "FILE", "image folders and videos: camera file (OpenCV or ROS YAML) for images of its size"},
          {"--hfov-deg", "DEG", "image folders and videos: field of view of the pinhole stand-in for other sizes (default 70)"},
          {"--skip-bad-frames", "", "go on past a frame that cannot be read (a warning each) instead of stopping with exit 2"}};
}

FrameInput OpenFrameInput(const CliArgs& args, const std::string& command, const std::string& input) {
  FrameInput in;
  in.input = input;
  in.stand_in_hfov_rad = args.Number("--hfov-deg", 70.0, 1.0, 179.0) * M_PI / 180.0;
  in.skip_bad_frames = args.Flag("--skip-bad-frames");
  if (vision::IsCameraInput(input))
    throw UsageError(command + ": " + input + ": expected a recording, an image folder or a video, not a camera");
  auto opened = vision::OpenFrameSource(input);
  if (!opened) throw UsageError(command + ": " + opened.error());
  in.kind = opened->kind;
  in.camera = opened->camera;
  in.source = std::move(opened).value().source;
  if (!in.camera && args.Value("--camera")) {
    auto file = vision::ReadCameraFile(*args.Value("--camera"));
    if (!file) throw UsageError(command + ": --camera: " + file.error());
    in.camera = file->camera;
  }
  return in;
}

bool AcceptFrame(const FrameInput& in, const vision::ReadResult& r, const std::string& command, std::ostream& err) {
  if (r.status == vision::ReadStatus::kFrame) return true;
  if (r.status == vision::ReadStatus::kBadFrame) {
    if (!in.skip_bad_frames) throw UsageError(command + ": " + r.message + " (--skip-bad-frames to go on without it)");
    err << "soccer-vision-cli: " << command << ": warning: skipped " << r.message << "\n";
    return false;
  }
  throw UsageError(command + ": " + in.input + ": " + r.message);
}

const vision::Pipeline& PipelineForFrame(const FrameInput& in, vision::PipelinesBySize& pipelines, const vision::Frame& frame,
                                         const std::string& command) {
  if (in.kind == vision::InputKind::kRecording && in.camera && frame.bgr.size() != in.camera->image_size())
    throw UsageError(command + ": " + (std::filesystem::path(in.input) / frame.name).string() + ": " + std::to_string(frame.bgr.cols) +
                     "x" + std::to_string(frame.bgr.rows) + " does not match the recording's camera.yaml");
  return pipelines.For(frame.bgr.size());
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
