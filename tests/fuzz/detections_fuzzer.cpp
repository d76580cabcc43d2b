// Detections files (detections.jsonl, what `evaluate` and the evaluator read) through
// ReadDetectionsJsonl on a scratch file. Every frame that parses must write back (ToJson) to a line
// that reads back to the same frame.
#include "tests/fuzz/fuzz_support.h"
#include "vision/evaluation/evaluator.h"

using namespace sv;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::filesystem::path file = fuzz::ScratchFolder() / "detections.jsonl";
  fuzz::WriteScratchFile(file, fuzz::AsText(data, size));
  const auto parsed = vision::ReadDetectionsJsonl(file);
  if (!parsed) {
    fuzz::CheckOneLineError(parsed.error(), file.string());
    return 0;
  }
  for (const vision::DetectionsLine& line : parsed.value())
    fuzz::CheckJsonRoundTrip(
        line.detections, [](const vision::Detections& d) { return vision::ToJson(d); }, vision::DetectionsFromJson,
        "a frame");
  return 0;
}
