#pragma once
// Paths the tests use: the source tree, the shared real RoboCup data, a scratch folder per test.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

namespace sv::test {

inline std::filesystem::path SourceDir() { return SV_SOURCE_DIR; }
inline std::filesystem::path SharedDataDir() { return SV_SHARED_DATA_DIR; }

// A fresh empty folder for the running test, removed at the end of the test.
class ScratchDir {
 public:
  ScratchDir();
  ~ScratchDir();
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

// Writes text to a file (for hand-made inputs).
void WriteText(const std::filesystem::path& path, const std::string& text);

}  // namespace sv::test

// Skips the test, saying so, when ../shared/data/real is absent (a clone outside the team).
#define SV_REQUIRE_SHARED_DATA()                                                              \
  do {                                                                                       \
    if (!std::filesystem::is_directory(::sv::test::SharedDataDir()))                         \
      GTEST_SKIP() << "shared data not found at " << ::sv::test::SharedDataDir()             \
                   << " (a clone outside the team has no ../shared); skipping";             \
  } while (false)
