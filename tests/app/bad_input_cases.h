#pragma once
// Bad input to every command of soccer-vision-cli (docs/robustness.md, "Bad input to the CLI"):
// each case runs the built CLI once, under a time limit and, for a full disk, with a small
// RLIMIT_FSIZE (writes past it fail with EFBIG), and must give exit code 2, nothing on stdout,
// one line on stderr naming the input and saying what is wrong, and leave its scratch folder
// (where its outputs go) exactly as it was: no half-written file, no half-made folder.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace sv::test {

struct BadInputCase {
  BadInputCase(std::string case_id, std::vector<std::string> command_line, std::string input, std::string what,
               std::vector<std::pair<std::string, std::string>> made_before = {}, long limit_bytes = 0)
      : id(std::move(case_id)),
        args(std::move(command_line)),
        names(std::move(input)),
        says(std::move(what)),
        before(std::move(made_before)),
        file_size_limit(limit_bytes) {}

  std::string id;                 // "detect/truncated-frame": the first column of the doc's table
  std::vector<std::string> args;  // the command line; {d}: the shared inputs' folder, {t}: the case's own
  std::string names;              // the stderr line contains this: the input at fault (placeholders allowed)
  std::string says;               // and this: what is wrong (the doc's table quotes it)
  // Files made in {t} before the run ({t}-relative name, content); a name ending in '/' is a
  // folder, a content "@PATH" a copy of that file or folder.
  std::vector<std::pair<std::string, std::string>> before;
  long file_size_limit = 0;  // bytes; > 0: RLIMIT_FSIZE for the run (a full disk)
};

// The shared inputs, made once per test process: a 3-frame rendered recording and damaged
// copies of it, camera, config and robot files with NaN or inf, empty files, a video, ...
// (bad_input_test.cpp says what each is).
const std::filesystem::path& BadInputFixture();

// Runs `c` and checks everything the header promises (gtest failures naming the case).
void ExpectBadInputHandled(const BadInputCase& c);

// The cases, by command group (bad_input_*_test.cpp).
std::vector<BadInputCase> FrameCommandCases();  // detect, overlay, bench, calibrate-lines, score-real
std::vector<BadInputCase> FileCommandCases();   // the others

}  // namespace sv::test
