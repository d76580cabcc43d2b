// Correspondence files of kinematic calibration through ParseCorrespondences (what
// ReadCorrespondenceFile uses). A file that parses must write back to text that reads back to the
// same samples.
#include "calibration/correspondence_file.h"
#include "tests/fuzz/fuzz_support.h"

using namespace sv;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  fuzz::CheckTextRoundTrip(fuzz::AsText(data, size), calibration::ParseCorrespondences,
                           calibration::FormatCorrespondences, "the correspondences");
  return 0;
}
