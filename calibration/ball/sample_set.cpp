#include "calibration/ball/sample_set.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <utility>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "calibration/ball/ball_augmentation.h"
#include "vision/core/atomic_file.h"
#include "vision/core/error.h"
#include "vision/core/json.h"
#include "vision/core/whole_number.h"
#include "vision/io/image_file.h"

namespace sv::calibration {
namespace {

namespace fs = std::filesystem;
using vision::Error;
using vision::Json;
using vision::Result;
using vision::Status;

constexpr const char* kFormat = "soccer-vision-ball-samples";
constexpr int kVersion = 1;

std::string CropName(int id) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "crops/%06d.png", id);
  return buf;
}

Json EntryToJson(const SampleEntry& e) {
  Json o = Json::MakeObject();
  o.Set("id", e.id);
  o.Set("label", ToString(e.label));
  o.Set("source", e.origin.source);
  o.Set("frame", e.origin.frame);
  o.Set("box", Json(Json::Array{e.box.x, e.box.y, e.box.width, e.box.height}));
  o.Set("augmented", e.augmented);
  o.Set("parent", e.parent);
  o.Set("transform", e.transform);
  o.Set("file", e.file);
  return o;
}

Result<SampleEntry> EntryFromJson(const Json& o, const std::string& where) {
  if (!o.is_object()) return Error{where + ": expected an object"};
  auto number = [&](const char* key, double& out) -> bool {
    const Json* v = o.Find(key);
    if (!v || !v->is_number()) return false;
    out = v->as_number();
    return true;
  };
  SampleEntry e;
  double id = 0, frame = 0, parent = 0;
  if (!number("id", id) || !vision::IsWholeNumberIn(id, 0, vision::kMaxInt)) return Error{where + ".id: expected a non-negative integer"};
  e.id = static_cast<int>(id);
  const Json* label = o.Find("label");
  if (label && label->is_string() && label->as_string() == "positive") e.label = SampleLabel::kPositive;
  else if (label && label->is_string() && label->as_string() == "negative") e.label = SampleLabel::kNegative;
  else return Error{where + ".label: expected \"positive\" or \"negative\""};
  if (const Json* s = o.Find("source"); s && s->is_string()) e.origin.source = s->as_string();
  if (number("frame", frame)) {
    if (!vision::IsWholeNumberIn(frame, -1, vision::kMaxExactInteger)) return Error{where + ".frame: expected an integer, -1 or more"};
    e.origin.frame = static_cast<int64_t>(frame);
  }
  const Json* box = o.Find("box");
  if (!box || !box->is_array() || box->as_array().size() != 4) return Error{where + ".box: expected [x, y, width, height]"};
  int b[4];
  for (size_t k = 0; k < 4; ++k) {
    const Json& v = box->as_array()[k];
    if (!v.is_number() || !(std::abs(v.as_number()) <= vision::kMaxInt)) return Error{where + ".box: expected [x, y, width, height]"};
    b[k] = static_cast<int>(std::lround(v.as_number()));
  }
  e.box = cv::Rect(b[0], b[1], b[2], b[3]);
  const Json* aug = o.Find("augmented");
  if (!aug || !aug->is_bool()) return Error{where + ".augmented: expected true or false"};
  e.augmented = aug->as_bool();
  if (number("parent", parent)) {
    if (!vision::IsWholeNumberIn(parent, -1, vision::kMaxInt)) return Error{where + ".parent: expected a sample's id or -1"};
    e.parent = static_cast<int>(parent);
  }
  if (e.augmented && e.parent < 0) return Error{where + ".parent: an augmented sample needs the id of its original"};
  if (const Json* t = o.Find("transform"); t && t->is_string()) e.transform = t->as_string();
  const Json* file = o.Find("file");
  if (!file || !file->is_string() || file->as_string().empty()) return Error{where + ".file: expected the crop's file name"};
  e.file = file->as_string();
  // Inside the set's folder: Delete removes the crop a sample names.
  const fs::path crop(e.file);
  if (crop.is_absolute() || std::find(crop.begin(), crop.end(), "..") != crop.end())
    return Error{where + ".file: must be a path inside the sample set's folder, got \"" + e.file + "\""};
  return e;
}

// Written to a temporary file and renamed; not flushed (a batch flushes the file system once).
Status WriteQuickly(const fs::path& path, const std::vector<uchar>& bytes) {
  const fs::path tmp = path.parent_path() / ("." + path.filename().string() + ".tmp");
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    out.close();  // the buffer's last bytes are written here: a full disk shows only now
    if (!out) {
      const std::string why = std::strerror(errno);
      std::error_code ec;
      fs::remove(tmp, ec);
      return Error{path.string() + ": cannot write: " + why};
    }
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) return Error{path.string() + ": cannot replace: " + ec.message()};
  return vision::Ok();
}

// Flushes the file system holding `folder` (after a batch of quick writes, before the index).
Status FlushFolder(const fs::path& folder) {
  const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY);
  if (fd < 0) return Error{folder.string() + ": cannot open: " + std::strerror(errno)};
  const int r = ::syncfs(fd);
  const std::string why = r != 0 ? std::strerror(errno) : "";
  ::close(fd);
  if (r != 0) return Error{folder.string() + ": cannot flush to disk: " + why};
  return vision::Ok();
}

}  // namespace

const char* ToString(SampleLabel label) { return label == SampleLabel::kPositive ? "positive" : "negative"; }

cv::Mat CutSampleCrop(const cv::Mat& frame, const cv::Rect& box) {
  SV_REQUIRE(!frame.empty() && frame.type() == CV_8UC3, "CutSampleCrop: expected a BGR frame");
  SV_REQUIRE(box.width > 0 && box.height > 0, "CutSampleCrop: empty box");
  const double size = (box.width + box.height) / 2.0;
  const int side = std::max(3, static_cast<int>(std::lround(SampleSet::kCropContext * size)));
  const double cx = box.x + box.width / 2.0, cy = box.y + box.height / 2.0;
  const cv::Rect rect(static_cast<int>(std::lround(cx - side / 2.0)), static_cast<int>(std::lround(cy - side / 2.0)), side, side);
  const cv::Rect inside = rect & cv::Rect(0, 0, frame.cols, frame.rows);
  SV_REQUIRE(inside.area() > 0, "CutSampleCrop: the box lies outside the frame");
  cv::Mat out;
  cv::copyMakeBorder(frame(inside), out, inside.y - rect.y, rect.br().y - inside.br().y, inside.x - rect.x, rect.br().x - inside.br().x,
                     cv::BORDER_REPLICATE);
  return out;
}

Result<SampleSet> SampleSet::Open(const fs::path& folder) {
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) return Error{folder.string() + ": no such sample set (not a folder)"};
  const fs::path index = folder / kIndexFile;
  if (!fs::exists(index, ec)) return Error{folder.string() + ": not a sample set (no " + std::string(kIndexFile) + ")"};
  auto text = vision::ReadWholeFile(index);
  if (!text) return Error{text.error()};
  auto json = Json::Parse(text.value());
  if (!json) return Error{index.string() + ": " + json.error()};
  const Json& j = json.value();
  const Json* format = j.is_object() ? j.Find("format") : nullptr;
  if (!format || !format->is_string() || format->as_string() != kFormat)
    return Error{index.string() + ": not a ball sample set index (format must be \"" + std::string(kFormat) + "\")"};
  const Json* version = j.Find("version");
  if (!version || !version->is_number() || version->as_number() != kVersion)
    return Error{index.string() + ": unsupported version (this build reads version " + std::to_string(kVersion) + ")"};
  SampleSet set(folder);
  const Json* samples = j.Find("samples");
  if (!samples || !samples->is_array()) return Error{index.string() + ": samples: expected a list"};
  std::set<int> ids;
  for (size_t i = 0; i < samples->as_array().size(); ++i) {
    auto e = EntryFromJson(samples->as_array()[i], "samples[" + std::to_string(i) + "]");
    if (!e) return Error{index.string() + ": " + e.error()};
    if (!ids.insert(e->id).second) return Error{index.string() + ": samples[" + std::to_string(i) + "].id: " + std::to_string(e->id) + " appears twice"};
    if (!fs::exists(folder / e->file, ec))
      return Error{(folder / e->file).string() + ": missing (the crop of sample " + std::to_string(e->id) + " in " + index.string() + ")"};
    set.entries_.push_back(e.value());
  }
  for (const SampleEntry& e : set.entries_)
    if (e.augmented && !ids.count(e.parent))
      return Error{index.string() + ": sample " + std::to_string(e.id) + ": its original " + std::to_string(e.parent) + " is not in the set"};
  std::sort(set.entries_.begin(), set.entries_.end(), [](const SampleEntry& a, const SampleEntry& b) { return a.id < b.id; });
  const Json* next = j.Find("next_id");
  set.next_id_ = set.entries_.empty() ? 0 : set.entries_.back().id + 1;
  if (next && next->is_number()) {
    if (!vision::IsWholeNumberIn(next->as_number(), 0, vision::kMaxInt))
      return Error{index.string() + ": next_id: expected a non-negative integer"};
    set.next_id_ = std::max(set.next_id_, static_cast<int>(next->as_number()));
  }
  return set;
}

Result<SampleSet> SampleSet::Create(const fs::path& folder) {
  std::error_code ec;
  if (fs::exists(folder, ec)) {
    if (!fs::is_directory(folder, ec)) return Error{folder.string() + ": exists and is not a folder"};
    if (!fs::is_empty(folder, ec)) return Error{folder.string() + ": not empty and not a sample set (no " + std::string(kIndexFile) + ")"};
  }
  fs::create_directories(folder / "crops", ec);
  if (ec) return Error{folder.string() + ": cannot create: " + ec.message()};
  SampleSet set(folder);
  if (Status s = set.SaveIndex(); !s) return Error{s.error()};
  return set;
}

Result<SampleSet> SampleSet::OpenOrCreate(const fs::path& folder) {
  std::error_code ec;
  if (fs::exists(folder / kIndexFile, ec)) return Open(folder);
  return Create(folder);
}

SampleEntry* SampleSet::Mutable(int id) { return const_cast<SampleEntry*>(std::as_const(*this).Find(id)); }

const SampleEntry* SampleSet::Find(int id) const {
  const auto it = std::lower_bound(entries_.begin(), entries_.end(), id, [](const SampleEntry& e, int i) { return e.id < i; });
  return it != entries_.end() && it->id == id ? &*it : nullptr;
}

Result<cv::Mat> SampleSet::LoadCrop(const SampleEntry& entry) const {
  auto m = vision::ReadImageFile(CropPath(entry), cv::IMREAD_COLOR);
  if (!m) return Error{m.error() + " (the crop of sample " + std::to_string(entry.id) + ")"};
  return std::move(m).value();
}

int SampleSet::Count(SampleLabel label, bool include_augmented) const {
  return static_cast<int>(std::count_if(entries_.begin(), entries_.end(),
                                        [&](const SampleEntry& e) { return e.label == label && (include_augmented || !e.augmented); }));
}

std::vector<const SampleEntry*> SampleSet::AugmentedOf(int id) const {
  std::vector<const SampleEntry*> out;
  for (const SampleEntry& e : entries_)
    if (e.augmented && e.parent == id) out.push_back(&e);
  return out;
}

Status SampleSet::SaveIndex() const {
  std::string text = "{\"format\": \"" + std::string(kFormat) + "\", \"version\": " + std::to_string(kVersion) +
                     ", \"next_id\": " + std::to_string(next_id_) + ", \"crop_context\": " + Json(kCropContext).Dump() + ",\n \"samples\": [";
  for (size_t i = 0; i < entries_.size(); ++i) text += (i ? ",\n  " : "\n  ") + EntryToJson(entries_[i]).Dump();
  text += "\n]}\n";
  return vision::WriteFileAtomically(folder_ / kIndexFile, text);
}

Status SampleSet::WriteCrop(const SampleEntry& entry, const cv::Mat& crop, bool durable) const {
  std::vector<uchar> bytes;
  if (crop.empty() || !cv::imencode(".png", crop, bytes, {cv::IMWRITE_PNG_COMPRESSION, 1}))
    return Error{CropPath(entry).string() + ": cannot encode the crop"};
  if (durable) return vision::WriteFileAtomically(CropPath(entry), std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
  return WriteQuickly(CropPath(entry), bytes);
}

SampleEntry SampleSet::NewEntry(SampleLabel label, const cv::Rect& box, const SampleOrigin& origin) {
  SampleEntry e;
  e.id = next_id_++;
  e.label = label;
  e.box = box;
  e.origin = origin;
  e.file = CropName(e.id);
  return e;
}

std::vector<SampleEntry> SampleSet::AugmentedEntries(const SampleEntry& original, const cv::Mat& crop, std::vector<cv::Mat>* crops) {
  std::vector<SampleEntry> out;
  const std::vector<AugmentedCrop> versions = AugmentBall(crop);
  for (size_t k = 1; k < versions.size(); ++k) {  // [0] is the original itself
    SampleEntry e = NewEntry(SampleLabel::kPositive, original.box, original.origin);
    e.augmented = true;
    e.parent = original.id;
    e.transform = versions[k].transform;
    out.push_back(e);
    crops->push_back(versions[k].crop);
  }
  return out;
}

void SampleSet::Insert(std::vector<SampleEntry> added) {
  entries_.insert(entries_.end(), added.begin(), added.end());
  std::sort(entries_.begin(), entries_.end(), [](const SampleEntry& a, const SampleEntry& b) { return a.id < b.id; });
}

Result<std::vector<SampleEntry>> SampleSet::AddPositive(const cv::Mat& frame, const cv::Rect& box, const SampleOrigin& origin) {
  const cv::Mat crop = CutSampleCrop(frame, box);
  std::vector<SampleEntry> added = {NewEntry(SampleLabel::kPositive, box, origin)};
  std::vector<cv::Mat> crops = {crop};
  for (SampleEntry& e : AugmentedEntries(added.front(), crop, &crops)) added.push_back(e);
  for (size_t k = 0; k < added.size(); ++k)
    if (Status s = WriteCrop(added[k], crops[k], /*durable=*/true); !s) return Error{s.error()};
  Insert(added);
  if (Status s = SaveIndex(); !s) return Error{s.error()};
  return added;
}

Result<SampleEntry> SampleSet::AddNegative(const cv::Mat& frame, const cv::Rect& box, const SampleOrigin& origin) {
  const SampleEntry e = NewEntry(SampleLabel::kNegative, box, origin);
  if (Status s = WriteCrop(e, CutSampleCrop(frame, box), /*durable=*/true); !s) return Error{s.error()};
  Insert({e});
  if (Status s = SaveIndex(); !s) return Error{s.error()};
  return e;
}

Result<std::vector<SampleEntry>> SampleSet::AddMany(const std::vector<NewSample>& samples) {
  std::vector<SampleEntry> added;
  const int first_id = next_id_;
  // On a failure (a full disk) the set is left as it was: the crops written so far go again.
  auto undo = [&](const Status& failed) -> Error {
    std::error_code ec;
    for (int id = first_id; id < next_id_; ++id) {
      SampleEntry e;
      e.id = id;
      e.file = CropName(id);
      fs::remove(CropPath(e), ec);
    }
    entries_.erase(std::remove_if(entries_.begin(), entries_.end(), [&](const SampleEntry& e) { return e.id >= first_id; }),
                   entries_.end());
    next_id_ = first_id;
    return Error{failed.error()};
  };
  for (const NewSample& n : samples) {
    SV_REQUIRE(!n.crop.empty(), "AddMany: a sample without a crop");
    SampleEntry e = NewEntry(n.label, n.box, n.origin);
    if (Status s = WriteCrop(e, n.crop, /*durable=*/false); !s) return undo(s);
    added.push_back(e);
  }
  if (added.empty()) return added;
  if (Status s = FlushFolder(folder_); !s) return undo(s);
  Insert(added);
  if (Status s = SaveIndex(); !s) return undo(s);
  return added;
}

Result<std::vector<SampleEntry>> SampleSet::AugmentAll() {
  std::set<int> have;
  for (const SampleEntry& e : entries_)
    if (e.augmented) have.insert(e.parent);
  std::vector<SampleEntry> originals;
  for (const SampleEntry& e : entries_)
    if (e.label == SampleLabel::kPositive && !e.augmented && !have.count(e.id)) originals.push_back(e);
  std::vector<SampleEntry> added;
  for (const SampleEntry& o : originals) {
    auto crop = LoadCrop(o);
    if (!crop) return Error{crop.error()};
    std::vector<cv::Mat> crops;
    const std::vector<SampleEntry> versions = AugmentedEntries(o, crop.value(), &crops);
    for (size_t k = 0; k < versions.size(); ++k)
      if (Status s = WriteCrop(versions[k], crops[k], /*durable=*/false); !s) return Error{s.error()};
    added.insert(added.end(), versions.begin(), versions.end());
  }
  if (added.empty()) return added;
  if (Status s = FlushFolder(folder_); !s) return Error{s.error()};
  Insert(added);
  if (Status s = SaveIndex(); !s) return Error{s.error()};
  return added;
}

Result<RemovedSamples> SampleSet::Delete(const std::vector<int>& ids) {
  std::set<int> gone;
  for (int id : ids) {
    const SampleEntry* e = Find(id);
    if (!e) return Error{folder_.string() + ": no sample " + std::to_string(id)};
    gone.insert(id);
    if (!e->augmented)
      for (const SampleEntry* a : AugmentedOf(id)) gone.insert(a->id);
  }
  RemovedSamples removed;
  for (const SampleEntry& e : entries_) {
    if (!gone.count(e.id)) continue;
    auto crop = LoadCrop(e);
    if (!crop) return Error{crop.error()};
    removed.entries.push_back(e);
    removed.crops.push_back(crop.value());
  }
  const std::vector<SampleEntry> before = entries_;
  entries_.erase(std::remove_if(entries_.begin(), entries_.end(), [&](const SampleEntry& e) { return gone.count(e.id) > 0; }), entries_.end());
  if (Status s = SaveIndex(); !s) {
    entries_ = before;
    return Error{s.error()};
  }
  std::error_code ec;
  for (const SampleEntry& e : removed.entries) fs::remove(CropPath(e), ec);  // an orphan left by a failure is harmless
  return removed;
}

Status SampleSet::Restore(const RemovedSamples& removed) {
  SV_REQUIRE(removed.entries.size() == removed.crops.size(), "Restore: one crop per entry");
  for (const SampleEntry& e : removed.entries)
    if (Find(e.id)) return Error{folder_.string() + ": cannot restore sample " + std::to_string(e.id) + ": the id is in use"};
  for (size_t k = 0; k < removed.entries.size(); ++k)
    if (Status s = WriteCrop(removed.entries[k], removed.crops[k], /*durable=*/true); !s) return s;
  Insert(removed.entries);
  for (const SampleEntry& e : removed.entries) next_id_ = std::max(next_id_, e.id + 1);
  return SaveIndex();
}

Result<SampleSet::Relabelled> SampleSet::Relabel(int id, SampleLabel label) {
  const SampleEntry* e = Find(id);
  if (!e) return Error{folder_.string() + ": no sample " + std::to_string(id)};
  if (e->augmented) return Error{folder_.string() + ": sample " + std::to_string(id) + " is an augmented version of " +
                                 std::to_string(e->parent) + ": relabel its original"};
  Relabelled out;
  if (e->label == label) return out;
  if (label == SampleLabel::kNegative) {
    std::vector<int> children;
    for (const SampleEntry* a : AugmentedOf(id)) children.push_back(a->id);
    if (!children.empty()) {
      auto removed = Delete(children);
      if (!removed) return Error{removed.error()};
      out.removed = std::move(removed).value();
    }
    Mutable(id)->label = label;
    if (Status s = SaveIndex(); !s) return Error{s.error()};
    return out;
  }
  auto crop = LoadCrop(*e);
  if (!crop) return Error{crop.error()};
  SampleEntry original = *e;
  original.label = SampleLabel::kPositive;
  std::vector<cv::Mat> crops;
  out.added = AugmentedEntries(original, crop.value(), &crops);
  for (size_t k = 0; k < out.added.size(); ++k)
    if (Status s = WriteCrop(out.added[k], crops[k], /*durable=*/true); !s) return Error{s.error()};
  Mutable(id)->label = label;
  Insert(out.added);
  if (Status s = SaveIndex(); !s) return Error{s.error()};
  return out;
}

}  // namespace sv::calibration
