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

}  // namespace sv::test
