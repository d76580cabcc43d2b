// demo: the main job until the GUI is the default: renders a small recording into a temporary
// folder (all four lightings), runs the pipeline on it, and prints the paper's Table II for it.
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <ostream>

#include "app/cli/cli_common.h"
#include "app/cli/commands.h"
#include "app/cli/staged_folder.h"
#include "vision/evaluation/evaluation_report.h"
#include "vision/evaluation/evaluator.h"
#include "vision/pipeline/recording_runner.h"
#include "vision/synth/synth_recording.h"

namespace sv::app {

int RunDemo(const Argv& argv, std::ostream& out, std::ostream& err) {
  CliArgs args("demo",
               {{"--frames", "N", "frames to render (default 40, 10 per lighting condition)"},
                {"--seed", "S", "scene seed (default 1)"},
                {"--config", "FILE", "pipeline config (YAML); default: built-in defaults"},
                {"--keep", "DIR", "write the recording and detections to DIR (must not hold a recording) and keep them"},
                {"--json", "", "print the evaluation as JSON"}});
  if (!args.ParseOrHelp(argv, out)) return 0;
  if (!args.positionals().empty()) throw UsageError("demo: unexpected argument " + args.positionals()[0]);
  const int frames = args.Integer("--frames", 40, 4, 100000);
  const int seed = args.Integer("--seed", 1, 0, 2147483647);
  const vision::PipelineConfig config = LoadPipelineConfigOrDefault(args);

  namespace fs = std::filesystem;
  const bool keep = args.Value("--keep").has_value();
  fs::path dir;
  std::optional<StagedFolder> staged;  // --keep DIR appears whole or not at all
  if (keep) {
    const fs::path target = *args.Value("--keep");
    std::error_code ec;
    if (fs::exists(target / "recording.json", ec))
      throw UsageError("demo: --keep: " + target.string() + ": already holds a recording (not overwriting it; choose another folder)");
    staged.emplace(target, "demo");
    dir = staged->path();
  } else {
    std::string tmpl = (fs::temp_directory_path() / "soccer-vision-demo-XXXXXX").string();
    if (!::mkdtemp(tmpl.data())) throw UsageError("demo: cannot create a temporary folder in " + fs::temp_directory_path().string());
    dir = fs::path(tmpl) / "recording";
  }
  struct Cleanup {
    fs::path root;
    ~Cleanup() {
      std::error_code ec;
      if (!root.empty()) fs::remove_all(root, ec);
    }
  } cleanup{keep ? fs::path() : dir.parent_path()};

  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  vision::SynthOptions synth;
  synth.out = dir;
  synth.frames = frames;
  synth.seed = static_cast<uint64_t>(seed);
  bool progress_shown = false;
  auto rendered = vision::WriteSynthRecording(synth, [&](int64_t done, int64_t total) {
    if (done == total || done % 10 == 0) err << "\rdemo: rendering " << done << "/" << total << std::flush;
    progress_shown = true;
    return true;
  });
  // Explains a failure in terms of the folder the user named, on the progress line's place (so
  // that stderr holds one line).
  auto fail = [&](const std::string& why) {
    if (progress_shown) err << "\r\x1b[K" << std::flush;
    return UsageError("demo: " + (staged ? staged->InTermsOfTarget(why) : why));
  };
  if (!rendered) throw fail(rendered.error());
  if (progress_shown) err << "\n";
  progress_shown = false;
  const auto t1 = Clock::now();
  auto run = vision::RunPipelineOnRecording(dir, config);
  if (!run) throw fail(run.error());
  const fs::path detections = dir / "detections.jsonl";
  if (vision::Status s = vision::WriteDetectionsFile(detections, run->detections); !s) throw fail(s.error());
  const auto t2 = Clock::now();
  auto result = vision::Evaluate(dir, run->detections);  // the detections just written, not read back
  if (!result) throw fail(result.error());
  if (staged) staged->Commit();

  if (args.Flag("--json")) {
    out << vision::EvaluationToJson(result.value()).Dump() << "\n";
    return 0;
  }
  double pipeline_ms = 0;
  for (const auto& d : run->detections) pipeline_ms += d.times.total_ms;
  const double n = static_cast<double>(run->detections.size());
  out << "soccer-vision demo: " << frames << " rendered frames (seed " << seed << ", lightings normal, poor, natural, dark)\n"
      << "rendered in " << std::chrono::duration<double>(t1 - t0).count() << " s; pipeline " << (n > 0 ? pipeline_ms / n : 0.0)
      << " ms per frame (mean); run " << std::chrono::duration<double>(t2 - t1).count() << " s\n\n";
  out << vision::FormatEvaluationTables(result.value());
  if (keep) out << "\nrecording and detections kept in " << *args.Value("--keep") << "\n";
  return 0;
}

}  // namespace sv::app
