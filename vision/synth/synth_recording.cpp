#include "vision/synth/synth_recording.h"

#include <cstdio>
#include <memory>
#include <optional>
#include <opencv2/imgcodecs.hpp>

#include "vision/core/atomic_file.h"
#include "vision/core/check_fail.h"
#include "vision/core/error.h"
#include "vision/geometry/projection.h"

namespace sv::vision {
namespace {

struct FileCloser {
  void operator()(std::FILE* f) const {
    if (f) std::fclose(f);
  }
};

}  // namespace

bool SynthOptions::Check(std::string* why) const {
  if (out.empty()) return CheckFail(why, "out: the recording folder is required");
  if (!(frames >= 1 && frames <= 1000000)) return CheckFail(why, "frames: must be in [1, 1000000]");
  if (seed > kMaxSynthSeed) return CheckFail(why, "seed: must be in [0, 2^53 - 1]");
  if (!(png_compression >= 0 && png_compression <= 9)) return CheckFail(why, "png_compression: must be in [0, 9]");
  std::string w;
  if (!robot.description.Check(&w)) return CheckFail(why, "robot." + w);
  if (!renderer.Check(&w)) return CheckFail(why, "renderer." + w);
  if (!truth.Check(&w)) return CheckFail(why, "truth." + w);
  SynthSequenceOptions seq;
  seq.frames = frames;
  seq.lightings = lightings;
  seq.field = field;
  return seq.Check(why);
}

Result<SynthSummary> WriteSynthRecording(const SynthOptions& o, const SynthProgress& progress) {
  std::string why;
  SV_REQUIRE(o.Check(&why), why);
  SynthSequenceOptions so;
  so.frames = o.frames;
  so.seed = o.seed;
  so.lightings = o.lightings;
  so.motion_blur = o.motion_blur;
  so.variety = o.variety;
  so.field = o.field;
  so.robot = o.robot.description;
  so.offset = o.robot.offset;
  SynthSequence sequence(so);

  RecordingHeader header;
  header.frames = static_cast<int>(o.frames);
  header.source = "synth";
  header.seed = o.seed;
  SynthSummary summary;
  summary.lightings = sequence.LightingsPresent();
  for (const Lighting l : summary.lightings) header.lightings.push_back(ToString(l));
  const bool vary = o.variety != Variety::kNone;
  CameraModel camera_model = o.camera;
  if (vary) {
    header.variety = ToString(o.variety);
    if (o.lens_from_variety) {
      VarietyLens lens = DrawLens(o.variety, o.seed);
      header.lens = lens.name;
      camera_model = std::move(lens.camera);
    }
  }
  auto writer = RecordingWriter::Create(o.out, camera_model, o.robot, header);
  if (!writer) return writer.failure();

  std::error_code ec;
  const std::filesystem::path labels = o.out / "labels" / "field";
  std::filesystem::create_directories(labels, ec);
  if (ec) return Error{labels.string() + ": cannot create the folder: " + ec.message()};
  const std::filesystem::path truth_path = o.out / "ground_truth.jsonl";
  std::unique_ptr<std::FILE, FileCloser> truth_file(std::fopen(truth_path.c_str(), "wb"));
  if (!truth_file) return Error{truth_path.string() + ": cannot create"};

  const Camera camera(camera_model);
  // One renderer per carpet (its field raster); without variety there is one carpet, block 0.
  std::optional<Renderer> renderer;
  int64_t renderer_block = -1;
  for (int64_t i = 0; i < o.frames; ++i) {
    const SynthFrameSpec spec = sequence.Frame(i);
    if (!renderer || spec.carpet_block != renderer_block) {
      Renderer::Options ro = o.renderer;
      if (vary) spec.carpet.ApplyTo(ro.field_raster);
      renderer.emplace(camera, spec.scene->field, ro);
      renderer_block = spec.carpet_block;
    }
    const RenderOutput image = renderer->Render(*spec.scene, spec.field_from_camera, spec.illumination, spec.own_body);
    const Projection projection(camera, spec.ego_from_camera);
    FrameTruth truth = BuildFrameTruth(*spec.scene, projection, spec.robot_pose, image, o.truth);
    truth.index = i;
    truth.lighting = ToString(spec.lighting);
    truth.field_boundary.mask_file = "labels/field/" + FrameStem(i) + ".png";

    std::vector<uchar> png;
    if (!cv::imencode(".png", image.field_mask, png, {cv::IMWRITE_PNG_COMPRESSION, o.png_compression}))
      return Error{(o.out / truth.field_boundary.mask_file).string() + ": cannot encode the mask as PNG"};
    if (Status s = WriteFileAtomically(o.out / truth.field_boundary.mask_file,
                                       std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
        !s)
      return s.failure();
    const std::string line = ToJson(truth).Dump() + "\n";
    if (std::fwrite(line.data(), 1, line.size(), truth_file.get()) != line.size() || std::fflush(truth_file.get()) != 0)
      return Error{truth_path.string() + ": cannot write (disk full?)"};

    RecordedFrame meta;
    meta.stamp_s = spec.stamp_s;
    meta.lighting = ToString(spec.lighting);
    meta.motion_blur = spec.motion_blur;
    meta.robot_pose = spec.robot_pose;
    meta.kinematics = spec.kinematics;
    meta.ego_from_torso = spec.ego_from_torso;
    meta.ego_from_camera = spec.ego_from_camera;
    if (Status s = writer.value()->Append(image.bgr, meta, o.png_compression); !s) return s.failure();
    summary.frames_written = i + 1;
    if (progress && !progress(i + 1, o.frames) && i + 1 < o.frames) {
      summary.cancelled = true;
      break;
    }
  }
  if (Status s = writer.value()->Finish(); !s) return s.failure();
  return summary;
}

}  // namespace sv::vision
