// Saves that survive kill -9 (docs/robustness.md): a child process saves a camera file, a pipeline
// config, a robot config or a ball sample set over and over with the project's save functions
// (save_versions.h); the test kills it with SIGKILL at a random moment, many times, and after every
// kill finds the old version or the new one, whole and accepted by the project's loader.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <map>
#include <opencv2/core/utility.hpp>
#include <random>
#include <thread>

#include "tests/robustness/save_versions.h"
#include "tests/support/test_paths.h"

namespace sv::robustness {
namespace {

namespace fs = std::filesystem;

constexpr int kKillsPerKind = 120;

// A child process running RunSaveLoop, killed (SIGKILL) and reaped when it goes out of scope.
// Forked without exec: a fresh process would take most of the test's time just to start.
class Saver {
 public:
  Saver(SavedKind kind, const fs::path& path) {
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) != 0) return;
    pid_ = ::fork();
    if (pid_ == 0) {
      ::close(fds[0]);
      const vision::Status s = RunSaveLoop(kind, path, fds[1]);
      std::fprintf(stderr, "save loop %s: %s\n", KindName(kind), s.error().c_str());
      ::_exit(2);
    }
    ::close(fds[1]);
    pollfd p{fds[0], POLLIN, 0};
    char byte = 0;
    ready_ = pid_ > 0 && ::poll(&p, 1, 20000) == 1 && ::read(fds[0], &byte, 1) == 1;
    ::close(fds[0]);
  }
  ~Saver() { Kill(); }
  bool ready() const { return ready_; }
  // Kills it; true when SIGKILL is what ended it (it was still saving, not failed).
  bool Kill() {
    if (pid_ <= 0) return false;
    ::kill(pid_, SIGKILL);
    int status = 0;
    ::waitpid(pid_, &status, 0);
    pid_ = -1;
    return WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL;
  }

 private:
  pid_t pid_ = -1;
  bool ready_ = false;
};

struct KillOutcome {
  std::map<int, int> states;  // version (files) or state (set) found -> kills
  int temporaries = 0;        // temporary files left by saves the kill interrupted
};

// Kills a saver kKillsPerKind times at a uniformly random moment in [0, max_delay] after it is
// ready; `check` says what is on disk after each kill (an error fails the test).
template <typename Check>
KillOutcome KillRepeatedly(SavedKind kind, const fs::path& path, std::chrono::microseconds max_delay, Check check) {
  KillOutcome out;
  cv::setNumThreads(0);  // no OpenCV worker threads: a forked child has only the thread that forked
  std::mt19937 rng(20261221u + static_cast<unsigned>(kind));
  std::uniform_int_distribution<long> delay_us(0, max_delay.count());
  for (int i = 0; i < kKillsPerKind; ++i) {
    const long delay = delay_us(rng);
    Saver saver(kind, path);
    EXPECT_TRUE(saver.ready()) << "the save loop " << KindName(kind) << " did not start (kill " << i << ")";
    if (!saver.ready()) return out;
    std::this_thread::sleep_for(std::chrono::microseconds(delay));
    EXPECT_TRUE(saver.Kill()) << "the save loop " << KindName(kind) << " stopped before it was killed (see its stderr)";
    const vision::Result<int> found = check();
    EXPECT_TRUE(found.ok()) << KindName(kind) << ", kill " << i << " after " << delay << " us: " << found.error();
    if (!found.ok()) return out;
    ++out.states[found.value()];
  }
  return out;
}

std::string Describe(const KillOutcome& o) {
  std::string s;
  for (const auto& [state, n] : o.states)
    s += (s.empty() ? "" : ", ") + std::to_string(n) + " x " + std::to_string(state);
  return s + "; temporary files left: " + std::to_string(o.temporaries);
}

class SaveKillTest : public ::testing::TestWithParam<SavedKind> {};

TEST_P(SaveKillTest, EveryKillLeavesTheOldOrTheNewFileWhole) {
  const SavedKind kind = GetParam();
  test::ScratchDir dir;
  const fs::path path = dir / (std::string(KindName(kind)) + ".yaml");
  ASSERT_TRUE(SaveFileVersion(kind, path, 0).ok());
  KillOutcome o =
      KillRepeatedly(kind, path, std::chrono::milliseconds(60), [&] { return CheckFileVersion(kind, path); });
  o.temporaries = CountTemporaryFiles(dir.path());
  std::printf("%s: %d kills, versions found %s\n", KindName(kind), kKillsPerKind, Describe(o).c_str());
  // The kills must land across saves (both versions seen) and inside them (a save's temporary
  // file left behind), or the test proved nothing.
  EXPECT_GT(o.states[0], 0);
  EXPECT_GT(o.states[1], 0);
  EXPECT_GT(o.temporaries, 0);
}

INSTANTIATE_TEST_SUITE_P(Files, SaveKillTest,
                         ::testing::Values(SavedKind::kCameraFile, SavedKind::kPipelineConfig, SavedKind::kRobotConfig),
                         [](const auto& param_info) { return std::string(KindName(param_info.param)); });

TEST(SaveKillTest, EveryKillLeavesTheOldOrTheNewSampleSet) {
  test::ScratchDir dir;
  const fs::path set = dir / "set";
  ASSERT_TRUE(CreateBaseSampleSet(set).ok());
  KillOutcome o =
      KillRepeatedly(SavedKind::kSampleSet, set, std::chrono::milliseconds(150), [&] { return CheckSampleSet(set); });
  o.temporaries = CountTemporaryFiles(set) + CountTemporaryFiles(set / "crops");
  std::printf("sample_set: %d kills, states found (samples added) %s\n", kKillsPerKind, Describe(o).c_str());
  EXPECT_GT(o.states[0], 0);
  EXPECT_GT(o.states[3] + o.states[10], 0);
  EXPECT_GT(o.temporaries, 0);
}

}  // namespace
}  // namespace sv::robustness
