#pragma once
// OpenFrameSource: the one place that turns an input the user names into a frame source, for the
// GUI and the CLI alike:
//   "camera:N", "camera:/dev/videoN", "/dev/videoN"   a live V4L2 camera (reconnecting)
//   a recording folder (recording.json inside)        frames with their recorded poses and camera
//   any other folder                                   its images, in natural name order
//   a file                                             a video
#include <memory>
#include <optional>
#include <string>

#include "vision/camera/camera_model.h"
#include "vision/core/result.h"
#include "vision/io/file_sources.h"
#include "vision/io/frame_source.h"
#include "vision/io/reconnecting_source.h"
#include "vision/io/v4l2_camera_source.h"

namespace sv::vision {

enum class InputKind { kCamera, kRecording, kImageFolder, kVideo };
const char* ToString(InputKind kind);

struct OpenInputOptions {
  bool loop = false;                        // files: start again at the end
  FileSourceOptions files;                  // image folders and videos (fps, poses); its loop is overridden by `loop`
  V4l2CameraOptions camera;                 // cameras (its device is overridden by the input)
  ReconnectPolicy reconnect;                // cameras
};

struct OpenedInput {
  std::unique_ptr<FrameSource> source;
  InputKind kind = InputKind::kImageFolder;
  std::optional<CameraModel> camera;        // the input's own camera (recordings carry one)
  std::string device;                       // cameras: the device path
};

// True for "camera:..." and "/dev/video..." inputs.
bool IsCameraInput(const std::string& input);

// Opens `input`. Errors name the input and the problem (a missing path, a folder without images,
// a file that is no video); a camera that is not there yet is no error: it is opened by a
// ReconnectingSource, whose reads say "connecting" until it appears.
Result<OpenedInput> OpenFrameSource(const std::string& input, const OpenInputOptions& options = {});

}  // namespace sv::vision
