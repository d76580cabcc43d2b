#pragma once
// Sample harvesting from a rendered recording (`soccer-vision-cli samples harvest`): positives
// from its ground truth (every ball of the scene that is seen well enough; its box that of the
// ball stage's candidate on it, as a user clicks one in the GUI, else the truth's), negatives from the pipeline's ball candidates (ball_candidates.h: the circles
// in the white outlines, before the colour check and the cascade) that lie on no ball. Originals
// only: SampleSet::AugmentAll adds the augmented versions.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>

#include "calibration/ball/sample_set.h"
#include "vision/core/result.h"
#include "vision/pipeline/pipeline_config.h"

namespace sv::calibration {

struct HarvestOptions {
  int every = 1;                   // every this many frames of the recording; [1, 1000]
  double min_visible = 0.6;        // positives: balls at least this visible (the truth's visible_fraction); [0, 1]
  double min_radius_px = 5;        // ...and at least this large; [1, 500]
  int max_positives = 0;           // stop adding positives after this many (0: no limit); >= 0
  int max_negatives = 0;           // ...negatives (spread over the frames: a share of each frame's); >= 0
  // Negatives: candidates whose centre is farther than this many of a ball's radii from every ball
  // in the image (nearer ones are the ball seen badly: neither label fits). [1, 10]
  double clearance = 1.5;
  // A positive's box is that of the candidate on the ball (centre within match_distance of its
  // radius, radius within match_radius of it) when there is one: what the ball stage classifies.
  // Else the truth's box. [0, 1]; [0, 1]
  double match_distance = 0.5, match_radius = 0.4;
  uint64_t seed = 1;               // which of a frame's candidates become negatives
  bool Check(std::string* why = nullptr) const;
};

struct HarvestSummary {
  int frames = 0;                  // frames looked at
  int positives = 0, negatives = 0;  // added
};

// `config` gives the colour classes and the candidates' options (its ball model is not used).
// Errors: not a rendered recording (no ground truth), an unreadable frame, a failed write.
vision::Result<HarvestSummary> HarvestBallSamples(const std::filesystem::path& recording, SampleSet& set, const vision::PipelineConfig& config,
                                                  const HarvestOptions& options,
                                                  const std::function<void(int done, int total)>& progress = {});

}  // namespace sv::calibration
