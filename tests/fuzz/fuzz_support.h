#pragma once
// Shared pieces of the libFuzzer harnesses (tests/fuzz/*_fuzzer.cpp).
//
// Every harness feeds one input to a parser of outside data through the project's own entry point
// and checks what the project promises of it: no crash, no sanitizer report, no exception (a
// contract break is a bug when the input is a file's text), and a failure is one line that names
// the input. FuzzCheck aborts with a message, which libFuzzer reports as a crash and keeps the input.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <string_view>

namespace sv::fuzz {

// The name every harness gives its input; errors must start with it.
inline constexpr const char* kInputName = "fuzz-input";

inline void FuzzCheck(bool ok, const std::string& what) {
  if (ok) return;
  std::fprintf(stderr, "fuzz check failed: %s\n", what.c_str());
  std::abort();
}

// A failed parse: one line, naming the input (`name`: usually kInputName, or a file path).
inline void CheckOneLineError(const std::string& message, const std::string& name) {
  FuzzCheck(!message.empty(), "an empty error message");
  FuzzCheck(message.find('\n') == std::string::npos, "the error is not one line: " + message);
  FuzzCheck(message.rfind(name, 0) == 0, "the error does not name the input '" + name + "': " + message);
}

inline std::string AsText(const uint8_t* data, size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

// A scratch folder private to this process (for parsers that read files or folders), made on
// first use under $TMPDIR and removed when the process exits normally.
const std::filesystem::path& ScratchFolder();

// Writes `content` to `path` (replacing it); aborts when it cannot (the harness, not the input, is broken).
void WriteScratchFile(const std::filesystem::path& path, std::string_view content);

// The part of `text` before the first NUL byte, and the rest after it (empty when there is none):
// how a harness that fills two files takes them from one input.
std::pair<std::string_view, std::string_view> SplitAtNul(std::string_view text);

}  // namespace sv::fuzz
