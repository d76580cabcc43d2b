// The field file (the GUI's Kinematics panel opens one) through ParseFieldFile (what ReadFieldFile
// uses). A file that parses must write back to text that reads back to the same field.
#include "tests/fuzz/fuzz_support.h"
#include "vision/geometry/field_file.h"

using namespace sv;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto parsed = vision::ParseFieldFile(fuzz::AsText(data, size), fuzz::kInputName);
  if (!parsed) {
    fuzz::CheckOneLineError(parsed.error(), fuzz::kInputName);
    return 0;
  }
  const std::string written = vision::FormatFieldFile(parsed.value());
  const auto again = vision::ParseFieldFile(written, "written");
  fuzz::FuzzCheck(again.ok(), "the field file written from a parsed one does not read back: " + again.error());
  fuzz::FuzzCheck(vision::FormatFieldFile(again.value()) == written,
                  "the field file written, read back and written again differs");
  return 0;
}
