#include "app/cli/commands.h"

namespace sv::app {

const std::vector<Command>& Commands() {
  static const std::vector<Command> kCommands = {
      {"bench-undistort", "round-trip error and cost of undistortion: Newton, LUT, OpenCV", RunBenchUndistort},
  };
  return kCommands;
}

}  // namespace sv::app
