// detect: runs the vision pipeline over a recording, a folder of images or a video and writes one
// JSON object per frame with every detection (docs/formats.md, "Detections"). Image folders and
// videos have no pose: the pipeline runs its image-space rules, and each line names its image.
#include <ostream>

#include "app/cli/cli_common.h"
#include "app/cli/commands.h"
#include "vision/detectors/ball_model.h"
#include "vision/pipeline/recording_runner.h"

namespace sv::app {

int RunDetect(const Argv& argv, std::ostream& out, std::ostream& err) {
  std::vector<CliArgs::Option> options = {
      {"--out", "FILE", "detections file to write (JSON lines); required"},
      {"--config", "FILE", "pipeline config (YAML); default: built-in defaults"},
      {"--ball-model", "FILE", "ball model (train-ball); default: resources/models/ball_cascade.yaml"},
      {"--quiet", "", "no summary line"}};
  for (auto& o : FrameInputOptions()) options.push_back(o);
  CliArgs args("detect", options, "INPUT (a recording, a folder of images or a video)");
  if (!args.ParseOrHelp(argv, out)) return 0;
  if (args.positionals().size() != 1) throw UsageError("detect: expected one recording, image folder or video (see --help)");
  const std::string out_path = args.Required("--out");
  const vision::PipelineConfig config = LoadPipelineConfigOrDefault(args);
  FrameInput in = OpenFrameInput(args, "detect", args.positionals()[0]);
  if (config.ball.enabled && !config.ball_model)
    if (auto m = vision::DefaultBallModel(); !m) err << "soccer-vision-cli: detect: warning: no ball detection: " << m.error() << "\n";

  vision::PipelinesBySize pipelines(in.camera, config, in.stand_in_hfov_rad);
  std::vector<vision::Detections> detections;
  vision::Frame frame;
  while (true) {
    const vision::ReadResult r = in.source->Read(frame);
    if (r.status == vision::ReadStatus::kEnd) break;
    if (!AcceptFrame(in, r, "detect", err)) continue;
    detections.push_back(PipelineForFrame(in, pipelines, frame, "detect").Process(frame));
  }
  if (vision::Status s = vision::WriteDetectionsFile(out_path, detections); !s) throw UsageError("detect: --out: " + s.error());
  if (!args.Flag("--quiet")) {
    double total = 0;
    for (const auto& d : detections) total += d.times.total_ms;
    const size_t n = detections.size();
    out << "detect: " << n << " frames (" << vision::ToString(in.kind) << (in.kind == vision::InputKind::kRecording ? "" : ", no pose")
        << "), mean " << (n ? total / n : 0.0) << " ms per frame -> " << out_path << "\n";
  }
  return 0;
}

}  // namespace sv::app
