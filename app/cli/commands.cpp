#include "app/cli/commands.h"

namespace sv::app {

const std::vector<Command>& Commands() {
  static const std::vector<Command> kCommands = {
      {"bench-undistort", "round-trip error and cost of undistortion: Newton, LUT, OpenCV", RunBenchUndistort},
      {"synth", "render a synthetic recording with ground truth (frames, metadata, truth, field masks)", RunSynth},
      {"detect", "run the vision pipeline over a recording, one JSON object per frame", RunDetect},
      {"overlay", "draw the pipeline's detections onto a recording's frames (PNG)", RunOverlay},
      {"bench", "time the pipeline per stage over a recording against a cvtColor+Canny+Hough floor", RunBench},
      {"config-defaults", "print the pipeline config with every key, its default and meaning", RunConfigDefaults},
      {"evaluate", "score detections against a rendered recording's ground truth (the paper's Table II)", RunEvaluate},
  };
  return kCommands;
}

}  // namespace sv::app
