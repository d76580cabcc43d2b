// config-defaults: prints every pipeline config key with its default, meaning and range, as a
// config file the user can copy and edit (or --check FILE to validate one).
#include <ostream>

#include "app/cli/cli_common.h"
#include "app/cli/commands.h"

namespace sv::app {

int RunConfigDefaults(const Argv& argv, std::ostream& out, std::ostream&) {
  CliArgs args("config-defaults", {{"--check", "FILE", "validate a config file instead, and print it with defaults filled in"}});
  if (!args.ParseOrHelp(argv, out)) return 0;
  if (!args.positionals().empty()) throw UsageError("config-defaults: unexpected argument " + args.positionals()[0]);
  const vision::PipelineConfig config = LoadPipelineConfigOrDefault(args, "--check");
  out << vision::FormatPipelineConfig(config);
  return 0;
}

}  // namespace sv::app
