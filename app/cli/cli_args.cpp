#include "app/cli/cli_args.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace sv::app {

CliArgs::CliArgs(std::string command, std::vector<Option> options, std::string positional_help)
    : command_(std::move(command)), options_(std::move(options)), positional_help_(std::move(positional_help)) {}

const CliArgs::Option* CliArgs::Find(const std::string& name) const {
  for (const Option& o : options_)
    if (o.name == name) return &o;
  return nullptr;
}

bool CliArgs::ParseOrHelp(const std::vector<std::string>& argv, std::ostream& out) {
  Parse(argv);
  if (help_) out << Usage();
  return !help_;
}

void CliArgs::Parse(const std::vector<std::string>& argv) {
  for (size_t i = 0; i < argv.size(); ++i) {
    const std::string& a = argv[i];
    if (a == "--help" || a == "-h") {
      help_ = true;
      continue;
    }
    if (a.rfind("--", 0) != 0 || a == "--") {
      positionals_.push_back(a);
      continue;
    }
    std::string name = a, value;
    const size_t eq = a.find('=');
    bool inline_value = eq != std::string::npos;
    if (inline_value) {
      name = a.substr(0, eq);
      value = a.substr(eq + 1);
    }
    const Option* o = Find(name);
    if (!o) throw UsageError(command_ + ": unknown option " + name + " (see --help)");
    if (o->value.empty()) {
      if (inline_value) throw UsageError(command_ + ": " + name + " takes no value");
      values_[name] = "1";
      continue;
    }
    if (!inline_value) {
      if (i + 1 >= argv.size()) throw UsageError(command_ + ": " + name + " needs a value (" + o->value + ")");
      value = argv[++i];
    }
    values_[name] = value;
  }
}

std::string CliArgs::Usage() const {
  std::ostringstream s;
  s << "usage: soccer-vision-cli " << command_;
  for (const Option& o : options_) s << " [" << o.name << (o.value.empty() ? "" : " " + o.value) << "]";
  if (!positional_help_.empty()) s << " " << positional_help_;
  s << "\n";
  for (const Option& o : options_) {
    std::string left = "  " + o.name + (o.value.empty() ? "" : " " + o.value);
    if (left.size() < 26) left.resize(26, ' ');
    s << left << " " << o.help << "\n";
  }
  return s.str();
}

bool CliArgs::Flag(const std::string& name) const { return values_.count(name) > 0; }

std::optional<std::string> CliArgs::Value(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end()) return std::nullopt;
  return it->second;
}

std::string CliArgs::Value(const std::string& name, const std::string& fallback) const {
  return Value(name).value_or(fallback);
}

std::string CliArgs::Required(const std::string& name) const {
  auto v = Value(name);
  if (!v) throw UsageError(command_ + ": " + name + " is required (see --help)");
  return *v;
}

double CliArgs::Number(const std::string& name, double fallback, double min, double max) const {
  auto v = Value(name);
  if (!v) return fallback;
  errno = 0;
  char* end = nullptr;
  const double d = std::strtod(v->c_str(), &end);
  if (v->empty() || *end != '\0' || errno != 0 || !std::isfinite(d))
    throw UsageError(command_ + ": " + name + ": '" + *v + "' is not a number");
  if (d < min || d > max) {
    std::ostringstream s;
    s << command_ << ": " << name << ": must be in [" << min << ", " << max << "], got " << *v;
    throw UsageError(s.str());
  }
  return d;
}

int CliArgs::Integer(const std::string& name, int fallback, int min, int max) const {
  auto v = Value(name);
  if (!v) return fallback;
  errno = 0;
  char* end = nullptr;
  const long d = std::strtol(v->c_str(), &end, 10);
  if (v->empty() || *end != '\0' || errno != 0)
    throw UsageError(command_ + ": " + name + ": '" + *v + "' is not an integer");
  if (d < min || d > max)
    throw UsageError(command_ + ": " + name + ": must be in [" + std::to_string(min) + ", " + std::to_string(max) +
                     "], got " + *v);
  return static_cast<int>(d);
}

}  // namespace sv::app
