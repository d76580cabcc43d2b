#pragma once
// A ball sample set: the training data of the ball cascade, as a folder (docs/formats.md, "Ball
// sample set"):
//
//   SET/index.json         every sample: id, label, where it was cut from (source frame, box),
//                          whether it is an augmented version of another, its crop's file
//   SET/crops/000012.png   the crops (8-bit BGR PNG), one per sample
//
// A crop is a square of kCropContext times the ball's diameter around the ball's box (positives)
// or the candidate's (negatives), at the frame's resolution: the training windows (HogLayout,
// context <= kCropContext) are cut from its middle. Each original positive comes with its nine
// augmented versions (ball_augmentation.h), each a sample of its own.
//
// Every change is saved at once and atomically: crops first (each written to a temporary file and
// renamed), then the index (likewise), so a crash or power loss never leaves a half-written crop
// or index, and the index never names a crop that is not on disk. Deleting writes the index first
// and then removes the crops. Not thread-safe: one object per folder, one thread at a time (the
// GUI's Samples panel; its undo goes through Delete/Restore and Relabel).
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "vision/core/result.h"

namespace sv::calibration {

enum class SampleLabel { kPositive, kNegative };
const char* ToString(SampleLabel label);  // "positive", "negative"

// Where a sample was cut from (for the user and the index; nothing reads the source again).
struct SampleOrigin {
  std::string source;   // the frame's file (or a recording folder and frame, as text); may be empty
  int64_t frame = -1;   // the frame's index in its recording; -1 when not from a recording
};

struct SampleEntry {
  int id = 0;                                  // unique within the set, never reused
  SampleLabel label = SampleLabel::kPositive;
  SampleOrigin origin;
  cv::Rect box;                                // the ball's (or candidate's) box in the source frame, px
  bool augmented = false;                      // made from `parent` by AugmentBall
  int parent = -1;                             // the original it was made from (augmented ones), else -1
  std::string transform = "original";          // AugmentedCrop::transform
  std::string file;                            // the crop, relative to the set's folder
};

// What Delete took away (entries and their crops' pixels): Restore puts it back as it was.
struct RemovedSamples {
  std::vector<SampleEntry> entries;
  std::vector<cv::Mat> crops;  // one per entry, same order
  bool empty() const { return entries.empty(); }
};

// A new sample whose crop is already cut (CutSampleCrop), for AddMany.
struct NewSample {
  SampleLabel label = SampleLabel::kPositive;
  cv::Mat crop;
  cv::Rect box;
  SampleOrigin origin;
};

// The crop of a sample set for `box` in `frame` (BGR): the square of kCropContext times the box's
// size (the mean of its width and height) around the box's centre, the parts outside the frame
// replicating its border. A contract violation for an empty frame or box.
cv::Mat CutSampleCrop(const cv::Mat& frame, const cv::Rect& box);

class SampleSet {
 public:
  // A crop's side over the ball's diameter.
  static constexpr double kCropContext = 1.5;
  static constexpr const char* kIndexFile = "index.json";

  // An existing set (the error names the folder or the index and what is wrong).
  static vision::Result<SampleSet> Open(const std::filesystem::path& folder);
  // A new set in a folder that does not exist yet or is empty (created).
  static vision::Result<SampleSet> Create(const std::filesystem::path& folder);
  // Open when the folder holds a set, else Create.
  static vision::Result<SampleSet> OpenOrCreate(const std::filesystem::path& folder);

  const std::filesystem::path& folder() const { return folder_; }
  const std::vector<SampleEntry>& entries() const { return entries_; }  // by id
  const SampleEntry* Find(int id) const;
  // The crop's file (absolute): also the GUI's thumbnail.
  std::filesystem::path CropPath(const SampleEntry& entry) const { return folder_ / entry.file; }
  vision::Result<cv::Mat> LoadCrop(const SampleEntry& entry) const;
  int Count(SampleLabel label, bool include_augmented = true) const;
  // The augmented versions of an original, in AugmentBall's order.
  std::vector<const SampleEntry*> AugmentedOf(int id) const;

  // A positive cut from `frame` (BGR) around the ball's `box`, and its nine augmented versions;
  // saved. Returns the ten entries, the original first.
  vision::Result<std::vector<SampleEntry>> AddPositive(const cv::Mat& frame, const cv::Rect& box, const SampleOrigin& origin);
  // A negative (not augmented); saved.
  vision::Result<SampleEntry> AddNegative(const cv::Mat& frame, const cv::Rect& box, const SampleOrigin& origin);
  // Many samples at once with one index write (a harvest): positives are not augmented here (see
  // AugmentAll). Returns the new entries in order.
  vision::Result<std::vector<SampleEntry>> AddMany(const std::vector<NewSample>& samples);
  // The nine augmented versions of every original positive that has none; saved once. Returns
  // the new entries.
  vision::Result<std::vector<SampleEntry>> AugmentAll();

  // Removes samples; an original positive takes its augmented versions with it. Unknown ids are an
  // error (nothing removed). Returns what was removed, crops included, for Restore.
  vision::Result<RemovedSamples> Delete(const std::vector<int>& ids);
  // Puts removed samples back with their ids, labels and crops (the undo of Delete). An id that is
  // in use again is an error (nothing restored).
  vision::Status Restore(const RemovedSamples& removed);

  // Gives an original sample a new label. Positive to negative removes its augmented versions
  // (returned in `removed`, for Restore when undoing); negative to positive adds them (returned in
  // `added`; undo: Relabel back). The same label changes nothing. Augmented samples cannot be
  // relabelled on their own (an error: relabel their original).
  struct Relabelled {
    RemovedSamples removed;
    std::vector<SampleEntry> added;
  };
  vision::Result<Relabelled> Relabel(int id, SampleLabel label);

 private:
  explicit SampleSet(std::filesystem::path folder) : folder_(std::move(folder)) {}
  vision::Status SaveIndex() const;
  // Writes a crop for a new entry (the file name from its id); `durable`: flushed to disk at once.
  vision::Status WriteCrop(const SampleEntry& entry, const cv::Mat& crop, bool durable) const;
  SampleEntry NewEntry(SampleLabel label, const cv::Rect& box, const SampleOrigin& origin);
  std::vector<SampleEntry> AugmentedEntries(const SampleEntry& original, const cv::Mat& crop, std::vector<cv::Mat>* crops);
  void Insert(std::vector<SampleEntry> added);
  SampleEntry* Mutable(int id);

  std::filesystem::path folder_;
  std::vector<SampleEntry> entries_;
  int next_id_ = 0;
};

}  // namespace sv::calibration
