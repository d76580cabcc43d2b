// detect: runs the vision pipeline over a recording and writes one JSON object per frame with
// every detection (docs/formats.md, "Detections").
#include <fstream>
#include <ostream>

#include "app/cli/cli_common.h"
#include "app/cli/commands.h"
#include "vision/core/atomic_file.h"
#include "vision/io/recording.h"
#include "vision/pipeline/pipeline.h"

namespace sv::app {

int RunDetect(const Argv& argv, std::ostream& out, std::ostream& err) {
  CliArgs args("detect",
               {{"--out", "FILE", "detections file to write (JSON lines); required"},
                {"--config", "FILE", "pipeline config (YAML); default: built-in defaults"},
                {"--quiet", "", "no summary line"}},
               "DIR");
  args.Parse(argv);
  if (args.help_requested()) { out << args.Usage(); return 0; }
  if (args.positionals().size() != 1) throw UsageError("detect: expected one recording folder (see --help)");
  const std::string out_path = args.Required("--out");
  const vision::PipelineConfig config = LoadPipelineConfigOrDefault(args);
  auto source = vision::RecordingSource::Open(args.positionals()[0]);
  if (!source) throw UsageError(source.error());
  const vision::Pipeline pipeline(vision::Camera((*source)->recording().camera), config);

  std::string lines;
  vision::Frame frame;
  int frames = 0, bad = 0;
  double total_ms = 0;
  while (true) {
    const vision::ReadResult r = (*source)->Read(frame);
    if (r.status == vision::ReadStatus::kEnd) break;
    if (r.status == vision::ReadStatus::kBadFrame) {
      err << "soccer-vision-cli: detect: skipping " << r.message << "\n";
      ++bad;
      continue;
    }
    if (r.status != vision::ReadStatus::kFrame) throw UsageError("detect: " + r.message);
    if (frame.bgr.size() != pipeline.camera().model().image_size())
      throw UsageError("detect: " + frame.name + ": " + std::to_string(frame.bgr.cols) + "x" + std::to_string(frame.bgr.rows) +
                       " does not match the recording's camera.yaml");
    const vision::Detections d = pipeline.Process(frame);
    total_ms += d.times.total_ms;
    lines += vision::ToJson(d).Dump() + "\n";
    ++frames;
  }
  if (vision::Status s = vision::WriteFileAtomically(out_path, lines); !s) throw UsageError(s.error());
  if (!args.Flag("--quiet"))
    out << "detect: " << frames << " frames" << (bad ? " (" + std::to_string(bad) + " unreadable, skipped)" : "")
        << ", mean " << (frames ? total_ms / frames : 0.0) << " ms per frame -> " << out_path << "\n";
  return 0;
}

}  // namespace sv::app
