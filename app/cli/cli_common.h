#pragma once
// Helpers shared by the CLI's commands: loading the inputs every command takes the same way.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/cli/cli_args.h"
#include "vision/camera/camera_model.h"
#include "vision/core/json.h"
#include "vision/geometry/robot_config.h"
#include "vision/io/frame_source.h"
#include "vision/io/open_frame_source.h"
#include "vision/pipeline/pipeline_config.h"
#include "vision/pipeline/pipelines_by_size.h"

namespace sv::app {

// --camera FILE if given (OpenCV or ROS YAML), else the built-in ~150 deg wide-angle camera.
// A bad file is a UsageError naming the file and the field.
vision::CameraModel LoadCameraOrDefault(const CliArgs& args, const std::string& option = "--camera");

// --config FILE if given, else the built-in defaults; a bad file is a UsageError naming file and key.
// The ball model: --ball-model FILE when the command has that option and it is given, else the
// shipped one (resources/models/ball_cascade.yaml); a bad model file is a UsageError naming it.
vision::PipelineConfig LoadPipelineConfigOrDefault(const CliArgs& args, const std::string& option = "--config");

// The input of a command that reads frames, as the GUI takes it: a recording folder (its frames
// with their poses, its own camera), a folder of images or a video (no pose: the pipeline runs
// its image-space rules). Cameras are no input here.
struct FrameInput {
  std::string input;                           // as the user named it, for messages
  vision::InputKind kind = vision::InputKind::kRecording;
  std::unique_ptr<vision::FrameSource> source;
  // The recording's camera; else --camera FILE's (for images of its size); else none.
  std::optional<vision::CameraModel> camera;
  double stand_in_hfov_rad = 0.0;              // --hfov-deg: the pinhole stand-in for other sizes
  bool skip_bad_frames = false;                // --skip-bad-frames: go on past a frame that cannot be read
};

// The options FrameInput reads (--camera, --hfov-deg, --skip-bad-frames), to append to a command's own.
std::vector<CliArgs::Option> FrameInputOptions();

// Opens `input` for `command`. A missing input, a folder without images, a file that is no
// video, a camera device or a bad --camera file is a UsageError naming the input and the problem.
FrameInput OpenFrameInput(const CliArgs& args, const std::string& command, const std::string& input);

// Whether the frame `r` read is one to process: true for a frame; false for a frame that cannot
// be read when --skip-bad-frames is given (a warning line on `err`). A frame that cannot be read
// otherwise, or a source that failed, is a UsageError naming `command` and the frame.
bool AcceptFrame(const FrameInput& in, const vision::ReadResult& r, const std::string& command, std::ostream& err);

// The pipeline for `frame` of `in`: one per image size (PipelinesBySize, built on first use). A
// recording's frames must be the size of its camera.yaml (else a UsageError naming the frame).
const vision::Pipeline& PipelineForFrame(const FrameInput& in, vision::PipelinesBySize& pipelines, const vision::Frame& frame,
                                         const std::string& command);

// Writes `offset` into the robot config at `path`: the file's other keys are kept when it exists,
// else `base` supplies them. A bad file or a failed write is a UsageError naming `command`.
void WriteOffsetInto(const std::filesystem::path& path, const vision::RobotConfig& base, const vision::KinematicOffset& offset,
                     const std::string& command);

// [x, y, z] as a JSON list.
vision::Json JsonVector3(const Eigen::Vector3d& v);

// Median of a copy of the values (0 for none).
double Median(std::vector<double> values);

}  // namespace sv::app
