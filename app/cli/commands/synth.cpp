// synth: renders a synthetic recording with ground truth (vision/synth/synth_recording.h) into a
// new folder: frames, metadata, ground_truth.jsonl, labels/field masks (docs/formats.md).
#include <cerrno>
#include <cstdlib>
#include <ostream>

#include "app/cli/cli_common.h"
#include "app/cli/commands.h"
#include "app/cli/staged_folder.h"
#include "vision/geometry/robot_config.h"
#include "vision/synth/synth_recording.h"

namespace sv::app {
namespace {

uint64_t ParseSeed(const CliArgs& args) {
  const auto v = args.Value("--seed");
  if (!v) return 1;
  errno = 0;
  char* end = nullptr;
  const unsigned long long s = std::strtoull(v->c_str(), &end, 10);
  if (v->empty() || (*v)[0] == '-' || *end != '\0' || errno != 0 || s > vision::kMaxSynthSeed)
    throw UsageError("synth: --seed: expected an integer in [0, 9007199254740991], got '" + *v + "'");
  return s;
}

std::vector<vision::Lighting> ParseLighting(const CliArgs& args) {
  const std::string v = args.Value("--lighting", "all");
  if (v == "all") return {vision::kAllLightings.begin(), vision::kAllLightings.end()};
  if (const auto l = vision::LightingFromString(v)) return {*l};
  throw UsageError("synth: --lighting: expected normal, poor, natural, dark or all, got '" + v + "'");
}

}  // namespace

int RunSynth(const Argv& argv, std::ostream& out, std::ostream&) {
  CliArgs args("synth",
               {{"--out", "DIR", "the new recording folder (must not hold a recording yet)"},
                {"--frames", "N", "number of frames, 1..1000000 (default 40)"},
                {"--seed", "S", "random seed, 0..2^53-1 (default 1); the same seed gives the same recording"},
                {"--lighting", "L", "normal, poor, natural, dark, or all: four equal consecutive blocks (default)"},
                {"--blur", "", "add linear motion blur (2.5..7 px, random direction) to every frame"},
                {"--variety", "V", "none (default), some or wide: how far carpet, light, robot height, lens, robots, clutter and blur vary (docs/formats.md)"},
                {"--camera", "FILE", "camera file (OpenCV or ROS YAML); default: the built-in 150 deg lens (with --variety some|wide: one of three lenses, from the seed)"},
                {"--robot", "FILE", "robot config (description and torso-camera offset) of the camera robot; default: built in"}});
  if (!args.ParseOrHelp(argv, out)) return 0;
  if (!args.positionals().empty()) throw UsageError("synth: unexpected argument " + args.positionals()[0]);
  vision::SynthOptions o;
  o.out = args.Required("--out");
  if (o.out.empty()) throw UsageError("synth: --out: expected a folder");
  o.frames = args.Integer("--frames", 40, 1, 1000000);
  o.seed = ParseSeed(args);
  o.lightings = ParseLighting(args);
  o.motion_blur = args.Flag("--blur");
  const std::string variety = args.Value("--variety", "none");
  if (const auto v = vision::VarietyFromString(variety))
    o.variety = *v;
  else
    throw UsageError("synth: --variety: expected none, some or wide, got '" + variety + "'");
  o.lens_from_variety = !args.Value("--camera");
  try {
    o.camera = LoadCameraOrDefault(args);
  } catch (const UsageError& e) {
    throw UsageError(std::string("synth: --camera: ") + e.what());
  }
  if (const auto robot = args.Value("--robot")) {
    auto config = vision::ReadRobotConfig(*robot);
    if (!config) throw UsageError("synth: --robot: " + config.error());
    o.robot = config.value();
  }
  std::string why;
  if (!o.Check(&why)) throw UsageError("synth: " + why);
  const std::filesystem::path target = o.out;
  std::error_code ec;
  if (std::filesystem::exists(target / "recording.json", ec))
    throw UsageError("synth: --out: " + target.string() + ": already holds a recording (not overwriting it; choose another folder)");
  // Rendered into a folder beside and moved into place when whole: a failure leaves no half recording.
  StagedFolder staged(target, "synth");
  o.out = staged.path();
  auto summary = vision::WriteSynthRecording(o);
  if (!summary) throw UsageError("synth: --out: " + staged.InTermsOfTarget(summary.error()));
  staged.Commit();
  out << "wrote " << summary->frames_written << " frames to " << target.string() << " (lighting:";
  for (const vision::Lighting l : summary->lightings) out << " " << vision::ToString(l);
  out << ", seed " << o.seed << (o.motion_blur ? ", motion blur" : "");
  if (o.variety != vision::Variety::kNone) out << ", variety " << vision::ToString(o.variety);
  out << ")\n";
  return 0;
}

}  // namespace sv::app
