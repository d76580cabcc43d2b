// The pipeline's cost per stage (and the floor: cvtColor + Canny on V + HoughLinesP) on rendered
// frames of all four lightings. The frames are rendered once per process into a temporary folder.
#include <filesystem>
#include <random>

#include <benchmark/benchmark.h>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>

#include "vision/core/frame_heap.h"
#include "vision/detectors/probabilistic_hough.h"
#include "vision/io/recording.h"
#include "vision/percepts/frame_context.h"
#include "vision/pipeline/pipeline.h"
#include "vision/synth/synth_recording.h"

namespace {

using namespace sv::vision;

struct Data {
  std::vector<Frame> frames;
  std::unique_ptr<Camera> camera;
  PipelineConfig config;
};

const Data& Frames() {
  static const Data data = [] {
    cv::setNumThreads(1);
    KeepFrameBuffersInHeap();  // as the CLI and the GUI do
    Data d;
    const auto dir = std::filesystem::temp_directory_path() / ("sv-pipeline-bench-" + std::to_string(std::random_device{}()));
    SynthOptions o;
    o.out = dir;
    o.frames = 24;
    o.seed = 7;
    if (!WriteSynthRecording(o).ok()) std::abort();
    auto src = RecordingSource::Open(dir).value();
    d.camera = std::make_unique<Camera>(src->recording().camera);
    Frame f;
    while (src->Read(f).status == ReadStatus::kFrame) d.frames.push_back(f);
    std::filesystem::remove_all(dir);
    return d;
  }();
  return data;
}

// A context prepared up to (not including) the stage under test.
struct Prepared {
  std::unique_ptr<Projection> projection;
  std::unique_ptr<FrameContext> ctx;
};

Prepared Prepare(const Frame& f, const Data& d, bool with_field) {
  Prepared p;
  p.projection = std::make_unique<Projection>(*d.camera, f.ego_from_camera);
  p.ctx = std::make_unique<FrameContext>(f, *p.projection);
  FrameContext& c = *p.ctx;
  PrepareColours(c, d.config);
  if (with_field) PrepareField(c, d.config);
  return p;
}

void BM_Pipeline(benchmark::State& state) {
  const Data& d = Frames();
  const Pipeline pipeline(*d.camera, d.config);
  size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(pipeline.Process(d.frames[i++ % d.frames.size()]));
}
BENCHMARK(BM_Pipeline)->Unit(benchmark::kMillisecond);

void BM_Floor(benchmark::State& state) {
  const Data& d = Frames();
  const FieldLineOptions& o = d.config.field_lines;
  size_t i = 0;
  for (auto _ : state) {
    cv::Mat hsv, v, edges;
    cv::cvtColor(d.frames[i++ % d.frames.size()].bgr, hsv, cv::COLOR_BGR2HSV);
    cv::extractChannel(hsv, v, 2);
    cv::Canny(v, edges, o.canny_low, o.canny_high, 3, true);
    std::vector<cv::Vec4i> segments;
    cv::HoughLinesP(edges, segments, o.hough_rho_px, o.hough_theta_deg * M_PI / 180.0, o.hough_threshold, o.hough_min_length_px,
                    o.hough_max_gap_px);
    benchmark::DoNotOptimize(segments);
  }
}
BENCHMARK(BM_Floor)->Unit(benchmark::kMillisecond);

// The Hough transform alone on the floor's edges: OpenCV's, and ours (the same segments).
const std::vector<cv::Mat>& FloorEdges() {
  static const std::vector<cv::Mat> edges = [] {
    const Data& d = Frames();
    std::vector<cv::Mat> out;
    for (const Frame& f : d.frames) {
      cv::Mat hsv, v, e;
      cv::cvtColor(f.bgr, hsv, cv::COLOR_BGR2HSV);
      cv::extractChannel(hsv, v, 2);
      cv::Canny(v, e, d.config.field_lines.canny_low, d.config.field_lines.canny_high, 3, true);
      out.push_back(e);
    }
    return out;
  }();
  return edges;
}

template <bool kOurs>
void BM_Hough(benchmark::State& state) {
  const FieldLineOptions& o = Frames().config.field_lines;
  const std::vector<cv::Mat>& edges = FloorEdges();
  size_t i = 0;
  for (auto _ : state) {
    std::vector<cv::Vec4i> segments;
    const cv::Mat& e = edges[i++ % edges.size()];
    if (kOurs) {
      ProbabilisticHough(e, segments, o.hough_rho_px, o.hough_theta_deg * M_PI / 180.0, o.hough_threshold, o.hough_min_length_px,
                         o.hough_max_gap_px);
    } else {
      cv::HoughLinesP(e, segments, o.hough_rho_px, o.hough_theta_deg * M_PI / 180.0, o.hough_threshold, o.hough_min_length_px,
                      o.hough_max_gap_px);
    }
    benchmark::DoNotOptimize(segments);
  }
}
BENCHMARK(BM_Hough<false>)->Name("BM_HoughOpenCv")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Hough<true>)->Name("BM_HoughOurs")->Unit(benchmark::kMillisecond);

// The three colour classes' masks from one frame's HSV: cv::inRange on the 3-channel image, and
// the planar InRange the pipeline uses (the same masks).
template <bool kPlanar>
void BM_ColourMasks(benchmark::State& state) {
  const Data& d = Frames();
  std::vector<std::pair<cv::Mat, std::array<cv::Mat, 3>>> hsv(d.frames.size());
  for (size_t k = 0; k < d.frames.size(); ++k) {
    cv::cvtColor(d.frames[k].bgr, hsv[k].first, cv::COLOR_BGR2HSV);
    cv::split(hsv[k].first, hsv[k].second.data());
  }
  cv::Mat masks[3];
  size_t i = 0;
  for (auto _ : state) {
    const auto& h = hsv[i++ % hsv.size()];
    const HsvRange* ranges[3] = {&d.config.green, &d.config.white, &d.config.black};
    for (int c = 0; c < 3; ++c) {
      if (kPlanar) InRange(h.second, *ranges[c], masks[c]);
      else InRange(h.first, *ranges[c], masks[c]);
    }
    benchmark::DoNotOptimize(masks[2].data);
  }
}
BENCHMARK(BM_ColourMasks<false>)->Name("BM_ColourMasksCvInRange")->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ColourMasks<true>)->Name("BM_ColourMasksPlanar")->Unit(benchmark::kMicrosecond);

void BM_HsvAndMasks(benchmark::State& state) {
  const Data& d = Frames();
  size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(Prepare(d.frames[i++ % d.frames.size()], d, false));
}
BENCHMARK(BM_HsvAndMasks)->Unit(benchmark::kMillisecond);

// Runs `stage` on contexts prepared outside the timed region.
template <typename F>
void StageBenchmark(benchmark::State& state, bool with_field, F&& stage) {
  const Data& d = Frames();
  std::vector<Prepared> prepared;
  for (const Frame& f : d.frames) prepared.push_back(Prepare(f, d, with_field));
  size_t i = 0;
  for (auto _ : state) stage(*prepared[i++ % prepared.size()].ctx, d.config);
}

void BM_FieldBoundary(benchmark::State& state) {
  StageBenchmark(state, false, [](const FrameContext& c, const PipelineConfig& cfg) {
    benchmark::DoNotOptimize(DetectFieldBoundary(c, cfg.field_boundary));
  });
}
BENCHMARK(BM_FieldBoundary)->Unit(benchmark::kMillisecond);

void BM_FieldLines(benchmark::State& state) {
  StageBenchmark(state, true, [](const FrameContext& c, const PipelineConfig& cfg) {
    benchmark::DoNotOptimize(DetectFieldLines(c, cfg.field_lines));
  });
}
BENCHMARK(BM_FieldLines)->Unit(benchmark::kMillisecond);

void BM_CentreCircle(benchmark::State& state) {
  // The circle stage on the line detector's result for these frames (the pipeline's
  // DetectCentreCircle: Algorithm 1 over short and unmerged segments, candidates checked in the image).
  const Data& d = Frames();
  std::vector<Prepared> prepared;
  std::vector<FieldLineResult> lines;
  for (const Frame& f : d.frames) {
    prepared.push_back(Prepare(f, d, true));
    lines.push_back(DetectFieldLines(*prepared.back().ctx, d.config.field_lines));
  }
  size_t i = 0;
  for (auto _ : state) {
    const size_t k = i++ % lines.size();
    benchmark::DoNotOptimize(DetectCentreCircle(*prepared[k].ctx, lines[k], d.config));
  }
}
BENCHMARK(BM_CentreCircle)->Unit(benchmark::kMicrosecond);

void BM_GoalPosts(benchmark::State& state) {
  StageBenchmark(state, true, [](const FrameContext& c, const PipelineConfig& cfg) {
    benchmark::DoNotOptimize(DetectGoalPosts(c, cfg.goal_posts));
  });
}
BENCHMARK(BM_GoalPosts)->Unit(benchmark::kMillisecond);

void BM_Obstacles(benchmark::State& state) {
  StageBenchmark(state, true, [](const FrameContext& c, const PipelineConfig& cfg) {
    benchmark::DoNotOptimize(DetectObstacles(c, cfg.obstacles));
  });
}
BENCHMARK(BM_Obstacles)->Unit(benchmark::kMillisecond);

}  // namespace
