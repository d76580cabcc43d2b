// A ball sample set's index (SET/index.json) through SampleSet::Open on a scratch folder whose
// crops/ holds 000000.png .. 000003.png. A set that opens must list only crops inside its folder.
#include "calibration/ball/sample_set.h"
#include "tests/fuzz/fuzz_support.h"

using namespace sv;

namespace {

const std::filesystem::path& SetFolder() {
  static const std::filesystem::path folder = [] {
    const std::filesystem::path f = fuzz::ScratchFolder() / "set";
    std::filesystem::create_directories(f / "crops");
    for (const char* name : {"000000.png", "000001.png", "000002.png", "000003.png"})
      fuzz::WriteScratchFile(f / "crops" / name, "");
    return f;
  }();
  return folder;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::filesystem::path& folder = SetFolder();
  fuzz::WriteScratchFile(folder / calibration::SampleSet::kIndexFile, fuzz::AsText(data, size));
  const auto set = calibration::SampleSet::Open(folder);
  if (!set) {
    fuzz::CheckOneLineError(set.error(), folder.string());
    return 0;
  }
  const std::filesystem::path inside = std::filesystem::weakly_canonical(folder);
  for (const calibration::SampleEntry& e : set->entries()) {
    const std::filesystem::path crop = std::filesystem::weakly_canonical(set->CropPath(e));
    const auto rel = crop.lexically_relative(inside);
    fuzz::FuzzCheck(!rel.empty() && *rel.begin() != "..",
                    "sample " + std::to_string(e.id) + "'s crop is outside the set: " + e.file);
  }
  return 0;
}
