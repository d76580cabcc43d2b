#pragma once
// Writes a rendered recording folder (docs/formats.md, "Recording folder"): the frames and
// metadata through RecordingWriter, plus ground_truth.jsonl (one FrameTruth per line, ToJson) and
// labels/field/NNNNNN.png (255 = the carpet). This is what `soccer-vision-cli synth` runs, and how
// tests and the demo get data. Per frame, the mask and the truth line are written before the frame
// itself, so every frame in metadata.jsonl has its truth even if the run is interrupted.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>

#include "vision/camera/camera.h"
#include "vision/core/result.h"
#include "vision/geometry/robot_config.h"
#include "vision/io/recording.h"
#include "vision/synth/renderer.h"
#include "vision/synth/synth_sequence.h"
#include "vision/synth/truth_builder.h"

namespace sv::vision {

// Seeds above this do not survive recording.json (JSON numbers are doubles).
inline constexpr uint64_t kMaxSynthSeed = (uint64_t{1} << 53) - 1;

struct SynthOptions {
  std::filesystem::path out;  // the recording folder; must not hold a recording yet
  int64_t frames = 40;        // [1, 1000000]
  uint64_t seed = 1;          // [0, kMaxSynthSeed]
  std::vector<Lighting> lightings{kAllLightings.begin(), kAllLightings.end()};  // equal consecutive blocks
  bool motion_blur = false;
  Variety variety = Variety::kNone;  // how far the looks vary (variety.h); written to recording.json unless kNone
  CameraModel camera = DefaultWideAngleCamera();
  bool lens_from_variety = false;    // with variety: camera is replaced by DrawLens(variety, seed) (the CLI
                                     // sets it when no --camera is given); ignored with kNone
  RobotConfig robot;  // description and offset of the camera robot
  FieldDimensions field;
  Renderer::Options renderer;
  TruthOptions truth;
  int png_compression = 1;  // zlib level of the frames and masks, [0, 9]
  bool Check(std::string* why = nullptr) const;
};

// Called after each frame with (frames done, total); return false to stop early (the recording
// then holds the frames written so far and says so in recording.json).
using SynthProgress = std::function<bool(int64_t done, int64_t total)>;

struct SynthSummary {
  int64_t frames_written = 0;
  std::vector<Lighting> lightings;  // present, in block order
  bool cancelled = false;
};

// Renders and writes the recording. Errors (the folder already holds a recording, a file cannot be
// written) name the file; a bad option is a contract violation (check SynthOptions::Check first).
Result<SynthSummary> WriteSynthRecording(const SynthOptions& options, const SynthProgress& progress = {});

}  // namespace sv::vision
