// score-real: runs the pipeline over a folder of real labelled frames from other teams (the
// Bit-Bots' YOEO frames, the MSL frames of ../shared/data/real) and scores it against their labels
// in image space: per feature labelled, found, detections, false and the false share; the field
// boundary's IoU with the segmentation masks and the field lines' precision and recall against
// their line pixels (Bit-Bots). Rules: docs/evaluation.md, "Real frames"; the scorer:
// vision/evaluation/real_scorer.h.
#include <cstdio>
#include <iomanip>
#include <ostream>
#include <sstream>

#include "app/cli/cli_common.h"
#include "app/cli/commands.h"
#include "vision/camera/camera_file.h"
#include "vision/core/json.h"
#include "vision/evaluation/real_scorer.h"

namespace sv::app {
namespace {

vision::Json ToJson(const vision::BoxScore& s) {
  vision::Json j = vision::Json::MakeObject();
  j.Set("labelled", s.labelled);
  j.Set("found", s.found);
  j.Set("detections", s.detections);
  j.Set("false", s.false_detections);
  j.Set("false_share", s.FalseShare());
  return j;
}

std::string Percent(double share) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f %%", 100.0 * share);
  return buf;
}

}  // namespace

int RunScoreReal(const Argv& argv, std::ostream& out, std::ostream&) {
  std::vector<CliArgs::Option> options = {
      {"--dataset", "NAME",
       "bitbots (images/, labels/, yoeo_segmentations/) or msl (*.jpg with .txt beside); required"},
      {"--config", "FILE",
       "pipeline config (YAML); default: built-in defaults (resources/configs/ has one per dataset)"},
      {"--ball-model", "FILE", "ball model (train-ball); default: resources/models/ball_cascade.yaml"},
      {"--line-tolerance-px", "PX", "field lines: distance to the line mask that still counts (default 3)"},
      {"--json", "", "print one JSON object"}};
  for (auto& o : FrameInputOptions()) options.push_back(o);
  CliArgs args("score-real", options, "DIR (the dataset folder)");
  if (!args.ParseOrHelp(argv, out)) return 0;
  if (args.positionals().size() != 1) throw UsageError("score-real: expected one dataset folder DIR (see --help)");
  const std::string dir = args.positionals()[0];
  auto dataset = vision::ParseRealDataset(args.Required("--dataset"));
  if (!dataset) throw UsageError("score-real: --dataset: " + dataset.error());
  vision::RealScoreOptions scoring;
  scoring.lines.tolerance_px = args.Number("--line-tolerance-px", 3.0, 0.01, 50.0);
  const double hfov = args.Number("--hfov-deg", 70.0, 1.0, 179.0) * M_PI / 180.0;
  const vision::PipelineConfig config = LoadPipelineConfigOrDefault(args);
  std::optional<vision::CameraModel> camera;
  if (const auto path = args.Value("--camera")) {
    auto file = vision::ReadCameraFile(*path);
    if (!file) throw UsageError("score-real: --camera: " + file.error());
    camera = file->camera;
  }
  auto run = vision::ScoreRealDataset(dir, *dataset, config, camera, hfov, scoring);
  if (!run) throw UsageError("score-real: " + run.error());
  const vision::RealScore& t = run->total;
  const vision::FieldBoundaryScore& fb = t.field_boundary;

  if (args.Flag("--json")) {
    vision::Json j = vision::Json::MakeObject();
    j.Set("dataset", vision::ToString(*dataset));
    j.Set("frames", t.frames);
    vision::Json b = vision::Json::MakeObject();
    b.Set("reported", fb.reported);
    b.Set("with_mask", fb.with_mask);
    b.Set("found", fb.found);
    b.Set("false", fb.false_detections);
    b.Set("mean_iou", fb.MeanIou());
    b.Set("objects", fb.objects);
    b.Set("objects_inside", fb.objects_inside);
    j.Set("field_boundary", b);
    j.Set("goal_posts", ToJson(t.goal_posts));
    j.Set("robots", ToJson(t.robots));
    j.Set("ball", ToJson(t.balls));
    j.Set("ball_candidates", ToJson(t.ball_candidates));
    vision::Json l = vision::Json::MakeObject();
    l.Set("frames", t.line_frames);
    l.Set("tolerance_px", scoring.lines.tolerance_px);
    l.Set("segments", t.lines.segments);
    l.Set("length_px", t.lines.length_px);
    l.Set("on_mask_length_px", t.lines.on_mask_length_px);
    l.Set("precision", t.lines.Precision());
    l.Set("skeleton_px", t.lines.skeleton_px);
    l.Set("covered_skeleton_px", t.lines.covered_skeleton_px);
    l.Set("recall", t.lines.Recall());
    j.Set("field_lines", l);
    out << j.Dump() << "\n";
    return 0;
  }

  out << "score-real: " << vision::ToString(*dataset) << ", " << t.frames << " frames in " << dir
      << " (no pose: the pipeline's image-space rules)\n\n";
  out << "Feature            Labelled     Found  Detections     False  False share\n";
  auto row = [&](const std::string& name, const std::string& labelled, const std::string& found, int64_t detections,
                 const std::string& false_n, const std::string& share) {
    out << std::left << std::setw(17) << name << std::right << std::setw(10) << labelled << std::setw(10) << found
        << std::setw(12) << detections << std::setw(10) << false_n << std::setw(13) << share << "\n";
  };
  auto box_row = [&](const std::string& name, const vision::BoxScore& s) {
    row(name, std::to_string(s.labelled), std::to_string(s.found), s.detections, std::to_string(s.false_detections),
        s.detections ? Percent(s.FalseShare()) : "-");
  };
  if (fb.with_mask > 0) {
    row("Field boundary", std::to_string(fb.with_mask), std::to_string(fb.found), fb.reported,
        std::to_string(fb.false_detections),
        fb.reported ? Percent(static_cast<double>(fb.false_detections) / static_cast<double>(fb.reported)) : "-");
  } else {
    row("Field boundary", "-", "-", fb.reported, "-", "-");
  }
  box_row("Goal posts", t.goal_posts);
  box_row("Robots", t.robots);
  box_row("Ball", t.balls);
  box_row("Ball candidates", t.ball_candidates);
  out << "\n";
  if (fb.with_mask > 0)
    out << "Field boundary: mean IoU " << std::fixed << std::setprecision(3) << fb.MeanIou()
        << " with the masks' field (found at IoU >= " << std::setprecision(2) << scoring.boundary_min_iou
        << ", false below " << scoring.boundary_false_iou << ")\n";
  else
    out << "Field boundary: no segmentation masks; reported in " << fb.reported << " of " << fb.frames << " frames\n";
  out << "On-field objects (balls, robots) with their foot inside the boundary: " << fb.objects_inside << " / "
      << fb.objects << "\n";
  if (t.line_frames > 0) {
    out << "Field lines (" << t.line_frames << " frames with a line mask, within " << std::setprecision(1)
        << scoring.lines.tolerance_px << " px): " << t.lines.segments << " segments, " << std::setprecision(0)
        << t.lines.length_px << " px; precision "
        << (t.lines.length_px > 0 ? Percent(t.lines.Precision()) : std::string("-"))
        << " of their length on the mask, recall " << Percent(t.lines.Recall()) << " of " << t.lines.skeleton_px
        << " skeleton px\n";
  }
  return 0;
}

}  // namespace sv::app
