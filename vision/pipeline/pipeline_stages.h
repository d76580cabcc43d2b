#pragma once
// The pipeline's stage table: one row per stage, run top to bottom by Pipeline::Process, in the
// paper's order (after the HSV conversion: field boundary, ball, lines, circle, goal posts,
// obstacles). Each row names what it reads and what it writes, as Slots of the frame's state
// (the FrameContext the detectors read, the Detections reported, and the line stage's full result
// for the circle); a test checks that every slot a row reads was written by a row above it.
// Adding a detector is one row here (and its detector file).
#include <cstdint>
#include <optional>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "vision/detectors/field_boundary_detector.h"
#include "vision/detectors/field_line_detector.h"
#include "vision/percepts/detections.h"
#include "vision/percepts/frame_context.h"
#include "vision/pipeline/pipeline_config.h"

namespace sv::vision {

// What a stage reads or writes (bit flags).
enum StageSlot : uint32_t {
  kSlotFrame = 1u << 0,      // the frame: BGR image and pose (ctx.frame, ctx.projection)
  kSlotColours = 1u << 1,    // ctx.hsv, ctx.planes, ctx.green_mask, ctx.white_mask, ctx.black_mask
  kSlotField = 1u << 2,      // ctx.field_mask, ctx.field_polygon, ctx.white_relative_mask; out.field_boundary
  kSlotBalls = 1u << 3,      // ctx.balls; out.balls
  kSlotLines = 1u << 4,      // StageState::lines, ctx.field_lines_m; out.lines
  kSlotCircle = 1u << 5,     // out.centre_circle
  kSlotGoalPosts = 1u << 6,  // out.goal_posts
  kSlotObstacles = 1u << 7,  // out.obstacles
};

// One frame's state as it passes down the table.
struct StageState {
  StageState(FrameContext& c, Detections& o) : ctx(c), out(o) {}
  FrameContext& ctx;
  Detections& out;
  FieldLineResult lines;          // the line stage's full result (the circle reads its segments)
  cv::Mat* line_edges = nullptr;  // non-null with a trace: the line stage's edges go here
};

struct PipelineStage {
  const char* name;                 // as the trace and the GUI's stage chart show it
  uint32_t reads, writes;           // StageSlot flags
  double StageTimes::*time_slot;    // where its wall time is added (two rows may share one)
  void (*run)(StageState& state, const PipelineConfig& config);
};

// The table, in the order Pipeline::Process runs it.
const std::vector<PipelineStage>& PipelineStages();

// Runs the rows in table order up to and including the first that writes `slot` (the ball's
// candidates without the lines and obstacles after them: sample harvesting, model scoring). The
// frame is not checked as Pipeline::Process checks it; config.ball_model must be set when the ball
// stage runs (else it finds nothing).
Detections RunStagesUpTo(const Camera& camera, const Frame& frame, const PipelineConfig& config, uint32_t slot);

// The rows' work, exposed for tests and benchmarks that run one detector on its own:
// The first stage, shared by every detector: the frame to HSV once, its planes, and the user's
// green, white and black masks.
void PrepareColours(FrameContext& ctx, const PipelineConfig& config);
// The second: the field boundary, whose mask and polygon move into the context for the stages
// after it (the returned result keeps the detection and the hull), and the white mask relative to
// that field's brightness (RelativeWhiteOptions).
FieldBoundaryResult PrepareField(FrameContext& ctx, const PipelineConfig& config);
// The centre circle from the field-line stage's result (Algorithm 1 over the short merged lines
// and, beyond the paper, the unmerged segments, each candidate checked against the image;
// CentreCircleOptions), with eq. (2).
std::optional<CircleDetection> DetectCentreCircle(const FrameContext& ctx, const FieldLineResult& lines, const PipelineConfig& config);

}  // namespace sv::vision
