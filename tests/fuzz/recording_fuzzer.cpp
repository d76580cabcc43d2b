// A recording folder's header and metadata (recording.json, metadata.jsonl) through ReadRecording
// on a scratch folder with a valid camera.yaml. The input is the header, a NUL byte, then the
// metadata (no NUL: all header, no metadata file). Every frame that reads must write back
// (ToJson) to a line that reads back the same.
#include "tests/fuzz/fuzz_support.h"
#include "vision/camera/camera.h"
#include "vision/camera/camera_file.h"
#include "vision/io/recording.h"

using namespace sv;

namespace {

const std::filesystem::path& RecordingFolder() {
  static const std::filesystem::path folder = [] {
    const std::filesystem::path f = fuzz::ScratchFolder() / "recording";
    std::filesystem::create_directories(f);
    fuzz::WriteScratchFile(f / "camera.yaml", vision::FormatOpenCvCameraFile(vision::DefaultWideAngleCamera()));
    return f;
  }();
  return folder;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::filesystem::path& folder = RecordingFolder();
  const auto [header, metadata] = fuzz::SplitAtNul(std::string_view(reinterpret_cast<const char*>(data), size));
  fuzz::WriteScratchFile(folder / "recording.json", header);
  std::error_code ec;
  if (header.size() == size)
    std::filesystem::remove(folder / "metadata.jsonl", ec);
  else
    fuzz::WriteScratchFile(folder / "metadata.jsonl", metadata);
  const auto parsed = vision::ReadRecording(folder);
  if (!parsed) {
    fuzz::CheckOneLineError(parsed.error(), folder.string());
    return 0;
  }
  for (const vision::RecordedFrame& frame : parsed->frames)
    fuzz::CheckJsonRoundTrip(
        frame, [](const vision::RecordedFrame& v) { return vision::ToJson(v); }, vision::RecordedFrameFromJson,
        "a frame");
  return 0;
}
