// The ball model through ParseBallModel (what ReadBallModel and --ball-model use). A model that
// parses must pass its own Check and write back to text that reads back to the same model.
#include "tests/fuzz/fuzz_support.h"
#include "vision/detectors/ball_model.h"

using namespace sv;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto parsed = vision::ParseBallModel(fuzz::AsText(data, size), fuzz::kInputName);
  if (!parsed) {
    fuzz::CheckOneLineError(parsed.error(), fuzz::kInputName);
    return 0;
  }
  std::string why;
  fuzz::FuzzCheck(parsed->Check(&why), "a parsed ball model fails its Check: " + why);
  const std::string written = vision::FormatBallModel(parsed.value());
  const auto again = vision::ParseBallModel(written, "written");
  fuzz::FuzzCheck(again.ok(), "the ball model written from a parsed one does not read back: " + again.error());
  fuzz::FuzzCheck(vision::FormatBallModel(again.value()) == written,
                  "the ball model written, read back and written again differs");
  return 0;
}
