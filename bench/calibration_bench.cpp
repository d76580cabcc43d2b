// Kinematic calibration: the paper's hill-climbing against Ceres Levenberg-Marquardt on the same
// objective (20 synthetic clicks, 1 px noise, 5 head poses; calibration/synthetic_samples.h). Run
//   build/bench/sv_benchmarks --benchmark_filter=Kinematic --benchmark_repetitions=9
//       --benchmark_report_aggregates_only=true
// and compare the medians (same process, same machine). The counters give the RMS each reached and
// the solve's own time (solve_us: what KinematicCalibration::seconds reports, without the sample
// screening and, for Ceres, the covariance).
#include <benchmark/benchmark.h>

#include "calibration/kinematic_calibration.h"
#include "calibration/synthetic_samples.h"
#include "vision/camera/camera.h"

namespace {

using namespace sv;

const std::vector<calibration::KinematicSample>& Samples() {
  static const std::vector<calibration::KinematicSample> samples = [] {
    const vision::RobotDescription robot;
    return calibration::ToKinematicSamples(calibration::MakeSyntheticSamples(vision::DefaultWideAngleCamera(), robot,
                                                                             calibration::SyntheticSampleOptions{}),
                                           robot);
  }();
  return samples;
}

void Run(benchmark::State& state, calibration::KinematicMethod method, bool covariance) {
  const vision::CameraModel camera = vision::DefaultWideAngleCamera();
  calibration::KinematicOptions options;
  options.method = method;
  options.compute_covariance = covariance;
  double rms = 0.0, solve_s = 0.0;
  int evaluations = 0;
  for (auto _ : state) {
    auto r = calibration::CalibrateKinematics(camera, Samples(), options);
    if (!r.ok()) {
      state.SkipWithError(r.error().c_str());
      break;
    }
    rms = r->rms_after_px;
    solve_s += r->seconds;
    evaluations = r->evaluations;
    benchmark::DoNotOptimize(r->offset);
  }
  state.counters["rms_px"] = rms;
  state.counters["evaluations"] = evaluations;
  // The solve alone (KinematicCalibration::seconds: without sample screening and covariance), us.
  state.counters["solve_us"] = benchmark::Counter(1e6 * solve_s, benchmark::Counter::kAvgIterations);
}

void BM_KinematicHillClimbing(benchmark::State& state) {
  Run(state, calibration::KinematicMethod::kHillClimbing, false);
}
BENCHMARK(BM_KinematicHillClimbing)->Unit(benchmark::kMicrosecond);

void BM_KinematicCeres(benchmark::State& state) { Run(state, calibration::KinematicMethod::kCeres, true); }
BENCHMARK(BM_KinematicCeres)->Unit(benchmark::kMicrosecond);

void BM_KinematicCeresNoCovariance(benchmark::State& state) { Run(state, calibration::KinematicMethod::kCeres, false); }
BENCHMARK(BM_KinematicCeresNoCovariance)->Unit(benchmark::kMicrosecond);

}  // namespace
