#include "vision/io/v4l2_camera_source.h"

#include <sys/stat.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdlib>

#include "vision/core/check_fail.h"

namespace sv::vision {

std::string V4l2DevicePath(const std::string& device) {
  const bool all_digits = !device.empty() && std::all_of(device.begin(), device.end(), [](unsigned char c) { return std::isdigit(c); });
  return all_digits ? "/dev/video" + device : device;
}

bool V4l2CameraOptions::Check(std::string* why) const {
  if (device.empty()) return CheckFail(why, "device: empty (give an index like 0 or a path like /dev/video0)");
  if (width < 16 || width > 4096) return CheckFail(why, "width: must be in [16, 4096]");
  if (height < 16 || height > 4096) return CheckFail(why, "height: must be in [16, 4096]");
  if (!(fps > 0.0 && fps <= 240.0)) return CheckFail(why, "fps: must be in (0, 240]");
  if (!fourcc.empty() && fourcc.size() != 4) return CheckFail(why, "fourcc: must be 4 characters (e.g. MJPG, YUYV) or empty");
  if (read_timeout_s < 1 || read_timeout_s > 30) return CheckFail(why, "read_timeout_s: must be in [1, 30]");
  return true;
}

V4l2CameraSource::V4l2CameraSource(V4l2CameraOptions options)
    : options_(std::move(options)), path_(V4l2DevicePath(options_.device)) {}

Result<std::unique_ptr<V4l2CameraSource>> V4l2CameraSource::Open(const V4l2CameraOptions& options) {
  std::string why;
  if (!options.Check(&why)) return Error{"camera options: " + why};
  std::unique_ptr<V4l2CameraSource> s(new V4l2CameraSource(options));
  struct stat st{};
  if (::stat(s->path_.c_str(), &st) != 0)
    return CodedError(ErrorCode::kNoCameraDevice, s->path_ + ": no such camera device (is it plugged in?)", {s->path_});
  if (!S_ISCHR(st.st_mode)) return Error{s->path_ + ": not a video device"};
  // OpenCV's V4L2 backend waits this long in select() for a frame (default 10 s); a lost camera
  // must be noticed sooner. Read once by OpenCV, so it is set before the first open.
  ::setenv("OPENCV_VIDEOIO_V4L_SELECT_TIMEOUT", std::to_string(options.read_timeout_s).c_str(), 0);
  if (!s->capture_.open(s->path_, cv::CAP_V4L2) || !s->capture_.isOpened())
    return CodedError(ErrorCode::kCannotOpenCamera, s->path_ + ": cannot open the camera (busy, or no permission: is the user in the 'video' group?)",
                      {s->path_, "busy, or no permission: is the user in the 'video' group?"});

  auto set = [&](int prop, double value, const std::string& what) {
    if (!s->capture_.set(prop, value)) s->warnings_.push_back(what + ": refused by the device");
  };
  if (!options.fourcc.empty()) {
    const auto& f = options.fourcc;
    set(cv::CAP_PROP_FOURCC, cv::VideoWriter::fourcc(f[0], f[1], f[2], f[3]), "fourcc " + f);
  }
  set(cv::CAP_PROP_FRAME_WIDTH, options.width, "width");
  set(cv::CAP_PROP_FRAME_HEIGHT, options.height, "height");
  set(cv::CAP_PROP_FPS, options.fps, "fps");
  const CameraControls& c = options.controls;
  // Auto modes first: a manual value is ignored by the driver while its auto mode is on.
  if (c.auto_exposure) set(cv::CAP_PROP_AUTO_EXPOSURE, *c.auto_exposure ? 3 : 1, "auto_exposure");
  if (c.auto_white_balance) set(cv::CAP_PROP_AUTO_WB, *c.auto_white_balance ? 1 : 0, "auto_white_balance");
  if (c.autofocus) set(cv::CAP_PROP_AUTOFOCUS, *c.autofocus ? 1 : 0, "autofocus");
  if (c.exposure) set(cv::CAP_PROP_EXPOSURE, *c.exposure, "exposure");
  if (c.brightness) set(cv::CAP_PROP_BRIGHTNESS, *c.brightness, "brightness");
  if (c.contrast) set(cv::CAP_PROP_CONTRAST, *c.contrast, "contrast");
  if (c.saturation) set(cv::CAP_PROP_SATURATION, *c.saturation, "saturation");
  if (c.gain) set(cv::CAP_PROP_GAIN, *c.gain, "gain");
  if (c.sharpness) set(cv::CAP_PROP_SHARPNESS, *c.sharpness, "sharpness");
  if (c.white_balance_temperature) set(cv::CAP_PROP_WB_TEMPERATURE, *c.white_balance_temperature, "white_balance_temperature");
  if (c.focus) set(cv::CAP_PROP_FOCUS, *c.focus, "focus");
  const int w = static_cast<int>(s->capture_.get(cv::CAP_PROP_FRAME_WIDTH));
  const int h = static_cast<int>(s->capture_.get(cv::CAP_PROP_FRAME_HEIGHT));
  if (w != options.width || h != options.height)
    s->warnings_.push_back("the device delivers " + std::to_string(w) + "x" + std::to_string(h) + ", not the requested " +
                           std::to_string(options.width) + "x" + std::to_string(options.height));
  return s;
}

ReadResult V4l2CameraSource::Read(Frame& frame) {
  cv::Mat image;
  if (!capture_.read(image) || image.empty())
    return {ReadStatus::kFailed, path_ + ": the camera stopped delivering frames (disconnected?)", {}};
  const double now = std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
  frame.bgr = image;
  frame.stamp_s = now;
  frame.index = index_;
  frame.name = "camera:" + path_ + "#" + std::to_string(index_);
  ++index_;
  if (options_.poses) {
    FramePose p = options_.poses->PoseAt(now, frame.index);
    frame.has_pose = true;
    frame.ego_from_camera = p.ego_from_camera;
    frame.kinematics = p.kinematics;
  }
  return {ReadStatus::kFrame, "", {}};
}

}  // namespace sv::vision
