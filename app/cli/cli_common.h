#pragma once
// Helpers shared by the CLI's commands: loading the inputs every command takes the same way.
#include <string>

#include "app/cli/cli_args.h"
#include "vision/camera/camera_model.h"
#include "vision/pipeline/pipeline_config.h"

namespace sv::app {

// --camera FILE if given (OpenCV or ROS YAML), else the built-in ~150 deg wide-angle camera.
// A bad file is a UsageError naming the file and the field.
vision::CameraModel LoadCameraOrDefault(const CliArgs& args, const std::string& option = "--camera");

// --config FILE if given, else the built-in defaults; a bad file is a UsageError naming file and key.
vision::PipelineConfig LoadPipelineConfigOrDefault(const CliArgs& args, const std::string& option = "--config");

// Median of a copy of the values (0 for none).
double Median(std::vector<double> values);

}  // namespace sv::app
