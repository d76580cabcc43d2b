#include "vision/io/open_frame_source.h"

#include <filesystem>

#include "vision/io/recording.h"

namespace sv::vision {

const char* ToString(InputKind kind) {
  switch (kind) {
    case InputKind::kCamera: return "camera";
    case InputKind::kRecording: return "recording";
    case InputKind::kImageFolder: return "image folder";
    case InputKind::kVideo: return "video";
  }
  return "?";
}

bool IsCameraInput(const std::string& input) {
  return input.rfind("camera:", 0) == 0 || input.rfind("/dev/video", 0) == 0;
}

Result<OpenedInput> OpenFrameSource(const std::string& input, const OpenInputOptions& options) {
  OpenedInput out;
  if (input.empty()) return CodedError(ErrorCode::kUnknownInput, "no input given", {});
  if (IsCameraInput(input)) {
    V4l2CameraOptions o = options.camera;
    o.device = input.rfind("camera:", 0) == 0 ? input.substr(7) : input;
    std::string why;
    if (!o.Check(&why)) return Error{input + ": " + why};
    out.kind = InputKind::kCamera;
    out.device = V4l2DevicePath(o.device);
    out.source = std::make_unique<ReconnectingSource>(
        [o]() -> Result<std::unique_ptr<FrameSource>> {
          auto cam = V4l2CameraSource::Open(o);
          if (!cam) return cam.failure();
          return std::unique_ptr<FrameSource>(std::move(cam).value());
        },
        "camera " + out.device, options.reconnect);
    return out;
  }
  const std::filesystem::path path(input);
  std::error_code ec;
  if (!std::filesystem::exists(path, ec))
    return CodedError(ErrorCode::kNoSuchFile, input + ": no such file or folder", {input});
  if (IsRecordingFolder(path)) {
    auto s = RecordingSource::Open(path, options.loop);
    if (!s) return s.failure();
    out.kind = InputKind::kRecording;
    out.camera = (*s)->recording().camera;
    out.source = std::move(s).value();
    return out;
  }
  FileSourceOptions files = options.files;
  files.loop = options.loop;
  if (std::filesystem::is_directory(path, ec)) {
    auto s = ImageFolderSource::Open(path, files);
    if (!s) return s.failure();
    out.kind = InputKind::kImageFolder;
    out.source = std::move(s).value();
    return out;
  }
  auto s = VideoFileSource::Open(path, files);
  if (!s) return s.failure();
  out.kind = InputKind::kVideo;
  out.source = std::move(s).value();
  return out;
}

}  // namespace sv::vision
