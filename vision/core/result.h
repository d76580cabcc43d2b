#pragma once
// Result<T>: a value, or a one-line message saying what is wrong with the input that was given
// (it names the input and the problem, e.g. "cam.yaml: camera_matrix: expected a 3x3 matrix").
// Used for data outcomes; contract violations throw instead (see error.h).
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "vision/core/error.h"

namespace sv::vision {

// What kind of problem an Error is, so that a GUI can say it in the user's language: each code
// has a message template there whose %1, %2, ... are `args` in order (the input first); `message`
// is the English text, shown wherever a code has no template (kUnspecified).
enum class ErrorCode {
  kUnspecified,
  kNoSuchFile,        // path
  kNoSuchFolder,      // path
  kNotAFolder,        // path
  kIsAFolder,         // path (a file was expected)
  kCannotRead,        // path, reason
  kCannotWrite,       // path, reason
  kEmptyFile,         // path
  kNotParsable,       // path, detail (what the parser said, English)
  kBadValue,          // where ("file: section.key"), detail (English)
  kUnknownKey,        // where
  kNoImages,          // folder
  kCannotDecodeImage, // path
  kCannotOpenVideo,   // path
  kVideoHasNoFrames,  // path (it opens, but no frame decodes)
  kNoCameraDevice,    // device
  kCannotOpenCamera,  // device, reason
  kUnknownInput,      // input
};

struct Error {
  Error() = default;
  explicit Error(std::string english) : message(std::move(english)) {}
  Error(ErrorCode c, std::string english, std::vector<std::string> arguments)
      : message(std::move(english)), code(c), args(std::move(arguments)) {}
  std::string message;
  ErrorCode code = ErrorCode::kUnspecified;
  std::vector<std::string> args;  // the code's arguments (see ErrorCode)
};

// An Error with a code: `message` in English, `args` for the translated form.
inline Error CodedError(ErrorCode code, std::string message, std::vector<std::string> args) {
  return Error(code, std::move(message), std::move(args));
}

template <typename T>
class [[nodiscard]] Result {
 public:
  Result(T value) : state_(std::move(value)) {}          // NOLINT: implicit by design
  Result(Error error) : state_(std::move(error)) {}      // NOLINT: implicit by design

  bool ok() const { return std::holds_alternative<T>(state_); }
  explicit operator bool() const { return ok(); }

  const T& value() const& {
    SV_REQUIRE(ok(), "value() of a failed Result: " + error());
    return std::get<T>(state_);
  }
  T& value() & {
    SV_REQUIRE(ok(), "value() of a failed Result: " + error());
    return std::get<T>(state_);
  }
  T&& value() && {
    SV_REQUIRE(ok(), "value() of a failed Result: " + error());
    return std::get<T>(std::move(state_));
  }
  const T* operator->() const { return &value(); }
  const T& operator*() const& { return value(); }

  // The message; empty when ok().
  const std::string& error() const {
    static const std::string kNone;
    return ok() ? kNone : std::get<Error>(state_).message;
  }
  // The whole error (code and arguments too); a default Error when ok().
  const Error& failure() const {
    static const Error kNone;
    return ok() ? kNone : std::get<Error>(state_);
  }

 private:
  std::variant<T, Error> state_;
};

// Result of an operation with no value (a save, a validation).
struct Done {};
using Status = Result<Done>;
inline Status Ok() { return Done{}; }

}  // namespace sv::vision
