#pragma once
// The board options calibrate-intrinsics and board share: --board KIND:COLSxROWS (or a plain
// COLSxROWS chessboard), --square M, and for ChArUco --marker M and --dict NAME.
#include <string>
#include <vector>

#include "app/cli/cli_args.h"
#include "calibration/board.h"

namespace sv::app {

std::vector<CliArgs::Option> BoardOptions();
// The board the options describe; a missing or bad value is a UsageError naming `command` and the
// option.
calibration::BoardSpec ParseBoardArgs(const CliArgs& args, const std::string& command);

}  // namespace sv::app
