// The pipeline config through ParsePipelineConfig (what ReadPipelineConfig and the GUI's Open use).
// A config that parses must write back to text that reads back to the same config.
#include "tests/fuzz/fuzz_support.h"
#include "vision/pipeline/pipeline_config.h"

using namespace sv;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto parsed = vision::ParsePipelineConfig(fuzz::AsText(data, size), fuzz::kInputName);
  if (!parsed) {
    fuzz::CheckOneLineError(parsed.error(), fuzz::kInputName);
    return 0;
  }
  const std::string written = vision::FormatPipelineConfig(parsed.value());
  const auto again = vision::ParsePipelineConfig(written, "written");
  fuzz::FuzzCheck(again.ok(), "the config written from a parsed one does not read back: " + again.error());
  fuzz::FuzzCheck(vision::FormatPipelineConfig(again.value()) == written,
                  "the config written, read back and written again differs");
  return 0;
}
