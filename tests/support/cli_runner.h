#pragma once
// Runs the built soccer-vision-cli as a user would, capturing exit code, stdout and stderr.
#include <string>
#include <vector>

namespace sv::test {

struct CliRun {
  int exit_code = -1;
  std::string out;
  std::string err;
};

CliRun RunCli(const std::vector<std::string>& args);

// Runs the CLI and expects a usage error: exit code 2, nothing on stdout, and one line on stderr
// that contains `names` (the option, file or field at fault).
void ExpectUsageError(const std::vector<std::string>& args, const std::string& names);

}  // namespace sv::test
