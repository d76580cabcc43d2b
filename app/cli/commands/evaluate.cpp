// evaluate: scores a detections file against a rendered recording's ground truth the way the
// paper's Table II does (per feature: success rate, false positives, frames), overall and per
// lighting condition. DIR is a rendered recording (with ground_truth.jsonl). Rules:
// docs/evaluation.md; the scorer: vision/evaluation/evaluator.h.
#include <ostream>

#include "app/cli/cli_args.h"
#include "app/cli/commands.h"
#include "vision/evaluation/evaluation_report.h"
#include "vision/evaluation/evaluator.h"

namespace sv::app {

int RunEvaluate(const Argv& argv, std::ostream& out, std::ostream&) {
  CliArgs args("evaluate",
               {{"--detections", "FILE", "detections, one JSON object per frame (written by `detect`); required"},
                {"--json", "", "print one JSON object"}},
               "DIR");
  if (!args.ParseOrHelp(argv, out)) return 0;
  if (args.positionals().empty()) throw UsageError("evaluate: missing the recording folder DIR");
  if (args.positionals().size() > 1) throw UsageError("evaluate: unexpected argument " + args.positionals()[1]);
  const std::string detections = args.Required("--detections");

  auto result = vision::Evaluate(args.positionals()[0], detections);
  if (!result) throw UsageError(result.error());
  if (args.Flag("--json")) {
    out << vision::EvaluationToJson(result.value()).Dump() << "\n";
    return 0;
  }
  out << vision::FormatEvaluationTables(result.value());
  return 0;
}

}  // namespace sv::app
