#include "app/cli/commands.h"

namespace sv::app {

const std::vector<Command>& Commands() {
  static const std::vector<Command> kCommands = {
      {"demo", "render a small recording, run the pipeline on it and print the paper's Table II", RunDemo},
      {"bench-undistort", "round-trip error and cost of undistortion: Newton, LUT, OpenCV", RunBenchUndistort},
      {"synth", "render a synthetic recording with ground truth (frames, metadata, truth, field masks)", RunSynth},
      {"detect", "run the vision pipeline over a recording, image folder or video, one JSON object per frame", RunDetect},
      {"overlay", "draw the pipeline's detections onto the frames of a recording, image folder or video (PNG)", RunOverlay},
      {"bench", "time the pipeline per stage over a recording, image folder or video against a cvtColor+Canny+Hough floor",
       RunBench},
      {"config-defaults", "print the pipeline config with every key, its default and meaning", RunConfigDefaults},
      {"evaluate", "score detections against a rendered recording's ground truth (the paper's Table II)", RunEvaluate},
      {"score-real", "run the pipeline on real labelled frames (Bit-Bots, MSL) and score it against their labels", RunScoreReal},
      {"calibrate-intrinsics", "camera intrinsics from views of a chessboard, circle grid or ChArUco board",
       RunCalibrateIntrinsics},
      {"board", "write a printable calibration board (chessboard, circle grid, ChArUco) at true size", RunBoard},
      {"calibrate-kinematics", "torso-camera offsets from clicked correspondences (hill-climbing or Ceres)",
       RunCalibrateKinematics},
      {"calibrate-lines", "torso-camera offsets from field lines in a recording with known field poses (no clicks)",
       RunCalibrateLines},
      {"samples", "the ball's training samples: harvest from a rendered recording, augment, preview, list", RunSamples},
      {"train-ball", "train the ball's HOG/AdaBoost cascade and colour histograms from a sample set", RunTrainBall},
  };
  return kCommands;
}

}  // namespace sv::app
