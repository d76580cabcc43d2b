#pragma once
// AutoCapture: when the Intrinsics panel takes a live view by itself (Qt-free, testable alone).
// Fed every live detection in turn, it says "capture" when the board has been still for a moment
// and the view is new:
//  - still: over the last `still_detections` detections, and at least the last `still_seconds`,
//    the board was found every time and its corners moved less than `still_rms_px` RMS from the
//    newest detection's (over the points common to both); a frame without the board, another
//    board or another image size starts the count again;
//  - new: it adds coverage (at least `min_new_cells` cells of the coverage grid that no captured
//    corner reached get a corner of it) or it is a new pose: ROS camera_calibration's measure of
//    it (coverage.h: the board's centre X / Y, size, skew) differs from every captured view's by
//    more than `min_pose_change` (the sum of the four differences; ROS takes a view at 0.2).
// After a capture (or any decision to capture) the count starts again, so a board held still
// where it was captured is not taken twice: it is then neither new coverage nor a new pose.
#include <optional>
#include <string>
#include <vector>

#include "calibration/board.h"
#include "calibration/coverage.h"

namespace sv::widgets {

struct AutoCaptureOptions {
  double still_rms_px = 1.5;    // the corners' largest RMS motion in the window, px; (0, 100]
  int still_detections = 4;     // consecutive detections the board must be still over; [2, 1000]
  double still_seconds = 0.5;   // and at least this long, s; [0, 60]
  double min_pose_change = 0.2; // ROS's sum of |dx| + |dy| + |dsize| + |dskew| to every captured view; [0, 4]
  int min_new_cells = 1;        // coverage cells without a corner that the view must reach; [1, 4096]
  bool Check(std::string* why = nullptr) const;
};

// What one detection led to.
struct AutoCaptureDecision {
  enum class State {
    kNoBoard,   // no board in the frame: nothing to judge
    kMoving,    // the board moves (or has not been held long enough)
    kKnown,     // still, but neither new coverage nor a new pose
    kCapture,   // still and new: take it
  };
  State state = State::kNoBoard;
  double motion_px = 0.0;      // the largest RMS motion in the window (kMoving: so far), px
  int still_count = 0;         // detections the board has been still over
  int new_cells = 0;           // coverage cells it would add
  double pose_change = 0.0;    // to the nearest captured view (ROS's measure); 4 with none captured
  bool capture() const { return state == State::kCapture; }
};

class AutoCapture {
 public:
  explicit AutoCapture(const AutoCaptureOptions& options = {});
  const AutoCaptureOptions& options() const { return options_; }
  void SetOptions(const AutoCaptureOptions& options);  // checked (contract); starts again
  void Reset();  // forgets the detections seen (the next still moment counts from now)

  // One detection at time `t_s` (monotonic seconds): `view` the board found (null: none) of
  // `board`; `coverage` of the views captured so far (coverage.h, with per_view parallel to
  // them; empty when none).
  AutoCaptureDecision Observe(const calibration::BoardView* view, double t_s, const calibration::BoardSpec& board,
                              const calibration::Coverage& coverage);
  const AutoCaptureDecision& last() const { return last_; }

  // The parts, for tests and the panel.
  // RMS of the motion of the common points of a and b (nullopt: fewer than 4 in common).
  static std::optional<double> MotionRms(const calibration::BoardView& a, const calibration::BoardView& b);
  // Cells of `coverage`'s grid without a corner that `view` has a corner in.
  static int NewCells(const calibration::BoardView& view, const calibration::Coverage& coverage);
  // ROS's distance of `view`'s pose to the nearest of the captured views (4: none captured).
  static double PoseChange(const calibration::BoardView& view, const calibration::BoardSpec& board,
                           const calibration::Coverage& coverage);

 private:
  struct Seen {
    calibration::BoardView view;
    double t_s = 0.0;
  };
  AutoCaptureOptions options_;
  std::vector<Seen> history_;  // oldest first, all of one board and image size
  std::string board_name_;
  AutoCaptureDecision last_;
};

}  // namespace sv::widgets
