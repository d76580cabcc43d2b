// samples: the ball's training samples (calibration/ball/sample_set.h; docs/formats.md, "Ball
// sample set"): harvest them from a rendered recording, add the augmented versions, show one
// sample's ten, list a set.
#include <algorithm>
#include <optional>
#include <ostream>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "app/cli/cli_common.h"
#include "app/cli/commands.h"
#include "app/cli/staged_folder.h"
#include "calibration/ball/ball_augmentation.h"
#include "calibration/ball/ball_harvest.h"
#include "calibration/ball/sample_set.h"
#include "vision/core/atomic_file.h"

namespace sv::app {
namespace {

using calibration::SampleLabel;
using calibration::SampleSet;

constexpr const char* kUsage =
    "usage: soccer-vision-cli samples harvest DIR --out SET [options]   positives from DIR's ground truth, negatives from its\n"
    "                                                                 ball candidates that are no ball (DIR: a rendered recording)\n"
    "       soccer-vision-cli samples augment SET                      the nine augmented versions of every positive without them\n"
    "       soccer-vision-cli samples preview SET ID --out PNG         sample ID's ten (the original and nine augmented), in a row\n"
    "       soccer-vision-cli samples list SET [--json]                counts, and each sample with its label and crop\n"
    "(samples harvest --help etc. for the options)\n";

SampleSet OpenSet(const std::string& command, const std::string& folder) {
  auto set = SampleSet::Open(folder);
  if (!set) throw UsageError(command + ": " + set.error());
  return std::move(set).value();
}

int Harvest(const Argv& argv, std::ostream& out, std::ostream& err) {
  CliArgs args("samples harvest",
               {{"--out", "SET", "the sample set to add to (created when missing); required"},
                {"--every", "N", "every Nth frame (default 1)"},
                {"--max-positives", "N", "at most N positives (default: no limit)"},
                {"--max-negatives", "N", "at most N negatives, spread over the frames (default: no limit)"},
                {"--min-visible", "F", "positives: balls at least this visible, 0..1 (default 0.6)"},
                {"--seed", "S", "which candidates of a frame become negatives (default 1)"},
                {"--config", "FILE", "pipeline config (colour classes, the candidates' options); default: built-in"},
                {"--quiet", "", "no progress on stderr"}},
               "DIR");
  if (!args.ParseOrHelp(argv, out)) return 0;
  if (args.positionals().size() != 1) throw UsageError("samples harvest: expected one recording folder DIR (see --help)");
  const std::string folder = args.Required("--out");
  calibration::HarvestOptions o;
  o.every = args.Integer("--every", 1, 1, 1000);
  o.max_positives = args.Integer("--max-positives", 0, 0, 100000000);
  o.max_negatives = args.Integer("--max-negatives", 0, 0, 100000000);
  o.min_visible = args.Number("--min-visible", o.min_visible, 0, 1);
  o.seed = static_cast<uint64_t>(args.Integer("--seed", 1, 0, 2147483647));
  vision::PipelineConfig config;
  if (const auto path = args.Value("--config")) {
    auto read = vision::ReadPipelineConfig(*path);
    if (!read) throw UsageError("samples harvest: " + read.error());
    config = read.value();
  }
  // A new set is made in a folder beside and moved into place when the harvest is done, so a
  // failed harvest leaves none; an existing one takes the samples all at once at the end, and a
  // failure there leaves it as it was (SampleSet::AddMany).
  std::error_code ec;
  std::optional<StagedFolder> staged;
  if (!std::filesystem::exists(folder, ec)) staged.emplace(folder, "samples harvest");
  auto set = SampleSet::OpenOrCreate(staged ? staged->path() : std::filesystem::path(folder));
  if (!set) throw UsageError("samples harvest: --out: " + (staged ? staged->InTermsOfTarget(set.error()) : set.error()));
  const bool quiet = args.Flag("--quiet");
  bool progress_shown = false;
  auto summary = calibration::HarvestBallSamples(args.positionals()[0], set.value(), config, o, [&](int done, int total) {
    if (quiet || (done % 20 != 0 && done != total)) return;
    err << "\rsamples harvest: frame " << done << " of " << total << std::flush;
    progress_shown = true;
  });
  if (!summary) {
    if (progress_shown) err << "\r\x1b[K" << std::flush;  // the error line takes the progress line's place
    throw UsageError("samples harvest: " + (staged ? staged->InTermsOfTarget(summary.error()) : summary.error()));
  }
  if (progress_shown) err << "\n";
  if (staged) staged->Commit();
  out << "harvested " << summary->positives << " positives and " << summary->negatives << " negatives from " << summary->frames
      << " frames of " << args.positionals()[0] << " into " << folder << " (now " << set->Count(SampleLabel::kPositive, false)
      << " positives, " << set->Count(SampleLabel::kPositive) - set->Count(SampleLabel::kPositive, false) << " augmented, "
      << set->Count(SampleLabel::kNegative) << " negatives)\n";
  return 0;
}

int Augment(const Argv& argv, std::ostream& out) {
  CliArgs args("samples augment", {}, "SET");
  if (!args.ParseOrHelp(argv, out)) return 0;
  if (args.positionals().size() != 1) throw UsageError("samples augment: expected one sample set SET");
  SampleSet set = OpenSet("samples augment", args.positionals()[0]);
  auto added = set.AugmentAll();
  if (!added) throw UsageError("samples augment: " + added.error());
  out << "added " << added->size() << " augmented positives (" << added->size() / (calibration::kAugmentedCount - 1)
      << " originals x " << calibration::kAugmentedCount - 1 << ") to " << args.positionals()[0] << "\n";
  return 0;
}

int Preview(const Argv& argv, std::ostream& out) {
  CliArgs args("samples preview", {{"--out", "PNG", "the image to write; required"}, {"--size", "PX", "each sample's side (default 96)"}},
               "SET ID");
  if (!args.ParseOrHelp(argv, out)) return 0;
  if (args.positionals().size() != 2) throw UsageError("samples preview: expected a sample set SET and a sample ID");
  const std::string png = args.Required("--out");
  const int size = args.Integer("--size", 96, 16, 512);
  SampleSet set = OpenSet("samples preview", args.positionals()[0]);
  int id = -1;
  try {
    size_t used = 0;
    id = std::stoi(args.positionals()[1], &used);
    if (used != args.positionals()[1].size()) id = -1;
  } catch (const std::exception&) {
    id = -1;
  }
  const calibration::SampleEntry* e = id >= 0 ? set.Find(id) : nullptr;
  if (!e) throw UsageError("samples preview: " + args.positionals()[0] + ": no sample " + args.positionals()[1]);
  if (e->augmented) e = set.Find(e->parent);
  auto crop = set.LoadCrop(*e);
  if (!crop) throw UsageError("samples preview: " + crop.error());
  // The stored versions when there are, else made now (a negative, or a positive not augmented yet).
  std::vector<cv::Mat> tiles;
  const auto stored = set.AugmentedOf(e->id);
  if (stored.size() + 1 == static_cast<size_t>(calibration::kAugmentedCount)) {
    tiles.push_back(crop.value());
    for (const calibration::SampleEntry* a : stored) {
      auto c = set.LoadCrop(*a);
      if (!c) throw UsageError("samples preview: " + c.error());
      tiles.push_back(c.value());
    }
  } else {
    for (const calibration::AugmentedCrop& a : calibration::AugmentBall(crop.value())) tiles.push_back(a.crop);
  }
  cv::Mat strip(size, size * static_cast<int>(tiles.size()), CV_8UC3, cv::Scalar(0, 0, 0));
  for (size_t k = 0; k < tiles.size(); ++k) {
    cv::Mat t;
    cv::resize(tiles[k], t, cv::Size(size, size), 0, 0, cv::INTER_NEAREST);
    t.copyTo(strip(cv::Rect(static_cast<int>(k) * size, 0, size, size)));
  }
  std::vector<uchar> bytes;
  cv::imencode(".png", strip, bytes);
  if (vision::Status s = vision::WriteFileAtomically(png, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size())); !s)
    throw UsageError("samples preview: --out: " + s.error());
  out << "wrote sample " << e->id << " (" << calibration::ToString(e->label) << ") and its " << tiles.size() - 1 << " versions to " << png
      << "\n";
  return 0;
}

int List(const Argv& argv, std::ostream& out) {
  CliArgs args("samples list", {{"--json", "", "one JSON object: counts and every sample"}}, "SET");
  if (!args.ParseOrHelp(argv, out)) return 0;
  if (args.positionals().size() != 1) throw UsageError("samples list: expected one sample set SET");
  const SampleSet set = OpenSet("samples list", args.positionals()[0]);
  const int pos = set.Count(SampleLabel::kPositive, false), all_pos = set.Count(SampleLabel::kPositive);
  const int neg = set.Count(SampleLabel::kNegative);
  if (args.Flag("--json")) {
    vision::Json j = vision::Json::MakeObject();
    j.Set("positives", pos);
    j.Set("augmented", all_pos - pos);
    j.Set("negatives", neg);
    vision::Json list = vision::Json::MakeArray();
    for (const calibration::SampleEntry& e : set.entries()) {
      vision::Json o = vision::Json::MakeObject();
      o.Set("id", e.id);
      o.Set("label", calibration::ToString(e.label));
      o.Set("augmented", e.augmented);
      o.Set("transform", e.transform);
      o.Set("file", e.file);
      list.Push(o);
    }
    j.Set("samples", list);
    out << j.Dump() << "\n";
    return 0;
  }
  out << args.positionals()[0] << ": " << pos << " positives (" << all_pos - pos << " augmented versions), " << neg << " negatives\n";
  return 0;
}

}  // namespace

int RunSamples(const Argv& argv, std::ostream& out, std::ostream& err) {
  if (argv.empty()) throw UsageError("samples: expected harvest, augment, preview or list (see samples --help)");
  if (argv[0] == "--help" || argv[0] == "-h") {
    out << kUsage;
    return 0;
  }
  const Argv rest(argv.begin() + 1, argv.end());
  if (argv[0] == "harvest") return Harvest(rest, out, err);
  if (argv[0] == "augment") return Augment(rest, out);
  if (argv[0] == "preview") return Preview(rest, out);
  if (argv[0] == "list") return List(rest, out);
  throw UsageError("samples: unknown subcommand '" + argv[0] + "' (expected harvest, augment, preview or list)");
}

}  // namespace sv::app
