// The ball model through ParseBallModel (what ReadBallModel and --ball-model use). A model that
// parses must pass its own Check and write back to text that reads back to the same model.
#include "tests/fuzz/fuzz_support.h"
#include "vision/detectors/ball_model.h"

using namespace sv;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto model = fuzz::CheckTextRoundTrip(fuzz::AsText(data, size), vision::ParseBallModel, vision::FormatBallModel,
                                              "the ball model");
  std::string why;
  if (model) fuzz::FuzzCheck(model->Check(&why), "a parsed ball model fails its Check: " + why);
  return 0;
}
