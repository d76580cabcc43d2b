#include "vision/core/error.h"

#include <filesystem>

namespace sv::vision {

void ThrowContractError(const char* file, int line, const std::string& message) {
  throw ContractError(std::filesystem::path(file).filename().string() + ":" + std::to_string(line) +
                      ": " + message);
}

}  // namespace sv::vision
