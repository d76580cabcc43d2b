#include "calibration/ball/ball_training.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <random>
#include <set>

#include "calibration/ball/ball_augmentation.h"
#include "vision/core/check_fail.h"

namespace sv::calibration {
namespace {

using vision::BallModel;
using vision::HsvHistograms;

// Fisher-Yates with our own draws (std::shuffle's are the library's choice): the same split for
// the same seed everywhere.
template <typename T>
void Shuffle(std::vector<T>& v, uint64_t seed) {
  std::mt19937_64 rng(seed);
  for (size_t i = v.size(); i > 1; --i) std::swap(v[i - 1], v[static_cast<size_t>(rng() % i)]);
}

// The Hellinger embedding of H, S and V together: Euclidean distances there follow the
// Bhattacharyya (Hellinger) distances the colour check uses.
std::vector<double> Embed(const HsvHistograms& h) {
  std::vector<double> e;
  for (const auto* c : {&h.h, &h.s, &h.v})
    for (float x : *c) e.push_back(std::sqrt(std::max(0.f, x)));
  return e;
}

double Squared(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0;
  for (size_t i = 0; i < a.size(); ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
  return s;
}

HsvHistograms MeanOf(const std::vector<const HsvHistograms*>& members) {
  HsvHistograms m;
  auto mean = [&](std::vector<float> HsvHistograms::*c) {
    std::vector<double> sum((members.front()->*c).size(), 0.0);
    for (const HsvHistograms* h : members)
      for (size_t i = 0; i < sum.size(); ++i) sum[i] += (h->*c)[i];
    double total = 0;
    for (double x : sum) total += x;
    std::vector<float> out(sum.size(), 0.f);
    for (size_t i = 0; i < sum.size() && total > 0; ++i) out[i] = static_cast<float>(sum[i] / total);
    return out;
  };
  m.h = mean(&HsvHistograms::h);
  m.s = mean(&HsvHistograms::s);
  m.v = mean(&HsvHistograms::v);
  return m;
}

// k-means of the positives' histograms (in the Hellinger embedding; the first centre the sample
// nearest their mean, then each next the farthest from those chosen; 20 rounds): the prototypes.
std::vector<HsvHistograms> Prototypes(const std::vector<HsvHistograms>& samples, int k) {
  std::vector<std::vector<double>> e;
  for (const HsvHistograms& h : samples) e.push_back(Embed(h));
  std::vector<const HsvHistograms*> all;
  for (const HsvHistograms& h : samples) all.push_back(&h);
  std::vector<std::vector<double>> centres = {Embed(MeanOf(all))};
  size_t first = 0;
  for (size_t i = 1; i < e.size(); ++i)
    if (Squared(e[i], centres[0]) < Squared(e[first], centres[0])) first = i;
  centres = {e[first]};
  while (static_cast<int>(centres.size()) < k && centres.size() < e.size()) {
    size_t far = 0;
    double best = -1;
    for (size_t i = 0; i < e.size(); ++i) {
      double d = 1e300;
      for (const auto& c : centres) d = std::min(d, Squared(e[i], c));
      if (d > best) {
        best = d;
        far = i;
      }
    }
    centres.push_back(e[far]);
  }
  std::vector<size_t> label(e.size(), 0);
  std::vector<HsvHistograms> out;
  for (int round = 0; round < 20; ++round) {
    for (size_t i = 0; i < e.size(); ++i)
      for (size_t c = 1; c < centres.size(); ++c)
        if (Squared(e[i], centres[c]) < Squared(e[i], centres[label[i]])) label[i] = c;
    out.clear();
    for (size_t c = 0; c < centres.size(); ++c) {
      std::vector<const HsvHistograms*> members;
      for (size_t i = 0; i < e.size(); ++i)
        if (label[i] == c) members.push_back(&samples[i]);
      if (members.empty()) continue;
      out.push_back(MeanOf(members));
      centres[c] = Embed(out.back());
    }
  }
  return out;
}

}  // namespace

bool BallTrainingOptions::Check(std::string* why) const {
  std::string w;
  if (!layout.Check(&w)) return vision::CheckFail(why, "layout." + w);
  if (layout.context > SampleSet::kCropContext) return vision::CheckFail(why, "layout.context: at most the sample crops' 1.5");
  if (!cascade.Check(&w)) return vision::CheckFail(why, "cascade." + w);
  if (!colour_bins.Check(&w)) return vision::CheckFail(why, "colour." + w);
  if (!(colour_disc_fraction > 0 && colour_disc_fraction <= 1)) return vision::CheckFail(why, "colour_disc_fraction: must be in (0, 1]");
  if (colour_prototypes < 1 || colour_prototypes > 64) return vision::CheckFail(why, "colour_prototypes: must be in [1, 64]");
  if (!(colour_quantile > 0 && colour_quantile <= 1)) return vision::CheckFail(why, "colour_quantile: must be in (0, 1]");
  if (!(colour_margin >= 0 && colour_margin <= 1)) return vision::CheckFail(why, "colour_margin: must be in [0, 1]");
  if (!(test_fraction >= 0 && test_fraction <= 0.9)) return vision::CheckFail(why, "test_fraction: must be in [0, 0.9]");
  return true;
}

BallTrainingResult TrainBallCascade(const SampleSet& set, const BallTrainingOptions& o, const TrainingProgress& progress,
                                    const std::function<bool()>& cancel) {
  const auto t0 = std::chrono::steady_clock::now();
  BallTrainingResult out;
  auto finish = [&](BallTrainingResult::Status status, std::string message) {
    out.status = status;
    out.message = std::move(message);
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return out;
  };
  auto cancelled = [&] { return cancel && cancel(); };
  auto report = [&](double f, const std::string& m) {
    if (progress) progress(std::clamp(f, 0.0, 1.0), m);
  };
  std::string why;
  if (!o.Check(&why)) return finish(BallTrainingResult::Status::kFailed, "training options: " + why);
  if (set.Count(SampleLabel::kPositive) == 0 || set.Count(SampleLabel::kNegative) == 0)
    return finish(BallTrainingResult::Status::kFailed, set.folder().string() + ": needs positive and negative samples (has " +
                                                           std::to_string(set.Count(SampleLabel::kPositive)) + " and " +
                                                           std::to_string(set.Count(SampleLabel::kNegative)) + ")");

  // Held out by original: a positive's augmented versions go where it goes.
  std::vector<int> pos_groups, neg_groups;
  for (const SampleEntry& e : set.entries())
    if (!e.augmented) (e.label == SampleLabel::kPositive ? pos_groups : neg_groups).push_back(e.id);
  Shuffle(pos_groups, o.seed);
  Shuffle(neg_groups, o.seed + 1);
  std::set<int> test;
  const auto held = [&](const std::vector<int>& groups) {
    const auto n = static_cast<size_t>(std::lround(o.test_fraction * static_cast<double>(groups.size())));
    for (size_t i = 0; i < n && i < groups.size(); ++i) test.insert(groups[i]);
  };
  held(pos_groups);
  held(neg_groups);

  // Windows and their HOG features; the colour histograms of the training originals.
  const int features = o.layout.FeatureCount();
  cv::Mat train_pos(0, features, CV_32F), train_neg(0, features, CV_32F), test_pos(0, features, CV_32F), test_neg(0, features, CV_32F);
  std::vector<HsvHistograms> colours, train_neg_colour, test_neg_colour;
  std::map<int, HsvHistograms> test_pos_colour;  // held-out originals' (their versions share them)
  std::vector<int> test_pos_group;               // each held-out positive row's original
  const size_t n = set.entries().size();
  for (size_t i = 0; i < n; ++i) {
    if (i % 64 == 0) {
      if (cancelled()) return finish(BallTrainingResult::Status::kCancelled, "cancelled");
      report(0.4 * static_cast<double>(i) / n, "HOG features of the samples");
    }
    const SampleEntry& e = set.entries()[i];
    auto crop = set.LoadCrop(e);
    if (!crop) return finish(BallTrainingResult::Status::kFailed, crop.error());
    const std::vector<float> x = vision::HogFeatures(vision::WindowFromCrop(crop.value(), SampleSet::kCropContext, o.layout), o.layout);
    const cv::Mat row(1, features, CV_32F, const_cast<float*>(x.data()));
    const bool held_out = test.count(e.augmented ? e.parent : e.id) > 0;
    const bool positive = e.label == SampleLabel::kPositive;
    (positive ? (held_out ? test_pos : train_pos) : (held_out ? test_neg : train_neg)).push_back(row);
    if (positive && held_out) test_pos_group.push_back(e.augmented ? e.parent : e.id);
    if (!positive) {
      const HsvHistograms h = vision::CropHistograms(crop.value(), SampleSet::kCropContext, o.colour_disc_fraction, o.colour_bins);
      (held_out ? test_neg_colour : train_neg_colour).push_back(h);
      if (!held_out && o.augment_negatives) {
        const std::vector<AugmentedCrop> versions = AugmentBall(crop.value());
        for (size_t k = 1; k < versions.size(); ++k) {
          const std::vector<float> y = vision::HogFeatures(
              vision::WindowFromCrop(versions[k].crop, SampleSet::kCropContext, o.layout), o.layout);
          train_neg.push_back(cv::Mat(1, features, CV_32F, const_cast<float*>(y.data())));
          train_neg_colour.push_back(h);
        }
      }
    } else if (!e.augmented) {
      // Every original's (the held-out ones' for the test); the prototypes from the training ones.
      HsvHistograms h = vision::CropHistograms(crop.value(), SampleSet::kCropContext, o.colour_disc_fraction, o.colour_bins);
      if (held_out) {
        test_pos_colour[e.id] = h;
        continue;
      }
      colours.push_back(std::move(h));
    }
  }
  if (train_pos.empty() || train_neg.empty())
    return finish(BallTrainingResult::Status::kFailed, set.folder().string() + ": too few samples to hold " +
                                                           std::to_string(static_cast<int>(100 * o.test_fraction)) + " % out");

  auto model = std::make_shared<BallModel>();
  model->layout = o.layout;
  model->colour.bins = o.colour_bins;
  model->colour.disc_fraction = o.colour_disc_fraction;
  model->colour.prototypes = Prototypes(colours, o.colour_prototypes);
  std::vector<double> distances;
  for (const HsvHistograms& h : colours) distances.push_back(model->colour.Distance(h));
  std::sort(distances.begin(), distances.end());
  const auto q = static_cast<size_t>(std::ceil(o.colour_quantile * static_cast<double>(distances.size()))) - 1;
  model->colour.max_distance = std::min(1.0, distances[std::min(q, distances.size() - 1)] + o.colour_margin);

  // The cascade sees only what passes the colour check at run time: it trains on those negatives.
  const auto colour_ok = [&](const HsvHistograms& h) { return model->colour.Distance(h) <= model->colour.max_distance; };
  cv::Mat cascade_neg = train_neg;
  if (o.negatives_pass_colour) {
    cascade_neg = cv::Mat(0, features, CV_32F);
    for (int i = 0; i < train_neg.rows; ++i)
      if (colour_ok(train_neg_colour[static_cast<size_t>(i)])) cascade_neg.push_back(train_neg.row(i));
    if (cascade_neg.empty()) cascade_neg = train_neg;  // the colours alone reject every negative: train on all
  }
  report(0.4, "training the cascade");
  const CascadeTrainingResult cascade = TrainBoostedCascade(
      train_pos, cascade_neg, o.cascade, [&](double f, const std::string& m) { report(0.4 + 0.55 * f, m); }, cancel);
  if (cascade.cancelled) return finish(BallTrainingResult::Status::kCancelled, "cancelled");
  model->cascade = cascade.cascade;
  out.stages = cascade.stages;
  out.positives = train_pos.rows;
  out.negatives = train_neg.rows;
  out.test_positives = test_pos.rows;
  out.test_negatives = test_neg.rows;
  out.cascade_negatives = cascade_neg.rows;
  // The held-out samples through the model as the ball stage applies it: the colour check, then
  // the cascade; and through the cascade alone.
  int tp = 0, tp_cascade = 0, fp = 0, fp_cascade = 0;
  for (int i = 0; i < test_pos.rows; ++i) {
    const bool c = model->cascade.Classify(test_pos.ptr<float>(i)).accepted;
    tp_cascade += c;
    tp += c && colour_ok(test_pos_colour.at(test_pos_group[static_cast<size_t>(i)]));
  }
  for (int i = 0; i < test_neg.rows; ++i) {
    const bool c = model->cascade.Classify(test_neg.ptr<float>(i)).accepted;
    fp_cascade += c;
    fp += c && colour_ok(test_neg_colour[static_cast<size_t>(i)]);
  }
  if (test_pos.rows > 0) {
    out.test_tpr = static_cast<double>(tp) / test_pos.rows;
    out.test_tpr_cascade = static_cast<double>(tp_cascade) / test_pos.rows;
  }
  if (test_neg.rows > 0) {
    out.test_fpr = static_cast<double>(fp) / test_neg.rows;
    out.test_fpr_cascade = static_cast<double>(fp_cascade) / test_neg.rows;
  }
  model->description = "trained on " + set.folder().filename().string() + ": " + std::to_string(out.positives) + " positives, " +
                       std::to_string(out.negatives) + " negatives, " + std::to_string(model->cascade.WeakCount()) +
                       " weak classifiers in " + std::to_string(model->cascade.stages.size()) + " stages";
  std::string bad;
  if (!model->Check(&bad)) return finish(BallTrainingResult::Status::kFailed, "the trained model is inconsistent: " + bad);
  out.model = model;
  report(1.0, "done");
  return finish(BallTrainingResult::Status::kTrained, "");
}

}  // namespace sv::calibration
