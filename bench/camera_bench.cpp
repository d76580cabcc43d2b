// Per-point cost of the camera model's directions (exact and tabled) and of building the tables.
#include <random>

#include <benchmark/benchmark.h>

#include "vision/camera/camera.h"

namespace {

using sv::vision::Camera;
using sv::vision::DefaultWideAngleCamera;

std::vector<Eigen::Vector2d> RandomPixels(int n) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(0.0, 639.0), v(0.0, 479.0);
  std::vector<Eigen::Vector2d> out(static_cast<size_t>(n));
  for (auto& p : out) p = {u(rng), v(rng)};
  return out;
}

void BM_NewtonUndistort(benchmark::State& state) {
  const auto model = DefaultWideAngleCamera();
  const auto pts = RandomPixels(4096);
  size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(model.Undistort(pts[i++ & 4095]));
}
BENCHMARK(BM_NewtonUndistort);

void BM_LutUndistort(benchmark::State& state) {
  const Camera camera(DefaultWideAngleCamera());
  const auto pts = RandomPixels(4096);
  size_t i = 0;
  Eigen::Vector2d n;
  for (auto _ : state) {
    benchmark::DoNotOptimize(camera.undistortion_lut().Undistort(pts[i++ & 4095], n));
    benchmark::DoNotOptimize(n);
  }
}
BENCHMARK(BM_LutUndistort);

void BM_ExactDistort(benchmark::State& state) {
  const auto model = DefaultWideAngleCamera();
  Eigen::Vector2d n(0.8, -0.6);
  for (auto _ : state) {
    benchmark::DoNotOptimize(model.Distort(n));
    n.x() += 1e-9;
  }
}
BENCHMARK(BM_ExactDistort);

void BM_LutDistort(benchmark::State& state) {
  const Camera camera(DefaultWideAngleCamera());
  Eigen::Vector2d n(0.8, -0.6), p;
  for (auto _ : state) {
    benchmark::DoNotOptimize(camera.distortion_lut().Distort(n, p));
    benchmark::DoNotOptimize(p);
    n.x() += 1e-9;
  }
}
BENCHMARK(BM_LutDistort);

void BM_BuildTables(benchmark::State& state) {
  const auto model = DefaultWideAngleCamera();
  for (auto _ : state) benchmark::DoNotOptimize(Camera(model));
}
BENCHMARK(BM_BuildTables)->Unit(benchmark::kMillisecond);

}  // namespace
