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
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>

#include "vision/core/json.h"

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

// The promise of a parser of text and its formatter: a failed parse is one line naming the input,
// and a parsed value formats to text that parses back and formats to the same text again. `parse`
// is (text, name) -> Result<T>, `format` is (const T&) -> std::string, `what` names the value in
// messages ("the robot config"). Returns the parsed value, or nullopt when the input did not parse.
template <typename Parse, typename Format>
auto CheckTextRoundTrip(const std::string& text, Parse parse, Format format, const std::string& what) {
  auto parsed = parse(text, std::string(kInputName));
  std::optional<std::decay_t<decltype(parsed.value())>> value;
  if (!parsed) {
    CheckOneLineError(parsed.error(), kInputName);
    return value;
  }
  const std::string written = format(parsed.value());
  const auto again = parse(written, std::string("written"));
  FuzzCheck(again.ok(), what + " written from a parsed one does not read back: " + again.error());
  FuzzCheck(format(again.value()) == written, what + " written, read back and written again differs:\n" + written);
  value = std::move(parsed).value();
  return value;
}

// The same promise for a value read from JSON: `to_json` is (const T&) -> vision::Json and
// `from_json` is (const vision::Json&) -> Result<T>.
template <typename T, typename ToJson, typename FromJson>
void CheckJsonRoundTrip(const T& value, ToJson to_json, FromJson from_json, const std::string& what) {
  const std::string written = to_json(value).Dump();
  const auto json = vision::Json::Parse(written);
  FuzzCheck(json.ok(), what + " written from a parsed one is not JSON: " + json.error());
  const auto again = from_json(json.value());
  FuzzCheck(again.ok(), what + " written from a parsed one does not read back: " + again.error());
  FuzzCheck(to_json(again.value()).Dump() == written,
            what + " written, read back and written again differs:\n" + written);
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
