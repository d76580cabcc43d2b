// The robot config through ParseRobotConfig (what ReadRobotConfig uses). A config that parses must
// write back to text that reads back to the same config.
#include "tests/fuzz/fuzz_support.h"
#include "vision/geometry/robot_config.h"

using namespace sv;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto parsed = vision::ParseRobotConfig(fuzz::AsText(data, size), fuzz::kInputName);
  if (!parsed) {
    fuzz::CheckOneLineError(parsed.error(), fuzz::kInputName);
    return 0;
  }
  const std::string written = vision::FormatRobotConfig(parsed.value());
  const auto again = vision::ParseRobotConfig(written, "written");
  fuzz::FuzzCheck(again.ok(), "the robot config written from a parsed one does not read back: " + again.error());
  fuzz::FuzzCheck(vision::FormatRobotConfig(again.value()) == written,
                  "the robot config written, read back and written again differs:\n" + written);
  return 0;
}
