#pragma once
// Result<T>: a value, or a one-line message saying what is wrong with the input that was given
// (it names the input and the problem, e.g. "cam.yaml: camera_matrix: expected a 3x3 matrix").
// Used for data outcomes; contract violations throw instead (see error.h).
#include <string>
#include <utility>
#include <variant>

#include "vision/core/error.h"

namespace sv::vision {

struct Error {
  std::string message;
};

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

 private:
  std::variant<T, Error> state_;
};

// Result of an operation with no value (a save, a validation).
struct Done {};
using Status = Result<Done>;
inline Status Ok() { return Done{}; }

}  // namespace sv::vision
