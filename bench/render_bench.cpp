// Cost of rendering one 640x480 synthetic frame (vision/synth/renderer.h) on one core, per lighting
// condition, alone and with what `synth` adds per frame (ground truth, PNG encoding of the frame and
// the field mask). The scenes are the first 8 segments of seed 1, cycled. Run with
// --benchmark_repetitions=N and read the medians (the budget: <= 50 ms per frame).
#include <benchmark/benchmark.h>

#include <opencv2/imgcodecs.hpp>
#include <vector>

#include "vision/camera/camera.h"
#include "vision/geometry/projection.h"
#include "vision/synth/renderer.h"
#include "vision/synth/synth_sequence.h"
#include "vision/synth/truth_builder.h"

namespace {

using namespace sv::vision;

struct Fixture {
  Camera camera{DefaultWideAngleCamera()};
  Renderer renderer{camera, FieldDimensions{}};
  std::vector<SynthFrameSpec> frames;
  explicit Fixture(Lighting lighting) {
    SynthSequenceOptions o;
    o.frames = 80;
    o.seed = 1;
    o.lightings = {lighting};
    SynthSequence seq(o);
    for (int i = 0; i < 8; ++i) frames.push_back(seq.Frame(i * 10 + 3));
  }
};

Lighting LightingArg(const benchmark::State& state) { return kAllLightings[static_cast<size_t>(state.range(0))]; }

void BM_RenderFrame(benchmark::State& state) {
  Fixture f(LightingArg(state));
  size_t i = 0;
  for (auto _ : state) {
    const SynthFrameSpec& s = f.frames[i++ % f.frames.size()];
    RenderOutput out = f.renderer.Render(*s.scene, s.field_from_camera, s.illumination, s.own_body);
    benchmark::DoNotOptimize(out.bgr.data);
  }
  state.SetLabel(ToString(LightingArg(state)));
}
BENCHMARK(BM_RenderFrame)->DenseRange(0, 3)->Unit(benchmark::kMillisecond);

// What `synth` spends per frame: render, ground truth, PNG-encode frame and mask (compression 1).
void BM_RenderFrameTruthAndPng(benchmark::State& state) {
  Fixture f(LightingArg(state));
  size_t i = 0;
  std::vector<uchar> png, mask_png;
  for (auto _ : state) {
    const SynthFrameSpec& s = f.frames[i++ % f.frames.size()];
    RenderOutput out = f.renderer.Render(*s.scene, s.field_from_camera, s.illumination, s.own_body);
    const Projection projection(f.camera, s.ego_from_camera);
    FrameTruth truth = BuildFrameTruth(*s.scene, projection, s.robot_pose, out);
    cv::imencode(".png", out.bgr, png, {cv::IMWRITE_PNG_COMPRESSION, 1});
    cv::imencode(".png", out.field_mask, mask_png, {cv::IMWRITE_PNG_COMPRESSION, 1});
    benchmark::DoNotOptimize(truth.balls.data());
    benchmark::DoNotOptimize(png.data());
  }
  state.SetLabel(ToString(LightingArg(state)));
}
BENCHMARK(BM_RenderFrameTruthAndPng)->DenseRange(0, 3)->Unit(benchmark::kMillisecond);

// The ground truth alone (id-buffer lookups and projections), on pre-rendered frames.
void BM_GroundTruth(benchmark::State& state) {
  Fixture f(Lighting::kNormal);
  std::vector<RenderOutput> renders;
  for (const SynthFrameSpec& s : f.frames)
    renders.push_back(f.renderer.Render(*s.scene, s.field_from_camera, s.illumination, s.own_body));
  size_t i = 0;
  for (auto _ : state) {
    const size_t k = i++ % f.frames.size();
    const SynthFrameSpec& s = f.frames[k];
    FrameTruth truth = BuildFrameTruth(*s.scene, Projection(f.camera, s.ego_from_camera), s.robot_pose, renders[k]);
    benchmark::DoNotOptimize(truth.lines.data());
  }
}
BENCHMARK(BM_GroundTruth)->Unit(benchmark::kMillisecond);

void BM_RendererSetup(benchmark::State& state) {
  const Camera camera(DefaultWideAngleCamera());
  for (auto _ : state) benchmark::DoNotOptimize(Renderer(camera, FieldDimensions{}));
}
BENCHMARK(BM_RendererSetup)->Unit(benchmark::kMillisecond);

}  // namespace
