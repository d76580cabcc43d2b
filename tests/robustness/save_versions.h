#pragma once
// What the kill -9 test (save_kill_test.cpp; docs/robustness.md, "Saves that survive kill -9")
// saves and checks: two versions of each file kind, saved with the project's own save functions,
// the loop a child process runs until it is killed, and the check that what is on disk is one of
// the versions, whole.
#include <filesystem>
#include <string>

#include "calibration/ball/sample_set.h"
#include "vision/core/result.h"

namespace sv::robustness {

enum class SavedKind { kCameraFile, kPipelineConfig, kRobotConfig, kSampleSet };

// "camera", "pipeline_config", "robot_config", "sample_set".
const char* KindName(SavedKind kind);

// Saves version 0 or 1 of a file kind to `path` (camera, configs) with WriteCameraFile,
// WritePipelineConfig, WriteRobotConfig.
vision::Status SaveFileVersion(SavedKind kind, const std::filesystem::path& path, int version);

// Loads `path` with the kind's loader and says whether it is version 0 or 1, whole: the loader
// accepts it and it is byte for byte what SaveFileVersion writes. The error says what was found.
vision::Result<int> CheckFileVersion(SavedKind kind, const std::filesystem::path& path);

// The sample set: a base (two negatives) made by CreateBaseSampleSet; each step of the helper's
// loop changes it with the real SampleSet calls: when it holds samples the loop added, it deletes
// them (Delete), else it adds three negatives at once (AddMany, the harvest path; steps 0, 1 mod 4)
// or a positive (AddPositive: it and its nine augmented versions). So every state is the base plus
// nothing, plus the three negatives or plus the ten.
vision::Status CreateBaseSampleSet(const std::filesystem::path& folder);
vision::Status RunSampleSetStep(calibration::SampleSet& set, long step);

// Opens the set with SampleSet::Open, decodes every crop it lists (a negative's pixels must be the
// grey its origin names), and says which state it is: 0 the base, 3 or 10 the samples added.
vision::Result<int> CheckSampleSet(const std::filesystem::path& folder);

// Saves `kind` at `path` (a file; for the sample set, the set's folder, made by
// CreateBaseSampleSet) over and over in alternating versions, until the process is killed; writes
// one byte to `ready_fd` (then closes it) just before the first save. Returns only on a failed
// save or set, with the error.
vision::Status RunSaveLoop(SavedKind kind, const std::filesystem::path& path, int ready_fd);

// Files in `folder` (not below it) whose name starts with '.' and holds ".tmp": temporary files of
// interrupted saves.
int CountTemporaryFiles(const std::filesystem::path& folder);

}  // namespace sv::robustness
