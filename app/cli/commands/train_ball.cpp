// train-ball: trains the ball model (the HOG/AdaBoost cascade and the ball's colour histograms)
// from a sample set and writes it (calibration/ball/ball_training.h; docs/formats.md, "Ball
// model"). A progress bar on stderr; per-stage hit and false-alarm rates, the wall time and the
// held-out split's true- and false-positive rates on stdout (or one JSON object).
#include <cmath>
#include <cstdio>
#include <ostream>

#include "app/cli/cli_common.h"
#include "app/cli/commands.h"
#include "calibration/ball/ball_training.h"

namespace sv::app {

int RunTrainBall(const Argv& argv, std::ostream& out, std::ostream& err) {
  calibration::BallTrainingOptions o;
  CliArgs args("train-ball",
               {{"--out", "MODEL", "the model file to write (YAML); required"},
                {"--weak", "N", "weak classifiers over all stages (default 20, as in the paper)"},
                {"--stages", "N", "at most N stages (default 10)"},
                {"--min-hit-rate", "R", "each stage passes at least this share of its positives (default 0.995)"},
                {"--max-false-alarm", "R", "each stage passes at most this share of its negatives (default 0.2)"},
                {"--test-fraction", "F", "held out for the test rates, by original (default 0.2)"},
                {"--seed", "S", "of the held-out draw (default 1)"},
                {"--window", "PX", "HOG window side (default 32)"},
                {"--cell", "PX", "HOG cell side (default 8)"},
                {"--block", "PX", "HOG block side, its stride half of it (default 16)"},
                {"--bins", "N", "HOG orientation bins (default 9)"},
                {"--signed", "", "signed gradients (bins over 360 deg)"},
                {"--no-augment-negatives", "", "the negatives alone, without their rotated and mirrored versions"},
                {"--energy-cell", "PX", "squares of this side add their gradient energy and brightness (default 8; 0: none)"},
                {"--colour-quantile", "Q", "the colour check accepts up to this quantile of the training balls' distances (default 0.98)"},
                {"--colour-prototypes", "N", "clusters of the balls' colour histograms (default 6)"},
                {"--json", "", "print one JSON object"},
                {"--quiet", "", "no progress bar"}},
               "SET");
  if (!args.ParseOrHelp(argv, out)) return 0;
  if (args.positionals().size() != 1) throw UsageError("train-ball: expected one sample set SET (see --help)");
  const std::string model_path = args.Required("--out");
  o.cascade.weak_classifiers = args.Integer("--weak", o.cascade.weak_classifiers, 1, 1000);
  o.cascade.max_stages = args.Integer("--stages", o.cascade.max_stages, 1, 100);
  o.cascade.min_hit_rate = args.Number("--min-hit-rate", o.cascade.min_hit_rate, 1e-6, 1);
  o.cascade.max_false_alarm_rate = args.Number("--max-false-alarm", o.cascade.max_false_alarm_rate, 1e-6, 1);
  o.test_fraction = args.Number("--test-fraction", o.test_fraction, 0, 0.9);
  o.seed = static_cast<uint64_t>(args.Integer("--seed", 1, 0, 2147483647));
  o.layout.window_px = args.Integer("--window", o.layout.window_px, 8, 128);
  o.layout.cell_px = args.Integer("--cell", o.layout.cell_px, 2, 64);
  o.layout.block_px = args.Integer("--block", o.layout.block_px, 2, 128);
  o.layout.block_stride_px = o.layout.block_px / 2;
  o.layout.bins = args.Integer("--bins", o.layout.bins, 2, 36);
  if (args.Flag("--signed")) o.layout.signed_gradient = true;
  if (args.Flag("--no-augment-negatives")) o.augment_negatives = false;
  o.layout.energy_cell_px = args.Integer("--energy-cell", o.layout.energy_cell_px, 0, 64);
  o.colour_quantile = args.Number("--colour-quantile", o.colour_quantile, 0.01, 1);
  o.colour_prototypes = args.Integer("--colour-prototypes", o.colour_prototypes, 1, 64);
  if (std::string why; !o.Check(&why)) throw UsageError("train-ball: " + why);
  auto set = calibration::SampleSet::Open(args.positionals()[0]);
  if (!set) throw UsageError("train-ball: " + set.error());
  const bool bar = !args.Flag("--quiet");
  int shown = -1;
  std::string shown_message;
  const auto result = calibration::TrainBallCascade(set.value(), o, [&](double f, const std::string& message) {
    const int percent = static_cast<int>(std::lround(100 * f));
    if (!bar || (percent == shown && message == shown_message)) return;
    shown = percent;
    shown_message = message;
    const int width = 30, filled = static_cast<int>(std::lround(f * width));
    err << "\rtrain-ball [" << std::string(static_cast<size_t>(filled), '#') << std::string(static_cast<size_t>(width - filled), ' ') << "] "
        << static_cast<int>(std::lround(100 * f)) << " % " << message << "\x1b[K" << std::flush;
  });
  // On a failure the error line takes the progress bar's place, so stderr holds one line.
  const char* end_of_bar = shown >= 0 ? "\r\x1b[K" : "";
  if (result.status != calibration::BallTrainingResult::Status::kTrained) {
    err << end_of_bar << std::flush;
    throw UsageError("train-ball: " + result.message);
  }
  if (vision::Status s = vision::WriteBallModel(model_path, *result.model); !s) {
    err << end_of_bar << std::flush;
    throw UsageError("train-ball: --out: " + s.error());
  }
  if (shown >= 0) err << "\n";
  const int positives = set->Count(calibration::SampleLabel::kPositive), negatives = set->Count(calibration::SampleLabel::kNegative);
  if (args.Flag("--json")) {
    vision::Json j = vision::Json::MakeObject();
    j.Set("seconds", result.seconds);
    j.Set("positives", positives);
    j.Set("negatives", negatives);
    j.Set("train_positives", result.positives);
    j.Set("train_negatives", result.negatives);
    j.Set("test_positives", result.test_positives);
    j.Set("test_negatives", result.test_negatives);
    vision::Json stages = vision::Json::MakeArray();
    for (const calibration::StageReport& s : result.stages) {
      vision::Json st = vision::Json::MakeObject();
      st.Set("weak", s.weak);
      st.Set("positives", s.positives);
      st.Set("negatives", s.negatives);
      st.Set("hit_rate", s.hit_rate);
      st.Set("false_alarm_rate", s.false_alarm_rate);
      stages.Push(st);
    }
    j.Set("stages", stages);
    j.Set("test_tpr", result.test_tpr);
    j.Set("test_fpr", result.test_fpr);
    j.Set("test_tpr_cascade", result.test_tpr_cascade);
    j.Set("test_fpr_cascade", result.test_fpr_cascade);
    j.Set("cascade_negatives", result.cascade_negatives);
    j.Set("model", model_path);
    out << j.Dump() << "\n";
    return 0;
  }
  out << "train-ball: " << positives << " positives, " << negatives << " negatives (" << result.positives << " and " << result.negatives
      << " trained on, " << result.test_positives << " and " << result.test_negatives << " held out; the cascade trained on the "
      << result.cascade_negatives << " negatives that pass the colour check)\n";
  out << "stage  weak  positives  negatives  hit rate  false-alarm rate\n";
  for (size_t k = 0; k < result.stages.size(); ++k) {
    const calibration::StageReport& s = result.stages[k];
    char line[128];
    std::snprintf(line, sizeof line, "%5zu  %4d  %9d  %9d  %8.4f  %16.4f\n", k + 1, s.weak, s.positives, s.negatives, s.hit_rate, s.false_alarm_rate);
    out << line;
  }
  char line[160];
  std::snprintf(line, sizeof line,
                "held out: true-positive rate %.4f, false-positive rate %.4f (the cascade alone: %.4f, %.4f); %.2f s -> %s\n",
                result.test_tpr, result.test_fpr, result.test_tpr_cascade, result.test_fpr_cascade, result.seconds, model_path.c_str());
  out << line;
  return 0;
}

}  // namespace sv::app
