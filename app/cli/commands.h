#pragma once
// The subcommands of soccer-vision-cli. Each parses its own arguments (CliArgs), writes its
// result to `out`, and returns the exit code; bad input throws UsageError (exit 2).
#include <iosfwd>
#include <string>
#include <vector>

namespace sv::app {

using Argv = std::vector<std::string>;

struct Command {
  const char* name;
  const char* summary;
  int (*run)(const Argv& args, std::ostream& out, std::ostream& err);
};

// All commands, in the order `soccer-vision-cli --help` lists them.
const std::vector<Command>& Commands();

int RunBenchUndistort(const Argv& args, std::ostream& out, std::ostream& err);
int RunDemo(const Argv& args, std::ostream& out, std::ostream& err);
int RunDetect(const Argv& args, std::ostream& out, std::ostream& err);
int RunOverlay(const Argv& args, std::ostream& out, std::ostream& err);
int RunBench(const Argv& args, std::ostream& out, std::ostream& err);
int RunConfigDefaults(const Argv& args, std::ostream& out, std::ostream& err);
int RunEvaluate(const Argv& args, std::ostream& out, std::ostream& err);
int RunScoreReal(const Argv& args, std::ostream& out, std::ostream& err);
int RunSynth(const Argv& args, std::ostream& out, std::ostream& err);
int RunCalibrateIntrinsics(const Argv& args, std::ostream& out, std::ostream& err);
int RunBoard(const Argv& args, std::ostream& out, std::ostream& err);
int RunCalibrateKinematics(const Argv& args, std::ostream& out, std::ostream& err);
int RunCalibrateLines(const Argv& args, std::ostream& out, std::ostream& err);
int RunSamples(const Argv& args, std::ostream& out, std::ostream& err);
int RunTrainBall(const Argv& args, std::ostream& out, std::ostream& err);

}  // namespace sv::app
