#pragma once
// The two error channels of the project (DESIGN.md, convention 2):
//  - a broken contract at an API boundary (a caller bug) throws sv::vision::ContractError,
//    whose message carries file:line;
//  - a data or numerical outcome (bad file, no board found, solver limit) is a value: see Result<T>.
#include <stdexcept>
#include <string>

namespace sv::vision {

class ContractError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

[[noreturn]] void ThrowContractError(const char* file, int line, const std::string& message);

}  // namespace sv::vision

// Throws ContractError("file:line: requirement failed: <cond>: <message>") when cond is false.
#define SV_REQUIRE(cond, message)                                                              \
  do {                                                                                         \
    if (!(cond))                                                                               \
      ::sv::vision::ThrowContractError(__FILE__, __LINE__,                                     \
                                       std::string("requirement failed: " #cond ": ") + (message)); \
  } while (false)
