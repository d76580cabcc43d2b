// calibrate-lines: the torso-camera offset without clicks (calibration/line_calibration.h). In
// the frames of a recording whose robot pose on the field is known, the pipeline's field-line
// segments (the checked Hough segments, before merging) are matched to the field model and the
// offset is optimised; --out writes it into a robot config.
#include <iomanip>
#include <ostream>

#include "app/cli/cli_common.h"
#include "app/cli/commands.h"
#include "calibration/line_calibration.h"
#include "calibration/recording_line_frames.h"
#include "vision/core/json.h"
#include "vision/geometry/robot_config.h"
#include "vision/io/recording.h"

namespace sv::app {
int RunCalibrateLines(const Argv& argv, std::ostream& out, std::ostream& err) {
  CliArgs args("calibrate-lines",
               {{"--initial", "FILE", "robot config to start from (default: the recording's robot.yaml)"},
                {"--config", "FILE", "pipeline config (YAML); default: built-in defaults"},
                {"--first", "N", "first frame index (default 0)"},
                {"--count", "N", "number of frames (default: all)"},
                {"--out", "FILE", "write the offsets into this robot config (other keys kept; created if absent)"},
                {"--skip-bad-frames", "", "go on past frames that cannot be read or have another size (a warning each)"},
                {"--json", "", "print one JSON object"}},
               "DIR");
  if (!args.ParseOrHelp(argv, out)) return 0;
  if (args.positionals().size() != 1) throw UsageError("calibrate-lines: expected one recording folder");
  const std::filesystem::path folder = args.positionals()[0];
  auto recording = vision::ReadRecording(folder);
  if (!recording) throw UsageError("calibrate-lines: " + recording.error());
  const vision::Recording& rec = recording.value();
  vision::RobotConfig start = rec.robot;
  if (const auto initial = args.Value("--initial")) {
    auto r = vision::ReadRobotConfig(*initial);
    if (!r) throw UsageError("calibrate-lines: --initial: " + r.error());
    start = r.value();
  }
  const vision::PipelineConfig config = LoadPipelineConfigOrDefault(args);
  const int first = args.Integer("--first", 0, 0, 1000000000);
  const int count = args.Integer("--count", 1000000000, 1, 1000000000);
  const auto out_path = args.Value("--out");

  // The frames with a known field pose and kinematics, and their checked line segments.
  auto collected = calibration::LineFramesFromRecording(rec, start.description, config, first, count);
  if (!collected) throw UsageError("calibrate-lines: " + collected.error());
  // A frame that cannot be read or has another size is bad input unless --skip-bad-frames.
  for (std::string problem : collected->problems) {
    if (!args.Flag("--skip-bad-frames")) {
      if (const size_t at = problem.rfind("; skipped"); at != std::string::npos) problem.erase(at);
      throw UsageError("calibrate-lines: " + problem + " (--skip-bad-frames to go on without it)");
    }
    err << "soccer-vision-cli: calibrate-lines: warning: " << problem << "\n";
  }
  const std::vector<calibration::LineFrame>& frames = collected->frames;

  calibration::LineCalibrationOptions options;
  options.initial = start.offset;
  options.model_line_edges = true;  // the segments are Canny/Hough edges of the painted lines
  auto result = calibration::CalibrateKinematicsFromLines(rec.camera, frames, options);
  if (!result) throw UsageError("calibrate-lines: " + folder.string() + ": " + result.error());
  const calibration::LineCalibration& r = result.value();
  const bool failed = r.termination == calibration::SolverTermination::kFailed;
  if (out_path && !failed) WriteOffsetInto(*out_path, start, r.offset, "calibrate-lines");

  if (args.Flag("--json")) {
    vision::Json j = vision::Json::MakeObject();
    j.Set("frames", static_cast<int64_t>(frames.size()));
    j.Set("segments", r.segments);
    j.Set("matched", r.matched);
    j.Set("rms_before_px", r.rms_before_px);
    j.Set("rms_after_px", r.rms_after_px);
    j.Set("translation_m", JsonVector3(r.offset.translation_m));
    j.Set("rotation_rad", JsonVector3(r.offset.rotation_rad));
    j.Set("rounds", r.rounds);
    j.Set("iterations", r.iterations);
    j.Set("seconds", r.seconds);
    j.Set("termination", calibration::ToString(r.termination));
    j.Set("out", out_path && !failed ? vision::Json(*out_path) : vision::Json());
    out << j.Dump() << "\n";
  } else {
    out << std::fixed << std::setprecision(4);
    out << "line calibration from " << frames.size() << " frames of " << folder.string() << ": " << r.matched << " of "
        << r.segments << " segments matched to field lines\n";
    out << "RMS before " << std::setprecision(3) << r.rms_before_px << " px, after " << r.rms_after_px << " px; " << r.rounds
        << " rounds, " << r.iterations << " iterations, " << std::setprecision(4) << r.seconds << " s; "
        << calibration::ToString(r.termination) << "\n";
    out << "translation [m]: " << r.offset.translation_m.x() << " " << r.offset.translation_m.y() << " " << r.offset.translation_m.z()
        << "\nrotation [rad] (roll pitch yaw): " << r.offset.rotation_rad.x() << " " << r.offset.rotation_rad.y() << " "
        << r.offset.rotation_rad.z() << "\n";
    if (out_path && !failed) out << "wrote the offsets to " << *out_path << "\n";
  }
  if (failed) {
    err << "soccer-vision-cli: calibrate-lines: the solver failed: " << r.solver_message << "\n";
    return 1;
  }
  return 0;
}

}  // namespace sv::app
