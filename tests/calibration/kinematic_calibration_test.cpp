// Kinematic calibration against synthetic clicks with a known torso-camera offset
// (calibration/synthetic_samples.h): both solvers must find it, Ceres' Huber loss must shrug off
// a mis-click, and bad samples must be named and skipped.
#include "calibration/kinematic_calibration.h"

#include <gtest/gtest.h>

#include <cmath>

#include "calibration/kinematic_residual.h"
#include "calibration/synthetic_samples.h"
#include "vision/camera/camera.h"

namespace sv::calibration {
namespace {

constexpr double kDeg = M_PI / 180.0;

std::vector<KinematicSample> Samples(const SyntheticSampleOptions& o) {
  const vision::RobotDescription robot;
  return ToKinematicSamples(MakeSyntheticSamples(vision::DefaultWideAngleCamera(), robot, o), robot);
}

struct Errors {
  double translation_m, rotation_deg;
};

Errors ErrorsOf(const KinematicCalibration& r, const vision::KinematicOffset& truth) {
  return {(r.offset.translation_m - truth.translation_m).norm(),
          (r.offset.rotation_rad - truth.rotation_rad).cwiseAbs().maxCoeff() / kDeg};
}

void Print(const char* what, const KinematicCalibration& r, const Errors& e) {
  std::printf(
      "[%s] %s: translation error %.2f mm, rotation error %.3f deg (max axis), rms %.3f -> %.3f px, %d iterations, "
      "%d evaluations, %.2f ms, %s\n",
      what, ToString(r.method), 1e3 * e.translation_m, e.rotation_deg, r.rms_before_px, r.rms_after_px, r.iterations,
      r.evaluations, 1e3 * r.seconds, ToString(r.termination));
}

TEST(KinematicCalibrationTest, BothSolversRecoverTheOffset) {
  const SyntheticSampleOptions o;  // 20 samples, 5 head poses, 1 px noise, (2, -1.5, 3) cm, (1.5, -2, 2.5) deg
  const auto samples = Samples(o);
  ASSERT_EQ(samples.size(), 20u);
  const vision::CameraModel camera = vision::DefaultWideAngleCamera();
  double rms[2];
  Eigen::Matrix<double, 6, 1> std_devs[2];
  for (const KinematicMethod method : {KinematicMethod::kHillClimbing, KinematicMethod::kCeres}) {
    KinematicOptions options;
    options.method = method;
    auto r = CalibrateKinematics(camera, samples, options);
    ASSERT_TRUE(r.ok()) << r.error();
    const Errors e = ErrorsOf(*r, o.true_offset);
    Print("1 px noise", *r, e);
    EXPECT_LT(e.translation_m, 0.01);
    EXPECT_LT(e.rotation_deg, 0.3);
    EXPECT_EQ(r->termination, SolverTermination::kConverged) << r->solver_message;
    EXPECT_GT(r->rms_before_px, 10.0);
    EXPECT_LT(r->rms_after_px, 2.0);  // 1 px per coordinate: |r| ~ 1.4 px
    EXPECT_EQ(r->used_count(), 20);
    ASSERT_EQ(r->residuals_px.size(), 20u);
    EXPECT_EQ(r->samples[3].name, "sample 3");
    rms[method == KinematicMethod::kCeres] = r->rms_after_px;
    // Both solvers get standard deviations from the covariance at their result.
    ASSERT_TRUE(r->std_dev.has_value()) << ToString(method);
    std_devs[method == KinematicMethod::kCeres] = *r->std_dev;
    for (int i = 0; i < 6; ++i) EXPECT_GT((*r->std_dev)[i], 0.0);
    // the true offset within 4 standard deviations of the estimate on every axis
    const Eigen::Matrix<double, 6, 1> err =
        (Eigen::Matrix<double, 6, 1>() << r->offset.translation_m - o.true_offset.translation_m,
         r->offset.rotation_rad - o.true_offset.rotation_rad)
            .finished();
    for (int i = 0; i < 6; ++i) EXPECT_LT(std::abs(err[i]), 4.0 * (*r->std_dev)[i]) << "parameter " << i;
    EXPECT_FALSE(r->focal_scale_std_dev.has_value());
    EXPECT_EQ(r->focal_scale, 1.0);
  }
  // One objective: Ceres reaches the hill-climber's RMS (or better), and at (nearly) the same
  // point the curvature, so the standard deviations, agree.
  EXPECT_LE(rms[1], rms[0] * 1.001);
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(std_devs[0][i], std_devs[1][i], 0.05 * std_devs[1][i]) << "parameter " << i;
}

TEST(KinematicCalibrationTest, HuberLossShrugsOffAMisClick) {
  SyntheticSampleOptions o;
  o.outliers = 1;
  o.outlier_px = 120.0;
  const auto samples = Samples(o);
  const vision::CameraModel camera = vision::DefaultWideAngleCamera();
  KinematicOptions options;
  auto r = CalibrateKinematics(camera, samples, options);
  ASSERT_TRUE(r.ok()) << r.error();
  const Errors e = ErrorsOf(*r, o.true_offset);
  Print("mis-click, Huber", *r, e);
  EXPECT_LT(e.translation_m, 0.01);
  EXPECT_LT(e.rotation_deg, 0.3);
  // the mis-click stands out in the per-sample residuals
  EXPECT_EQ(r->samples[0].name, "sample 0 (mis-click)");
  EXPECT_GT(r->samples[0].after_px, 60.0);
  for (size_t i = 1; i < r->samples.size(); ++i) EXPECT_LT(r->samples[i].after_px, 6.0) << r->samples[i].name;

  // The same with plain least squares is dragged away (why the loss is there).
  options.loss = RobustLoss::kSquared;
  auto plain = CalibrateKinematics(camera, samples, options);
  ASSERT_TRUE(plain.ok());
  const Errors p = ErrorsOf(*plain, o.true_offset);
  Print("mis-click, squared", *plain, p);
  EXPECT_GT(p.translation_m + p.rotation_deg / 100.0, e.translation_m + e.rotation_deg / 100.0);

  // The hill-climber minimises the same robust objective, so it is not dragged either.
  options.loss = RobustLoss::kHuber;
  options.method = KinematicMethod::kHillClimbing;
  auto hill = CalibrateKinematics(camera, samples, options);
  ASSERT_TRUE(hill.ok());
  const Errors h = ErrorsOf(*hill, o.true_offset);
  Print("mis-click, Huber", *hill, h);
  EXPECT_LT(h.translation_m, 0.01);
  EXPECT_LT(h.rotation_deg, 0.3);
}

TEST(KinematicCalibrationTest, ExactSamplesGiveTheExactOffset) {
  SyntheticSampleOptions o;
  o.pixel_noise_px = 0.0;
  const auto samples = Samples(o);
  KinematicOptions options;
  options.loss = RobustLoss::kSquared;
  auto r = CalibrateKinematics(vision::DefaultWideAngleCamera(), samples, options);
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_LT((r->offset.translation_m - o.true_offset.translation_m).norm(), 1e-6);
  EXPECT_LT((r->offset.rotation_rad - o.true_offset.rotation_rad).norm(), 1e-6);
  EXPECT_LT(r->rms_after_px, 1e-6);
}

TEST(KinematicCalibrationTest, BadSamplesAreNamedAndSkipped) {
  auto samples = Samples(SyntheticSampleOptions{});
  const vision::CameraModel camera = vision::DefaultWideAngleCamera();
  samples[2].pixel = {700.0, 100.0};       // outside the 640x480 image
  samples[5].ground_in_ego = {-3.0, 0.0};  // behind the robot, so behind the camera
  samples[7].pixel.x() = std::nan("");
  auto r = CalibrateKinematics(camera, samples, KinematicOptions{});
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r->used_count(), 17);
  EXPECT_FALSE(r->samples[2].used);
  EXPECT_NE(r->samples[2].why_skipped.find("pixel (700.0, 100.0) outside the 640x480 image"), std::string::npos)
      << r->samples[2].why_skipped;
  EXPECT_FALSE(r->samples[5].used);
  EXPECT_NE(r->samples[5].why_skipped.find("behind the camera"), std::string::npos) << r->samples[5].why_skipped;
  EXPECT_FALSE(r->samples[7].used);
  EXPECT_EQ(r->residuals_px.size(), 17u);
  EXPECT_LT(ErrorsOf(*r, SyntheticSampleOptions::DefaultTrueOffset()).translation_m, 0.01);
}

TEST(KinematicCalibrationTest, FewerThanFourUsableSamplesIsAnErrorNamingTheSkippedOnes) {
  auto samples = Samples(SyntheticSampleOptions{});
  samples.resize(5);
  samples[1].pixel = {-50.0, 10.0};
  samples[4].ground_in_ego = {-2.0, 1.0};
  auto r = CalibrateKinematics(vision::DefaultWideAngleCamera(), samples, KinematicOptions{});
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().find("at least 4 usable samples, got 3 of 5"), std::string::npos) << r.error();
  EXPECT_NE(r.error().find("sample 1: pixel (-50.0, 10.0) outside"), std::string::npos) << r.error();
  EXPECT_NE(r.error().find("sample 4: field point"), std::string::npos) << r.error();
}

TEST(KinematicCalibrationTest, ProgressAndCancel) {
  const auto samples = Samples(SyntheticSampleOptions{});
  const vision::CameraModel camera = vision::DefaultWideAngleCamera();
  for (const KinematicMethod method : {KinematicMethod::kHillClimbing, KinematicMethod::kCeres}) {
    KinematicOptions options;
    options.method = method;
    std::vector<double> progress;
    JobCallbacks callbacks;
    callbacks.progress = [&](double f, const std::string&) { progress.push_back(f); };
    ASSERT_TRUE(CalibrateKinematics(camera, samples, options, callbacks).ok());
    ASSERT_GE(progress.size(), 2u);
    EXPECT_EQ(progress.front(), 0.0);
    EXPECT_EQ(progress.back(), 1.0);
    for (double f : progress) EXPECT_TRUE(f >= 0.0 && f <= 1.0);

    int polls = 0;
    JobCallbacks cancel;
    cancel.cancel = [&] { return ++polls > 3; };
    auto r = CalibrateKinematics(camera, samples, options, cancel);
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(r->termination, SolverTermination::kCancelled) << ToString(method);
    EXPECT_LE(r->iterations, 4);
  }
}

TEST(KinematicCalibrationTest, TheResidualIsThePapersProjection) {
  // The functor agrees with the kinematic chain and the camera model it stands for.
  const vision::CameraModel camera = vision::DefaultWideAngleCamera();
  const vision::RobotDescription robot;
  vision::KinematicState state;
  state.head_yaw_rad = 0.3;
  state.head_pitch_rad = 0.5;
  state.torso_pitch_rad = 0.02;
  const vision::KinematicOffset offset = SyntheticSampleOptions::DefaultTrueOffset();
  KinematicSample s;
  s.ego_from_torso = vision::EgoFromTorso(state.torso_roll_rad, state.torso_pitch_rad, state.torso_height_m);
  s.torso_from_camera = vision::TorsoFromCamera(robot, state.head_yaw_rad, state.head_pitch_rad);
  s.ground_in_ego = {1.5, 0.4};
  const Eigen::Isometry3d ego_from_camera = vision::EgoFromCamera(robot, state, offset);
  const auto pixel = camera.Project(ego_from_camera.inverse() * Eigen::Vector3d(1.5, 0.4, 0.0));
  ASSERT_TRUE(pixel.has_value());
  s.pixel = *pixel + Eigen::Vector2d(3.0, -4.0);
  const KinematicResidual residual(camera, s);
  Eigen::Vector2d e;
  ASSERT_TRUE(residual.Evaluate(offset, e));
  EXPECT_NEAR(e.x(), -3.0, 1e-9);
  EXPECT_NEAR(e.y(), 4.0, 1e-9);
  s.ground_in_ego = {-1.0, 0.0};
  EXPECT_FALSE(KinematicResidual(camera, s).Evaluate(offset, e));
}

TEST(KinematicCalibrationTest, DegenerateSamplesGetNoStandardDeviationsAndPrintNothing) {
  auto samples = Samples(SyntheticSampleOptions{});
  samples.resize(6);
  for (KinematicSample& s : samples) s = samples[0];  // six clicks on one point: offsets not determined
  testing::internal::CaptureStderr();
  testing::internal::CaptureStdout();
  auto r = CalibrateKinematics(vision::DefaultWideAngleCamera(), samples, KinematicOptions{});
  const std::string printed = testing::internal::GetCapturedStdout() + testing::internal::GetCapturedStderr();
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_FALSE(r->std_dev.has_value());
  EXPECT_EQ(printed, "");  // Ceres' glog would report the rank-deficient covariance on stderr
}

TEST(KinematicCalibrationTest, HeldOffsetsKeepTheirInitialValueAndTheOthersAreStillFound) {
  // The truth with zero roll: holding roll at 0, the five others are found; roll stays 0 exactly.
  SyntheticSampleOptions o;
  o.true_offset.rotation_rad.x() = 0.0;
  const auto samples = Samples(o);
  for (const KinematicMethod method : {KinematicMethod::kHillClimbing, KinematicMethod::kCeres}) {
    KinematicOptions options;
    options.method = method;
    options.free[3] = false;
    auto r = CalibrateKinematics(vision::DefaultWideAngleCamera(), samples, options);
    ASSERT_TRUE(r.ok()) << r.error();
    EXPECT_EQ(r->offset.rotation_rad.x(), 0.0) << ToString(method);
    const Errors e = ErrorsOf(*r, o.true_offset);
    EXPECT_LT(e.translation_m, 0.01) << ToString(method);
    EXPECT_LT(e.rotation_deg, 0.3) << ToString(method);
    ASSERT_TRUE(r->std_dev.has_value());
    EXPECT_EQ((*r->std_dev)[3], 0.0) << "a held parameter has no spread";
    EXPECT_GT((*r->std_dev)[4], 0.0);
  }
  // A held parameter that is wrong is not made up for by the others: the fit stays worse.
  KinematicOptions wrong;
  wrong.free = {true, true, true, true, true, false};  // yaw held at 0, truth 2.5 deg
  SyntheticSampleOptions with_yaw;
  auto held = CalibrateKinematics(vision::DefaultWideAngleCamera(), Samples(with_yaw), wrong);
  auto all = CalibrateKinematics(vision::DefaultWideAngleCamera(), Samples(with_yaw), KinematicOptions{});
  ASSERT_TRUE(held.ok() && all.ok());
  EXPECT_EQ(held->offset.rotation_rad.z(), 0.0);
  EXPECT_GT(held->rms_after_px, 2.0 * all->rms_after_px);
}

TEST(KinematicCalibrationTest, AFocalLengthScaleIsEstimatedWithTheOffsets) {
  // Clicks made through a lens 3 % longer than the camera file says: with the scale free, both
  // solvers find it and the offsets; without it, the offsets absorb what they can and the fit is worse.
  SyntheticSampleOptions o;
  o.pixel_noise_px = 0.3;
  o.count = 30;
  vision::CameraParameters p = vision::DefaultWideAngleCamera().parameters();
  p.fx *= 1.03;
  p.fy *= 1.03;
  const vision::CameraModel longer(p);
  const vision::RobotDescription robot;
  const auto samples = ToKinematicSamples(MakeSyntheticSamples(longer, robot, o), robot);
  for (const KinematicMethod method : {KinematicMethod::kHillClimbing, KinematicMethod::kCeres}) {
    KinematicOptions options;
    options.method = method;
    options.estimate_focal_scale = true;
    auto r = CalibrateKinematics(vision::DefaultWideAngleCamera(), samples, options);
    ASSERT_TRUE(r.ok()) << r.error();
    EXPECT_NEAR(r->focal_scale, 1.03, 0.003) << ToString(method);
    const Errors e = ErrorsOf(*r, o.true_offset);
    EXPECT_LT(e.translation_m, 0.01) << ToString(method);
    EXPECT_LT(e.rotation_deg, 0.3) << ToString(method);
    ASSERT_TRUE(r->focal_scale_std_dev.has_value());
    EXPECT_GT(*r->focal_scale_std_dev, 0.0);
    EXPECT_LT(std::abs(r->focal_scale - 1.03), 4.0 * *r->focal_scale_std_dev + 1e-4);
    KinematicOptions fixed = options;
    fixed.estimate_focal_scale = false;
    auto f = CalibrateKinematics(vision::DefaultWideAngleCamera(), samples, fixed);
    ASSERT_TRUE(f.ok());
    EXPECT_EQ(f->focal_scale, 1.0);
    EXPECT_GT(f->rms_after_px, 1.5 * r->rms_after_px) << ToString(method);
  }
}

TEST(KinematicCalibrationTest, TheRmsOfEveryIterationIsReported) {
  const auto samples = Samples(SyntheticSampleOptions{});
  for (const KinematicMethod method : {KinematicMethod::kHillClimbing, KinematicMethod::kCeres}) {
    KinematicOptions options;
    options.method = method;
    options.loss = RobustLoss::kSquared;  // then the RMS is the objective and cannot rise
    std::vector<std::pair<int, double>> seen;
    auto r = CalibrateKinematics(vision::DefaultWideAngleCamera(), samples, options, {},
                                 [&](int i, double rms) { seen.emplace_back(i, rms); });
    ASSERT_TRUE(r.ok()) << r.error();
    ASSERT_GE(seen.size(), 3u) << ToString(method);
    EXPECT_EQ(seen.front().first, 0);
    EXPECT_NEAR(seen.front().second, r->rms_before_px, 1e-9 * r->rms_before_px) << ToString(method);
    EXPECT_NEAR(seen.back().second, r->rms_after_px, 1e-6 * r->rms_before_px) << ToString(method);
    EXPECT_EQ(seen.back().first, r->iterations) << ToString(method);
    for (size_t i = 1; i < seen.size(); ++i) {
      EXPECT_EQ(seen[i].first, seen[i - 1].first + 1);
      EXPECT_LE(seen[i].second, seen[i - 1].second * (1.0 + 1e-12)) << ToString(method) << " iteration " << i;
    }
  }
}

TEST(KinematicCalibrationTest, TheWorstSampleIsTheMisClick) {
  SyntheticSampleOptions o;
  o.outliers = 1;
  o.outlier_px = 40.0;
  auto samples = Samples(o);
  std::swap(samples[0], samples[7]);  // not first, so the index means something
  auto r = CalibrateKinematics(vision::DefaultWideAngleCamera(), samples, KinematicOptions{});
  ASSERT_TRUE(r.ok()) << r.error();
  ASSERT_EQ(r->worst_sample(), 7);
  EXPECT_EQ(r->samples[7].name, "sample 0 (mis-click)");
  KinematicCalibration none;
  EXPECT_EQ(none.worst_sample(), -1);
}

TEST(KinematicCalibrationTest, OptionsNameTheBadField) {
  KinematicOptions o;
  std::string why;
  EXPECT_TRUE(o.Check(&why));
  o.huber_px = 0.0;
  EXPECT_FALSE(o.Check(&why));
  EXPECT_NE(why.find("huber_px"), std::string::npos);
  o = {};
  o.min_step_m = 1.0;
  EXPECT_FALSE(o.Check(&why));
  EXPECT_NE(why.find("min_step_m"), std::string::npos);
  o = {};
  o.free = {false, false, false, false, false, false};
  EXPECT_FALSE(o.Check(&why));
  EXPECT_NE(why.find("free"), std::string::npos);
  o.estimate_focal_scale = true;  // the scale alone is a problem too
  EXPECT_TRUE(o.Check(&why)) << why;
  o.initial_focal_scale = 3.0;
  EXPECT_FALSE(o.Check(&why));
  EXPECT_NE(why.find("initial_focal_scale"), std::string::npos);
  EXPECT_EQ(ParseKinematicMethod("hill"), KinematicMethod::kHillClimbing);
  EXPECT_FALSE(ParseKinematicMethod("newton").has_value());
  EXPECT_THROW(CalibrateKinematics(vision::DefaultWideAngleCamera(), {}, o), vision::ContractError);
}

}  // namespace
}  // namespace sv::calibration
