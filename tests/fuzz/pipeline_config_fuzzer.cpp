// The pipeline config through ParsePipelineConfig (what ReadPipelineConfig and the GUI's Open use).
// A config that parses must write back to text that reads back to the same config.
#include "tests/fuzz/fuzz_support.h"
#include "vision/pipeline/pipeline_config.h"

using namespace sv;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto parse = [](const std::string& text, const std::string& name) {
    return vision::ParsePipelineConfig(text, name);
  };
  fuzz::CheckTextRoundTrip(fuzz::AsText(data, size), parse, vision::FormatPipelineConfig, "the config");
  return 0;
}
