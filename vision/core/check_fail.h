#pragma once
// The options' and inputs' Check(std::string* why) functions end a failed check in one line:
// `return vision::CheckFail(why, "key: must be in [0, 1]");` sets *why (when given) and is false.
#include <string>
#include <utility>

namespace sv::vision {

inline bool CheckFail(std::string* why, std::string message) {
  if (why) *why = std::move(message);
  return false;
}

}  // namespace sv::vision
