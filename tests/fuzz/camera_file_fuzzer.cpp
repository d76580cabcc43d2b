// Camera files, both formats the project reads (OpenCV FileStorage YAML and ROS camera_info), through
// ParseCameraFile, the function ReadCameraFile reads every file with. A file that parses must
// write back (as OpenCV YAML and as the ROS export) to text that reads back to the same camera.
#include "tests/fuzz/fuzz_support.h"
#include "vision/camera/camera_file.h"

using namespace sv;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto format = [](const vision::CameraFile& f) { return vision::FormatOpenCvCameraFile(f.camera, f.record); };
  const auto parsed =
      fuzz::CheckTextRoundTrip(fuzz::AsText(data, size), vision::ParseCameraFile, format, "the camera file");
  if (!parsed) return 0;
  const auto ros = vision::ParseCameraFile(vision::FormatRosCameraInfo(parsed->camera), "ros");
  fuzz::FuzzCheck(ros.ok(), "the ROS export of a parsed camera does not read back: " + ros.error());
  fuzz::FuzzCheck(vision::FormatOpenCvCameraFile(ros->camera) == vision::FormatOpenCvCameraFile(parsed->camera),
                  "the ROS export read back is another camera:\n" + format(*parsed));
  return 0;
}
