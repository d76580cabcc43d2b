#pragma once
// Helpers shared by the CLI's commands: loading the inputs every command takes the same way.
#include <filesystem>
#include <string>

#include "app/cli/cli_args.h"
#include "vision/camera/camera_model.h"
#include "vision/core/json.h"
#include "vision/geometry/robot_config.h"
#include "vision/pipeline/pipeline_config.h"

namespace sv::app {

// --camera FILE if given (OpenCV or ROS YAML), else the built-in ~150 deg wide-angle camera.
// A bad file is a UsageError naming the file and the field.
vision::CameraModel LoadCameraOrDefault(const CliArgs& args, const std::string& option = "--camera");

// --config FILE if given, else the built-in defaults; a bad file is a UsageError naming file and key.
// The ball model: --ball-model FILE when the command has that option and it is given, else the
// shipped one (resources/models/ball_cascade.yaml); a bad model file is a UsageError naming it.
vision::PipelineConfig LoadPipelineConfigOrDefault(const CliArgs& args, const std::string& option = "--config");

// Writes `offset` into the robot config at `path`: the file's other keys are kept when it exists,
// else `base` supplies them. A bad file or a failed write is a UsageError naming `command`.
void WriteOffsetInto(const std::filesystem::path& path, const vision::RobotConfig& base, const vision::KinematicOffset& offset,
                     const std::string& command);

// [x, y, z] as a JSON list.
vision::Json JsonVector3(const Eigen::Vector3d& v);

// Median of a copy of the values (0 for none).
double Median(std::vector<double> values);

}  // namespace sv::app
