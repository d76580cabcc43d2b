#pragma once
// The input of automatic kinematic calibration (line_calibration.h) from a recording: the frames
// whose robot pose on the field and kinematics are known, each with the field-line segments the
// pipeline's line detector checked in it (before merging: the Hough segments that passed the
// colour tests). What `calibrate-lines` and the GUI's "From field lines" both run.
#include <cstdint>
#include <string>
#include <vector>

#include "calibration/job_callbacks.h"
#include "calibration/line_calibration.h"
#include "vision/core/result.h"
#include "vision/geometry/kinematics.h"
#include "vision/io/recording.h"
#include "vision/pipeline/pipeline_config.h"

namespace sv::calibration {

struct RecordingLineFrames {
  std::vector<LineFrame> frames;
  int without_pose = 0;               // frames in the range without a field pose or kinematics
  std::vector<std::string> problems;  // frames skipped for another reason ("frames/000003.png: cannot read the image")
};

// Frames [first, first + count) of the recording (by index). T_torso_camera comes from `robot`
// and each frame's head angles (the nominal chain, as the calibration wants it). Progress is
// reported per frame ("detecting lines"); a cancelled job is an error with kCancelledMessage.
// No usable frame is an error naming the folder.
vision::Result<RecordingLineFrames> LineFramesFromRecording(const vision::Recording& recording,
                                                            const vision::RobotDescription& robot,
                                                            const vision::PipelineConfig& config, int64_t first = 0,
                                                            int64_t count = INT64_MAX,
                                                            const JobCallbacks& callbacks = {});

}  // namespace sv::calibration
