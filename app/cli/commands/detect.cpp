// detect: runs the vision pipeline over a recording and writes one JSON object per frame with
// every detection (docs/formats.md, "Detections").
#include <ostream>

#include "app/cli/cli_common.h"
#include "app/cli/commands.h"
#include "vision/detectors/ball_model.h"
#include "vision/pipeline/recording_runner.h"

namespace sv::app {

int RunDetect(const Argv& argv, std::ostream& out, std::ostream& err) {
  CliArgs args("detect",
               {{"--out", "FILE", "detections file to write (JSON lines); required"},
                {"--config", "FILE", "pipeline config (YAML); default: built-in defaults"},
                {"--ball-model", "FILE", "ball model (train-ball); default: resources/models/ball_cascade.yaml"},
                {"--quiet", "", "no summary line"}},
               "DIR");
  if (!args.ParseOrHelp(argv, out)) return 0;
  if (args.positionals().size() != 1) throw UsageError("detect: expected one recording folder (see --help)");
  const std::string out_path = args.Required("--out");
  const vision::PipelineConfig config = LoadPipelineConfigOrDefault(args);
  if (config.ball.enabled && !config.ball_model)
    if (auto m = vision::DefaultBallModel(); !m) err << "soccer-vision-cli: detect: warning: no ball detection: " << m.error() << "\n";
  auto run = vision::RunPipelineOnRecording(args.positionals()[0], config);
  if (!run) throw UsageError(run.error());
  for (const std::string& s : run->skipped) err << "soccer-vision-cli: detect: skipped " << s << "\n";
  if (vision::Status s = vision::WriteDetectionsFile(out_path, run->detections); !s) throw UsageError(s.error());
  if (!args.Flag("--quiet")) {
    double total = 0;
    for (const auto& d : run->detections) total += d.times.total_ms;
    const size_t n = run->detections.size();
    out << "detect: " << n << " frames, mean " << (n ? total / n : 0.0) << " ms per frame -> " << out_path << "\n";
  }
  return 0;
}

}  // namespace sv::app
