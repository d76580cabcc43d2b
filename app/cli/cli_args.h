#pragma once
// Command-line arguments of one soccer-vision-cli subcommand: options declared up front, then
// parsed; anything undeclared, a missing value or a malformed number is a UsageError (exit 2).
#include <map>
#include <optional>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace sv::app {

// Bad command line or bad input: main() prints "soccer-vision-cli: <message>" and exits with 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class CliArgs {
 public:
  struct Option {
    std::string name;     // "--camera"
    std::string value;    // "FILE" for options with a value, "" for flags
    std::string help;
  };

  CliArgs(std::string command, std::vector<Option> options, std::string positional_help = "");
  // Parses (throws UsageError); with --help writes the usage to `out` instead. True when the
  // command should go on.
  bool ParseOrHelp(const std::vector<std::string>& argv, std::ostream& out);

  std::string Usage() const;

  bool Flag(const std::string& name) const;
  std::optional<std::string> Value(const std::string& name) const;
  std::string Value(const std::string& name, const std::string& fallback) const;
  std::string Required(const std::string& name) const;
  double Number(const std::string& name, double fallback, double min, double max) const;
  int Integer(const std::string& name, int fallback, int min, int max) const;
  const std::vector<std::string>& positionals() const { return positionals_; }

 private:
  void Parse(const std::vector<std::string>& argv);
  const Option* Find(const std::string& name) const;

  std::string command_;
  std::vector<Option> options_;
  std::string positional_help_;
  std::map<std::string, std::string> values_;
  std::vector<std::string> positionals_;
  bool help_ = false;
};

}  // namespace sv::app
