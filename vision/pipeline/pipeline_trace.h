#pragma once
// What Pipeline::Process can hand out beside its Detections, for the GUI's view modes and stage
// chart: the frame context's images as the stages left them, and each stage's time. Filled only
// when a trace is passed (Process(frame, &trace)); without one nothing of this is copied or
// computed. The images share the pipeline's per-frame buffers (cv::Mat reference counting): they
// stay valid after Process returns, and each call replaces them.
#include <string>
#include <utility>
#include <vector>

#include <opencv2/core/mat.hpp>

namespace sv::vision {

struct PipelineTrace {
  // CV_8U 0/255, the frame's size; an empty Mat where the stage that makes it did not run.
  cv::Mat green_mask;           // the user's green range
  cv::Mat white_mask;           // the user's white range
  cv::Mat white_relative_mask;  // white relative to the field's brightness (empty when it did not lower v_min)
  cv::Mat black_mask;           // the user's black range
  cv::Mat field_mask;           // inside the field boundary (empty: no field found)
  cv::Mat ball_mask;            // the ball's colour class the candidates come from (ball_colour, relative)
  cv::Mat line_edges;           // the line stage's Canny edges inside the (eroded) field, as its Hough saw
                                // them (empty without a pose or a field)
  // (stage name, wall time in ms) for every row of PipelineStages(), in table order.
  std::vector<std::pair<std::string, double>> stage_ms;
};

}  // namespace sv::vision
