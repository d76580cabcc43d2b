// Correspondence files of kinematic calibration through ParseCorrespondences (what
// ReadCorrespondenceFile uses). A file that parses must write back to text that reads back to the
// same samples.
#include "calibration/correspondence_file.h"
#include "tests/fuzz/fuzz_support.h"

using namespace sv;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto parsed = calibration::ParseCorrespondences(fuzz::AsText(data, size), fuzz::kInputName);
  if (!parsed) {
    fuzz::CheckOneLineError(parsed.error(), fuzz::kInputName);
    return 0;
  }
  const std::string written = calibration::FormatCorrespondences(parsed.value());
  const auto again = calibration::ParseCorrespondences(written, "written");
  fuzz::FuzzCheck(again.ok(), "the correspondences written from parsed ones do not read back: " + again.error());
  fuzz::FuzzCheck(calibration::FormatCorrespondences(again.value()) == written,
                  "the correspondences written, read back and written again differ:\n" + written);
  return 0;
}
