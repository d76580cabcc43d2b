// A rendered recording's ground truth (ground_truth.jsonl) through ReadGroundTruth on a scratch
// folder. Every frame that parses must write back (ToJson) to a line that reads back the same.
#include "tests/fuzz/fuzz_support.h"
#include "vision/synth/ground_truth.h"

using namespace sv;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::filesystem::path folder = fuzz::ScratchFolder();
  const std::filesystem::path file = folder / "ground_truth.jsonl";
  fuzz::WriteScratchFile(file, fuzz::AsText(data, size));
  const auto parsed = vision::ReadGroundTruth(folder.string());
  if (!parsed) {
    fuzz::CheckOneLineError(parsed.error(), file.string());
    return 0;
  }
  for (const vision::FrameTruth& truth : parsed.value())
    fuzz::CheckJsonRoundTrip(
        truth, [](const vision::FrameTruth& v) { return vision::ToJson(v); }, vision::FrameTruthFromJson, "a frame");
  return 0;
}
