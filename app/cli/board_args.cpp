#include "app/cli/board_args.h"

namespace sv::app {

std::vector<CliArgs::Option> BoardOptions() {
  return {{"--board", "KIND:COLSxROWS",
           "chessboard:9x6 (inner corners; a plain 9x6 is a chessboard), circles:4x11, acircles:4x11 (circles per "
           "row x rows) or charuco:7x5 (squares) (required)"},
          {"--square", "METRES", "side of one square (circle grids: the spacing), m, (0, 1] (required)"},
          {"--marker", "METRES", "ChArUco: side of one marker, m, below the square (required for charuco)"},
          {"--dict", "NAME", "ChArUco: the ArUco dictionary, e.g. DICT_4X4_50 (the default), DICT_5X5_100"}};
}

calibration::BoardSpec ParseBoardArgs(const CliArgs& args, const std::string& command) {
  auto board = calibration::ParseBoardSpec(args.Required("--board"));
  if (!board) throw UsageError(command + ": --board: " + board.error());
  calibration::BoardSpec b = board.value();
  args.Required("--square");
  b.square_size_m = args.Number("--square", 0.0, 1e-6, 1.0);
  if (b.kind == calibration::BoardKind::kCharuco) {
    if (!args.Value("--marker")) throw UsageError(command + ": --marker is required for a ChArUco board");
    b.marker_size_m = args.Number("--marker", 0.0, 1e-6, 1.0);
    b.dictionary = args.Value("--dict", b.dictionary);
  } else {
    if (args.Value("--marker")) throw UsageError(command + ": --marker: only ChArUco boards have markers");
    if (args.Value("--dict")) throw UsageError(command + ": --dict: only ChArUco boards have a dictionary");
    b.marker_size_m = 0.0;
  }
  std::string why;
  if (!b.Check(&why)) throw UsageError(command + ": " + why);
  return b;
}

}  // namespace sv::app
