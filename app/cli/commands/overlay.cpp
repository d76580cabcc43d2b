// overlay: runs the pipeline over a recording and writes each frame with its detections drawn
// (vision/pipeline/overlay.h) as PNG, to look at what the pipeline sees.
#include <filesystem>
#include <ostream>

#include <opencv2/imgcodecs.hpp>

#include "app/cli/cli_common.h"
#include "app/cli/commands.h"
#include "vision/core/atomic_file.h"
#include "vision/io/recording.h"
#include "vision/pipeline/overlay.h"
#include "vision/pipeline/pipeline.h"

namespace sv::app {

int RunOverlay(const Argv& argv, std::ostream& out, std::ostream&) {
  CliArgs args("overlay",
               {{"--out", "DIR", "folder for the annotated PNGs (created); required"},
                {"--config", "FILE", "pipeline config (YAML); default: built-in defaults"},
                {"--first", "N", "first frame index (default 0)"},
                {"--count", "N", "number of frames (default: all)"}},
               "DIR");
  args.Parse(argv);
  if (args.help_requested()) { out << args.Usage(); return 0; }
  if (args.positionals().size() != 1) throw UsageError("overlay: expected one recording folder (see --help)");
  const std::filesystem::path out_dir = args.Required("--out");
  const int first = args.Integer("--first", 0, 0, 100000000);
  const int count = args.Integer("--count", 100000000, 1, 100000000);
  const vision::PipelineConfig config = LoadPipelineConfigOrDefault(args);
  auto source = vision::RecordingSource::Open(args.positionals()[0]);
  if (!source) throw UsageError(source.error());
  const vision::Camera camera((*source)->recording().camera);
  const vision::Pipeline pipeline(camera, config);
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) throw UsageError("overlay: " + out_dir.string() + ": cannot create: " + ec.message());
  vision::Frame frame;
  int written = 0;
  while (written < count) {
    const vision::ReadResult r = (*source)->Read(frame);
    if (r.status == vision::ReadStatus::kEnd) break;
    if (r.status != vision::ReadStatus::kFrame || frame.index < first) continue;
    const vision::Detections d = pipeline.Process(frame);
    cv::Mat image = frame.bgr.clone();
    vision::DrawDetections(image, d, vision::Projection(camera, frame.ego_from_camera));
    std::vector<uchar> png;
    cv::imencode(".png", image, png);
    const auto path = out_dir / (vision::FrameStem(frame.index) + ".png");
    if (vision::Status s = vision::WriteFileAtomically(path, std::string(png.begin(), png.end())); !s) throw UsageError(s.error());
    ++written;
  }
  out << "overlay: " << written << " frames -> " << out_dir.string() << "\n";
  return 0;
}

}  // namespace sv::app
