// board: a printable calibration board at true size (calibration/board_printer.h): the PNG a team
// prints (at the dpi given, 100 % scale) to calibrate with the board the tool expects; the square
// size in mm, the dpi and a 50 mm bar to check the print are in its bottom margin.
#include <iomanip>
#include <ostream>

#include "app/cli/board_args.h"
#include "app/cli/commands.h"
#include "calibration/board_printer.h"

namespace sv::app {

int RunBoard(const Argv& argv, std::ostream& out, std::ostream&) {
  std::vector<CliArgs::Option> declared = BoardOptions();
  declared.insert(declared.end(), {{"--out", "FILE.png", "the PNG to write (required)"},
                                   {"--dpi", "N", "pixels per inch to print at, 50..1200 (default 300)"},
                                   {"--margin", "MM", "white margin around the pattern, mm, at least one square (default 10)"}});
  CliArgs args("board", declared);
  if (!args.ParseOrHelp(argv, out)) return 0;
  if (!args.positionals().empty()) throw UsageError("board: unexpected argument " + args.positionals()[0]);
  const calibration::BoardSpec board = ParseBoardArgs(args, "board");
  calibration::PrintOptions options;
  options.dpi = args.Integer("--dpi", 300, 50, 1200);
  options.margin_mm = args.Number("--margin", 10.0, 0.0, 200.0);
  const std::string path = args.Required("--out");
  const double side_px = (board.Outline().width + 2 * std::max(options.margin_mm / 1000.0, board.square_size_m)) *
                         options.dpi / 0.0254;
  if (side_px > 20000 || (board.Outline().height + 0.04) * options.dpi / 0.0254 > 20000)
    throw UsageError("board: the board at " + std::to_string(options.dpi) + " dpi is over 20000 px a side; lower --dpi");
  const calibration::PrintedBoard printed = calibration::PrintBoard(board, options);
  if (auto s = calibration::WriteBoardPng(path, printed, options.dpi); !s) throw UsageError("board: --out: " + s.error());
  out << std::fixed << std::setprecision(1) << "wrote " << path << ": " << printed.image.cols << "x" << printed.image.rows
      << " px, " << 25.4 * printed.image.cols / options.dpi << " x " << 25.4 * printed.image.rows / options.dpi
      << " mm at " << options.dpi << " dpi (" << printed.caption << ")\n";
  return 0;
}

}  // namespace sv::app
