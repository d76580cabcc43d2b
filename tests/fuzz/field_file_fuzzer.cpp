// The field file (the GUI's Kinematics panel opens one) through ParseFieldFile (what ReadFieldFile
// uses). A file that parses must write back to text that reads back to the same field.
#include "tests/fuzz/fuzz_support.h"
#include "vision/geometry/field_file.h"

using namespace sv;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  fuzz::CheckTextRoundTrip(fuzz::AsText(data, size), vision::ParseFieldFile, vision::FormatFieldFile, "the field file");
  return 0;
}
