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
  for (const vision::DetectionsLine& line : parsed.value()) {
    const std::string written = vision::ToJson(line.detections).Dump();
    const auto json = vision::Json::Parse(written);
    fuzz::FuzzCheck(json.ok(), "a frame written from a parsed one is not JSON: " + json.error());
    const auto again = vision::DetectionsFromJson(json.value());
    fuzz::FuzzCheck(again.ok(), "a frame written from a parsed one does not read back: " + again.error());
    fuzz::FuzzCheck(vision::ToJson(again.value()).Dump() == written,
                    "a frame written, read back and written again differs:\n" + written);
  }
  return 0;
}
