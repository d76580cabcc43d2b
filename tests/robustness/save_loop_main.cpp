// sv_save_loop KIND PATH: saves KIND (camera, pipeline_config, robot_config: the file PATH;
// sample_set: the set in folder PATH, made beforehand by CreateBaseSampleSet) over and over, in
// alternating versions, with the project's own save functions, until it is killed. Prints "ready"
// on stdout once it is about to save for the first time. The kill -9 test (save_kill_test.cpp)
// runs it. Exit code 2 on bad arguments or a failed save.
#include <cstdio>
#include <optional>

#include "tests/robustness/save_versions.h"

int main(int argc, char** argv) {
  using namespace sv::robustness;
  SavedKind kind;
  if (argc != 3 || !KindFromName(argv[1], &kind)) {
    std::fprintf(stderr, "usage: sv_save_loop camera|pipeline_config|robot_config|sample_set PATH\n");
    return 2;
  }
  const std::filesystem::path path = argv[2];
  std::optional<sv::calibration::SampleSet> set;
  if (kind == SavedKind::kSampleSet) {
    auto opened = sv::calibration::SampleSet::Open(path);
    if (!opened) {
      std::fprintf(stderr, "sv_save_loop: %s\n", opened.error().c_str());
      return 2;
    }
    set = std::move(opened).value();
  }
  std::printf("ready\n");
  std::fflush(stdout);
  for (long step = 0;; ++step) {
    const sv::vision::Status s = set ? RunSampleSetStep(*set, step) : SaveFileVersion(kind, path, static_cast<int>(step % 2));
    if (!s) {
      std::fprintf(stderr, "sv_save_loop: %s\n", s.error().c_str());
      return 2;
    }
  }
}
