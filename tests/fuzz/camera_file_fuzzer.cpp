// Camera files, both formats the project reads (OpenCV FileStorage YAML and ROS camera_info), through
// ParseCameraFile, the function ReadCameraFile reads every file with. A file that parses must
// write back (as OpenCV YAML and as the ROS export) to text that reads back to the same camera.
#include "tests/fuzz/fuzz_support.h"
#include "vision/camera/camera_file.h"

using namespace sv;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto parsed = vision::ParseCameraFile(fuzz::AsText(data, size), fuzz::kInputName);
  if (!parsed) {
    fuzz::CheckOneLineError(parsed.error(), fuzz::kInputName);
    return 0;
  }
  const std::string written = vision::FormatOpenCvCameraFile(parsed->camera, parsed->record);
  const auto again = vision::ParseCameraFile(written, "written");
  fuzz::FuzzCheck(again.ok(), "the camera file written from a parsed one does not read back: " + again.error());
  fuzz::FuzzCheck(vision::FormatOpenCvCameraFile(again->camera, again->record) == written,
                  "the camera file written, read back and written again differs:\n" + written);
  const auto ros = vision::ParseCameraFile(vision::FormatRosCameraInfo(parsed->camera), "ros");
  fuzz::FuzzCheck(ros.ok(), "the ROS export of a parsed camera does not read back: " + ros.error());
  fuzz::FuzzCheck(vision::FormatOpenCvCameraFile(ros->camera) == vision::FormatOpenCvCameraFile(parsed->camera),
                  "the ROS export read back is another camera:\n" + written);
  return 0;
}
