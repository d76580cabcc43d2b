// calibrate-kinematics: the torso-camera offset from clicked correspondences (docs/formats.md,
// "Correspondence file"), by the paper's hill-climbing or by Ceres Levenberg-Marquardt
// (calibration/kinematic_calibration.h); --out writes the offsets into a robot config.
#include <cmath>
#include <iomanip>
#include <ostream>

#include "app/cli/cli_common.h"
#include "app/cli/commands.h"
#include "calibration/correspondence_file.h"
#include "calibration/kinematic_calibration.h"
#include "vision/core/json.h"
#include "vision/geometry/robot_config.h"

namespace sv::app {
int RunCalibrateKinematics(const Argv& argv, std::ostream& out, std::ostream& err) {
  CliArgs args("calibrate-kinematics",
               {{"--samples", "FILE", "correspondence file (JSON, docs/formats.md) (required)"},
                {"--method", "M", "hill (the paper's hill-climbing) or ceres (Levenberg-Marquardt; default)"},
                {"--huber", "PX", "Huber loss scale, px, (0, 1000] (default 3); 0: plain least squares"},
                {"--out", "FILE", "write the offsets into this robot config (other keys kept; created if absent)"},
                {"--json", "", "print one JSON object"}});
  if (!args.ParseOrHelp(argv, out)) return 0;
  if (!args.positionals().empty())
    throw UsageError("calibrate-kinematics: unexpected argument " + args.positionals()[0]);
  const std::filesystem::path samples_path = args.Required("--samples");
  calibration::KinematicOptions options;
  const std::string method = args.Value("--method", "ceres");
  const auto parsed = calibration::ParseKinematicMethod(method);
  if (!parsed) throw UsageError("calibrate-kinematics: --method: expected hill or ceres, got '" + method + "'");
  options.method = *parsed;
  const double huber = args.Number("--huber", 3.0, 0.0, 1000.0);
  options.loss = huber > 0.0 ? calibration::RobustLoss::kHuber : calibration::RobustLoss::kSquared;
  if (huber > 0.0) options.huber_px = huber;
  const auto out_path = args.Value("--out");

  auto problem = calibration::LoadKinematicProblem(samples_path);
  if (!problem) throw UsageError("calibrate-kinematics: " + problem.error());
  options.initial = problem->robot.offset;
  std::string why;
  if (!options.Check(&why)) throw UsageError("calibrate-kinematics: " + why);
  auto result = calibration::CalibrateKinematics(problem->camera, problem->samples, options);
  if (!result) throw UsageError("calibrate-kinematics: " + samples_path.string() + ": " + result.error());
  const calibration::KinematicCalibration& r = result.value();
  const bool failed = r.termination == calibration::SolverTermination::kFailed;

  if (out_path && !failed) WriteOffsetInto(*out_path, problem->robot, r.offset, "calibrate-kinematics");

  if (args.Flag("--json")) {
    vision::Json j = vision::Json::MakeObject();
    j.Set("method", calibration::ToString(r.method));
    j.Set("rms_before_px", r.rms_before_px);
    j.Set("rms_after_px", r.rms_after_px);
    j.Set("translation_m", JsonVector3(r.offset.translation_m));
    j.Set("rotation_rad", JsonVector3(r.offset.rotation_rad));
    if (r.std_dev) {
      j.Set("translation_std_m", JsonVector3(r.std_dev->head<3>()));
      j.Set("rotation_std_rad", JsonVector3(r.std_dev->tail<3>()));
    }
    j.Set("seconds", r.seconds);
    j.Set("covariance_seconds", r.covariance_seconds);
    j.Set("iterations", r.iterations);
    j.Set("evaluations", r.evaluations);
    j.Set("termination", calibration::ToString(r.termination));
    j.Set("residuals_px", vision::Json::ArrayOf(r.residuals_px));
    vision::Json samples = vision::Json::MakeArray(), skipped = vision::Json::MakeArray();
    for (const calibration::SampleOutcome& s : r.samples) {
      vision::Json o = vision::Json::MakeObject();
      o.Set("name", s.name);
      if (s.used) {
        o.Set("before_px", s.before_px);
        o.Set("after_px", s.after_px);
        samples.Push(std::move(o));
      } else {
        o.Set("reason", s.why_skipped);
        skipped.Push(std::move(o));
      }
    }
    j.Set("samples", std::move(samples));
    j.Set("samples_skipped", std::move(skipped));
    j.Set("out", out_path && !failed ? vision::Json(*out_path) : vision::Json());
    out << j.Dump() << "\n";
  } else {
    out << std::fixed << std::setprecision(3);
    out << "kinematic calibration (" << calibration::ToString(r.method) << ", "
        << (options.loss == calibration::RobustLoss::kHuber
                ? "Huber " + std::to_string(options.huber_px).substr(0, 4) + " px"
                : std::string("least squares"))
        << ") from " << r.used_count() << " of " << r.samples.size() << " samples, camera "
        << problem->camera_path.string() << "\n";
    for (const calibration::SampleOutcome& s : r.samples)
      if (!s.used) out << "  skipped " << s.name << ": " << s.why_skipped << "\n";
    out << "RMS before " << r.rms_before_px << " px, after " << r.rms_after_px << " px; " << r.iterations
        << " iterations, " << r.evaluations << " evaluations, " << std::setprecision(6) << r.seconds << " s (+ "
        << r.covariance_seconds << " s for the standard deviations); " << calibration::ToString(r.termination) << "\n";
    out << std::setprecision(5) << "offset translation [x, y, z]  = [" << r.offset.translation_m.x() << ", "
        << r.offset.translation_m.y() << ", " << r.offset.translation_m.z() << "] m";
    if (r.std_dev) out << "  +- [" << (*r.std_dev)[0] << ", " << (*r.std_dev)[1] << ", " << (*r.std_dev)[2] << "]";
    out << "\noffset rotation [roll, pitch, yaw] = [" << r.offset.rotation_rad.x() << ", " << r.offset.rotation_rad.y()
        << ", " << r.offset.rotation_rad.z() << "] rad";
    if (r.std_dev) out << "  +- [" << (*r.std_dev)[3] << ", " << (*r.std_dev)[4] << ", " << (*r.std_dev)[5] << "]";
    const Eigen::Vector3d deg = r.offset.rotation_rad * (180.0 / M_PI);
    out << std::setprecision(3) << "  (= [" << deg.x() << ", " << deg.y() << ", " << deg.z() << "] deg)\n";
    out << "residuals (px, before -> after):\n";
    for (const calibration::SampleOutcome& s : r.samples)
      if (s.used)
        out << "  " << std::left << std::setw(24) << s.name << std::right << std::setw(9) << s.before_px << " -> "
            << std::setw(8) << s.after_px << "\n";
    if (out_path && !failed) out << "wrote the offsets to " << *out_path << "\n";
  }
  if (failed) {
    err << "soccer-vision-cli: calibrate-kinematics: the solver failed: " << r.solver_message << "\n";
    return 1;
  }
  return 0;
}

}  // namespace sv::app
