// soccer-vision-cli: the headless front end over sv_vision and sv_calibration.
// Exit codes: 0 success; 2 bad command line or bad input (one line on stderr saying which input
// and what is wrong); 1 an internal error.
#include <cstdlib>
#include <exception>
#include <iostream>

#include <opencv2/core/utils/logger.hpp>

#include "app/cli/cli_args.h"
#include "app/cli/commands.h"
#include "vision/core/error.h"
#include "vision/core/frame_heap.h"

namespace {

void PrintHelp(std::ostream& out) {
  out << "soccer-vision-cli: monocular soccer vision (Farazi, Allgeuer, Behnke 2015), headless\n\n"
         "usage: soccer-vision-cli COMMAND [OPTIONS]   (COMMAND --help for its options)\n\ncommands:\n";
  for (const auto& c : sv::app::Commands()) {
    std::string name = std::string("  ") + c.name;
    if (name.size() < 24) name.resize(24, ' ');
    out << name << c.summary << "\n";
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::ios::sync_with_stdio(false);
  sv::vision::KeepFrameBuffersInHeap();
  // OpenCV's own log lines (a file that is no video makes its back ends print a dozen) would break
  // the promise of one line on stderr per bad input; the CLI says what went wrong itself.
  // OPENCV_LOG_LEVEL, when set, still decides.
  if (!std::getenv("OPENCV_LOG_LEVEL")) cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
  // The same for FFmpeg's own lines ("[mjpeg @ 0x...] overread 8" for a video cut short), read by
  // OpenCV when it first opens a video: -8 is AV_LOG_QUIET.
  ::setenv("OPENCV_FFMPEG_LOGLEVEL", "-8", /*overwrite=*/0);
  if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h" || std::string(argv[1]) == "help") {
    PrintHelp(std::cout);
    return argc < 2 ? 2 : 0;
  }
  const std::string name = argv[1];
  const sv::app::Argv args(argv + 2, argv + argc);
  for (const auto& c : sv::app::Commands()) {
    if (name != c.name) continue;
    try {
      return c.run(args, std::cout, std::cerr);
    } catch (const sv::app::UsageError& e) {
      std::cerr << "soccer-vision-cli: " << e.what() << "\n";
      return 2;
    } catch (const sv::vision::ContractError& e) {
      std::cerr << "soccer-vision-cli: internal error: " << e.what() << "\n";
      return 1;
    } catch (const std::exception& e) {
      std::cerr << "soccer-vision-cli: internal error: " << e.what() << "\n";
      return 1;
    }
  }
  std::cerr << "soccer-vision-cli: unknown command '" << name << "' (see soccer-vision-cli --help)\n";
  return 2;
}
