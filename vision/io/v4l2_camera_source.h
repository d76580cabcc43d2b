#pragma once
// A live camera through Video4Linux2 (cv::VideoCapture with the V4L2 backend), opened at a fixed
// format with fixed camera parameters (paper: "a fixed set of camera parameters, including for
// example brightness and exposure, are set in the camera device"), so colours stay consistent
// from frame to frame. Wrap it in ReconnectingSource to survive USB disconnects.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/videoio.hpp>

#include "vision/core/result.h"
#include "vision/io/frame_source.h"
#include "vision/io/pose_source.h"

namespace sv::vision {

// Device controls set on open; unset ones keep the device's value. Values are the driver's raw
// units (as `v4l2-ctl --list-ctrls` shows them).
struct CameraControls {
  std::optional<bool> auto_exposure;        // false: manual exposure (V4L2 menu 1), true: auto (3)
  std::optional<double> exposure;           // exposure_absolute, in 100 us units on UVC cameras
  std::optional<double> brightness;
  std::optional<double> contrast;
  std::optional<double> saturation;
  std::optional<double> gain;
  std::optional<double> sharpness;
  std::optional<bool> auto_white_balance;
  std::optional<double> white_balance_temperature;  // K
  std::optional<bool> autofocus;
  std::optional<double> focus;
};

struct V4l2CameraOptions {
  std::string device = "0";   // an index ("0") or a device path ("/dev/video0")
  int width = 640;            // px; [16, 4096]
  int height = 480;           // px; [16, 4096]
  double fps = 30.0;          // requested frame rate; (0, 240]
  std::string fourcc = "MJPG";  // pixel format asked of the device (4 characters; "" keeps its default)
  int read_timeout_s = 2;     // a read waits at most this long for a frame before the camera counts as lost; [1, 30]
  CameraControls controls;
  std::shared_ptr<const PoseSource> poses;  // null: identity pose
  bool Check(std::string* why = nullptr) const;
};

class V4l2CameraSource final : public FrameSource {
 public:
  static Result<std::unique_ptr<V4l2CameraSource>> Open(const V4l2CameraOptions& options);
  ReadResult Read(Frame& frame) override;
  std::string Describe() const override { return "camera " + path_; }
  // Settings the device refused or changed on open ("exposure: refused by the device"), for the GUI's status.
  const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  explicit V4l2CameraSource(V4l2CameraOptions options);
  V4l2CameraOptions options_;
  std::string path_;
  cv::VideoCapture capture_;
  std::vector<std::string> warnings_;
  int64_t index_ = 0;
};

// "0" -> "/dev/video0"; a path stays as it is.
std::string V4l2DevicePath(const std::string& device);

}  // namespace sv::vision
