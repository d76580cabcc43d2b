// The libraries under vision/ and calibration/ are Qt-free (DESIGN.md): no file there may include
// a Qt header, and tr() lives in widgets/ and app/ only.
#include <filesystem>
#include <fstream>
#include <regex>

#include <gtest/gtest.h>

#include "tests/support/test_paths.h"

namespace sv {
namespace {

std::vector<std::string> Offenders(const std::string& folder, const std::regex& pattern) {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(test::SourceDir() / folder)) {
    if (!e.is_regular_file()) continue;
    const std::string ext = e.path().extension().string();
    if (ext != ".h" && ext != ".cpp" && ext != ".hpp") continue;
    std::ifstream in(e.path());
    std::string line;
    int n = 0;
    while (std::getline(in, line)) {
      ++n;
      if (std::regex_search(line, pattern)) out.push_back(e.path().string() + ":" + std::to_string(n) + ": " + line);
    }
  }
  return out;
}

TEST(LayeringTest, VisionAndCalibrationAreQtFree) {
  const std::regex qt_include(R"(^\s*#\s*include\s*<Q)");
  for (const char* folder : {"vision", "calibration"}) {
    const auto bad = Offenders(folder, qt_include);
    EXPECT_TRUE(bad.empty()) << folder << " includes Qt:\n" << (bad.empty() ? "" : bad.front());
  }
}

TEST(LayeringTest, LibrariesDoNotIncludeUpperLayers) {
  const std::regex upper(R"(^\s*#\s*include\s*"(widgets|app)/)");
  const std::regex app_only(R"(^\s*#\s*include\s*"app/)");
  for (const char* folder : {"vision", "calibration"}) EXPECT_TRUE(Offenders(folder, upper).empty()) << folder;
  EXPECT_TRUE(Offenders("vision", std::regex(R"(^\s*#\s*include\s*"calibration/)")).empty());
  if (std::filesystem::exists(test::SourceDir() / "widgets")) {
    EXPECT_TRUE(Offenders("widgets", app_only).empty());
  }
}

TEST(LayeringTest, LibrariesDoNotPrint) {
  // Results are values; printing is the caller's choice (app/ and the GUI decide).
  const std::regex prints(R"(std::(cout|cerr)|\bprintf\s*\()");
  for (const char* folder : {"vision", "calibration"}) {
    const auto bad = Offenders(folder, prints);
    EXPECT_TRUE(bad.empty()) << folder << " prints:\n" << (bad.empty() ? "" : bad.front());
  }
}

}  // namespace
}  // namespace sv
