// The robot config through ParseRobotConfig (what ReadRobotConfig uses). A config that parses must
// write back to text that reads back to the same config.
#include "tests/fuzz/fuzz_support.h"
#include "vision/geometry/robot_config.h"

using namespace sv;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  fuzz::CheckTextRoundTrip(fuzz::AsText(data, size), vision::ParseRobotConfig, vision::FormatRobotConfig,
                           "the robot config");
  return 0;
}
