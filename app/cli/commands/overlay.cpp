// overlay: runs the pipeline over a recording (or a folder of foreign images or a video, which have no pose)
// and writes each frame with its detections drawn (vision/pipeline/overlay.h) as PNG, to look at
// what the pipeline sees.
#include <filesystem>
#include <ostream>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "app/cli/cli_common.h"
#include "app/cli/commands.h"
#include "app/cli/staged_folder.h"
#include "vision/core/atomic_file.h"
#include "vision/io/recording.h"
#include "vision/pipeline/overlay.h"
#include "vision/pipeline/pipeline.h"
#include "vision/pipeline/pipelines_by_size.h"
#include "vision/synth/ground_truth.h"

namespace sv::app {
namespace {

// The expected-observable truth of a rendered frame, thin and white, under the detections' colours.
void DrawTruth(cv::Mat& image, const vision::FrameTruth& t, const vision::Projection& proj) {
  const cv::Scalar white(255, 255, 255);
  auto p = [](const Eigen::Vector2d& v) { return cv::Point(cvRound(v.x()), cvRound(v.y())); };
  for (const auto& l : t.lines) {
    if (!l.observable) continue;
    std::vector<cv::Point> pts;
    for (int i = 0; i <= 20; ++i) {
      const Eigen::Vector2d g = l.a_m + (l.b_m - l.a_m) * (i / 20.0);
      if (const auto px = proj.EgoToPixel({g.x(), g.y(), 0.0})) pts.push_back(p(*px));
    }
    cv::polylines(image, pts, false, white, 1, cv::LINE_AA);
  }
  if (t.centre_circle && t.centre_circle->observable && t.centre_circle->center_in_image)
    cv::drawMarker(image, p(t.centre_circle->center_px), white, cv::MARKER_DIAMOND, 14, 1);
  for (const auto& g : t.goal_posts)
    if (g.observable) cv::circle(image, p(g.base_px), 7, white, 1, cv::LINE_AA);
  for (const auto& r : t.robots)
    if (r.observable)
      for (const auto& f : r.feet_px) cv::drawMarker(image, p(f), white, cv::MARKER_TILTED_CROSS, 10, 1);
  for (const auto& b : t.balls)
    if (b.observable) cv::circle(image, p(b.center_px), std::max(2, cvRound(b.radius_px)), white, 1, cv::LINE_AA);
}

}  // namespace

int RunOverlay(const Argv& argv, std::ostream& out, std::ostream& err) {
  std::vector<CliArgs::Option> options = {
      {"--out", "DIR", "folder for the annotated PNGs (created); required"},
      {"--config", "FILE", "pipeline config (YAML); default: built-in defaults"},
      {"--truth", "", "rendered recordings: also draw what is expected observable (white, thin)"},
      {"--first", "N", "first frame index (default 0)"},
      {"--count", "N", "number of frames (default: all)"}};
  for (auto& o : FrameInputOptions()) options.push_back(o);
  CliArgs args("overlay", options, "INPUT (a recording, a folder of images or a video)");
  if (!args.ParseOrHelp(argv, out)) return 0;
  if (args.positionals().size() != 1) throw UsageError("overlay: expected one recording, image folder or video (see --help)");
  const std::filesystem::path in_path = args.positionals()[0], out_dir = args.Required("--out");
  const int first = args.Integer("--first", 0, 0, 100000000);
  const int count = args.Integer("--count", 100000000, 1, 100000000);
  const vision::PipelineConfig config = LoadPipelineConfigOrDefault(args);

  std::vector<vision::FrameTruth> truth;
  if (args.Flag("--truth")) {
    auto t = vision::ReadGroundTruth(in_path.string());
    if (!t) throw UsageError("overlay: --truth: " + t.error());
    truth = std::move(t).value();
  }
  FrameInput in = OpenFrameInput(args, "overlay", in_path.string());
  // The PNGs appear in --out all together or, on a failure, not at all.
  StagedFolder staged(out_dir, "overlay");

  vision::PipelinesBySize pipelines(in.camera, config, in.stand_in_hfov_rad);
  vision::Frame frame;
  int written = 0;
  while (written < count) {
    const vision::ReadResult r = in.source->Read(frame);
    if (r.status == vision::ReadStatus::kEnd) break;
    if (!AcceptFrame(in, r, "overlay", err) || frame.index < first) continue;
    const vision::Pipeline& pipeline = PipelineForFrame(in, pipelines, frame, "overlay");
    const vision::Detections d = pipeline.Process(frame);
    cv::Mat image = frame.bgr.clone();
    vision::OverlayOptions o;
    o.horizon = frame.has_pose;
    const vision::Projection projection(pipeline.camera(), frame.ego_from_camera);
    if (frame.has_pose && frame.index >= 0 && static_cast<size_t>(frame.index) < truth.size())
      DrawTruth(image, truth[static_cast<size_t>(frame.index)], projection);
    vision::DrawDetections(image, d, projection, o);
    std::vector<uchar> png;
    cv::imencode(".png", image, png);
    const std::string stem = frame.has_pose ? vision::FrameStem(frame.index) : std::filesystem::path(frame.name).stem().string();
    const auto path = staged.path() / (stem + ".png");
    if (vision::Status s = vision::WriteFileAtomically(path, std::string(png.begin(), png.end())); !s)
      throw UsageError("overlay: --out: " + staged.InTermsOfTarget(s.error()));
    ++written;
  }
  staged.Commit();
  out << "overlay: " << written << " frames -> " << out_dir.string() << "\n";
  return 0;
}

}  // namespace sv::app
