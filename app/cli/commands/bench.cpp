// bench: the pipeline's cost per stage over a recording, a folder of images or a video,
// single-threaded, after one warm-up pass, against a floor: cv::cvtColor to HSV + cv::Canny on V + cv::HoughLinesP with the pipeline's own
// line parameters, on the same frames.
#include <chrono>
#include <iomanip>
#include <ostream>

#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>

#include "app/cli/cli_common.h"
#include "app/cli/commands.h"
#include "vision/core/json.h"
#include "vision/pipeline/pipeline.h"

namespace sv::app {
namespace {

using Clock = std::chrono::steady_clock;

struct Stat {
  double median = 0, min = 0, max = 0;
};

Stat Summarise(const std::vector<double>& v) {
  Stat s;
  if (v.empty()) return s;
  s.median = Median(v);
  s.min = *std::min_element(v.begin(), v.end());
  s.max = *std::max_element(v.begin(), v.end());
  return s;
}

vision::Json ToJson(const Stat& s) {
  vision::Json j = vision::Json::MakeObject();
  j.Set("median", s.median);
  j.Set("min", s.min);
  j.Set("max", s.max);
  return j;
}

// The floor: what any pipeline of the paper's kind pays at least, with the same parameters.
// (Not inlined, so that an instruction count per function, scripts/count_instructions.sh, finds it.)
[[gnu::noinline]] double FloorMs(const cv::Mat& bgr, const vision::FieldLineOptions& o) {
  const auto t0 = Clock::now();
  cv::Mat hsv;
  cv::cvtColor(bgr, hsv, cv::COLOR_BGR2HSV);
  cv::Mat v;
  cv::extractChannel(hsv, v, 2);
  cv::Mat edges;
  cv::Canny(v, edges, o.canny_low, o.canny_high, 3, true);
  std::vector<cv::Vec4i> segments;
  cv::HoughLinesP(edges, segments, o.hough_rho_px, o.hough_theta_deg * M_PI / 180.0, o.hough_threshold, o.hough_min_length_px,
                  o.hough_max_gap_px);
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

}  // namespace

int RunBench(const Argv& argv, std::ostream& out, std::ostream& err) {
  std::vector<CliArgs::Option> options = {
      {"--config", "FILE", "pipeline config (YAML); default: built-in defaults"},
      {"--ball-model", "FILE", "ball model (train-ball); default: resources/models/ball_cascade.yaml"},
      {"--frames", "N", "time N frames spread evenly over the input (default: all)"},
      {"--json", "", "print one JSON object"}};
  for (auto& o : FrameInputOptions()) options.push_back(o);
  CliArgs args("bench", options, "INPUT (a recording, a folder of images or a video)");
  if (!args.ParseOrHelp(argv, out)) return 0;
  if (args.positionals().size() != 1) throw UsageError("bench: expected one recording, image folder or video (see --help)");
  const int wanted = args.Integer("--frames", 0, 1, 1000000);
  const vision::PipelineConfig config = LoadPipelineConfigOrDefault(args);
  FrameInput in = OpenFrameInput(args, "bench", args.positionals()[0]);
  vision::PipelinesBySize pipelines(in.camera, config, in.stand_in_hfov_rad);
  cv::setNumThreads(1);  // the paper's budget is one core

  // All frames, or `wanted` of them spread evenly over the input (only those are decoded; a
  // source that cannot seek gives its first `wanted`).
  const std::optional<int64_t> known = in.source->FrameCount();
  const int64_t recorded = known.value_or(-1);
  const bool spread = wanted > 0 && recorded > wanted;
  std::vector<vision::Frame> frames;
  vision::Frame f;
  for (int64_t k = 0; wanted == 0 || static_cast<int64_t>(frames.size()) < wanted; ++k) {
    if (spread) {
      if (k >= wanted) break;
      in.source->Seek(k * recorded / wanted);
    }
    const vision::ReadResult r = in.source->Read(f);
    if (r.status == vision::ReadStatus::kEnd) break;
    if (!AcceptFrame(in, r, "bench", err)) continue;
    (void)PipelineForFrame(in, pipelines, f, "bench");  // checks the size, builds the pipeline outside the timing
    frames.push_back(f);
    frames.back().bgr = f.bgr.clone();
  }
  if (frames.empty()) throw UsageError("bench: " + in.input + ": no readable frames");

  for (const auto& frame : frames) (void)pipelines.For(frame.bgr.size()).Process(frame);  // warm-up pass
  std::vector<double> total, floor, hsv, fb, ball, lines, circle, posts, obstacles;
  for (const auto& frame : frames) {
    const vision::Detections d = pipelines.For(frame.bgr.size()).Process(frame);
    total.push_back(d.times.total_ms);
    hsv.push_back(d.times.hsv_ms);
    fb.push_back(d.times.field_boundary_ms);
    ball.push_back(d.times.ball_ms);
    lines.push_back(d.times.lines_ms);
    circle.push_back(d.times.circle_ms);
    posts.push_back(d.times.goal_posts_ms);
    obstacles.push_back(d.times.obstacles_ms);
    floor.push_back(FloorMs(frame.bgr, config.field_lines));
  }
  const Stat t = Summarise(total), fl = Summarise(floor);
  const std::vector<std::pair<const char*, Stat>> stages = {
      {"hsv", Summarise(hsv)},         {"field_boundary", Summarise(fb)}, {"ball", Summarise(ball)},
      {"field_lines", Summarise(lines)}, {"centre_circle", Summarise(circle)}, {"goal_posts", Summarise(posts)},
      {"obstacles", Summarise(obstacles)}};
  if (args.Flag("--json")) {
    vision::Json j = vision::Json::MakeObject();
    j.Set("frames", frames.size());
    j.Set("total_ms", ToJson(t));
    vision::Json floor_json = ToJson(fl);
    j.Set("floor_ms", floor_json);
    j.Set("total_over_floor", fl.median > 0 ? t.median / fl.median : 0.0);
    vision::Json st = vision::Json::MakeObject();
    for (const auto& [name, s] : stages) st.Set(name, ToJson(s));
    j.Set("stages", st);
    out << j.Dump() << "\n";
    return 0;
  }
  out << "bench: " << frames.size() << " frames, one thread, after one warm-up pass\n\n";
  out << "stage              median ms    min ms    max ms\n";
  auto row = [&](const std::string& name, const Stat& s) {
    out << std::left << std::setw(18) << name << std::right << std::fixed << std::setprecision(3) << std::setw(10) << s.median
        << std::setw(10) << s.min << std::setw(10) << s.max << "\n";
  };
  for (const auto& [name, s] : stages) row(name, s);
  row("total", t);
  row("floor", fl);
  out << "\ntotal / floor (medians): " << std::setprecision(2) << (fl.median > 0 ? t.median / fl.median : 0.0) << "\n";
  return 0;
}

}  // namespace sv::app
