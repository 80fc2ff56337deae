// Measuring table-image object recognition (object_evaluation.hpp).
#include "werkbank/eval/object_evaluation.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <set>
#include <sstream>

namespace werkbank::eval {
namespace {

double share(int a, int b) { return b > 0 ? static_cast<double>(a) / b : 0.0; }

std::string fixed3(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  return buf;
}

}  // namespace

void ObjectScores::add(const std::vector<perception::LabelledObject>& truth,
                       const std::vector<perception::ObjectHypothesis>& detections) {
  struct Pair {
    double iou;
    std::size_t t, d;
  };
  std::vector<Pair> pairs;
  for (std::size_t t = 0; t < truth.size(); ++t)
    for (std::size_t d = 0; d < detections.size(); ++d)
      if (const double v = perception::box_iou(truth[t].box, detections[d].box); v >= 0.5)
        pairs.push_back({v, t, d});
  std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) { return a.iou > b.iou; });
  std::vector<int> truth_match(truth.size(), -1), det_match(detections.size(), -1);
  for (const auto& p : pairs)
    if (truth_match[p.t] < 0 && det_match[p.d] < 0) {
      truth_match[p.t] = static_cast<int>(p.d);
      det_match[p.d] = static_cast<int>(p.t);
    }
  for (std::size_t t = 0; t < truth.size(); ++t) {
    const auto& o = truth[t];
    if (o.difficult) continue;
    auto& c = classes_[o.type + " " + o.colour];
    ++c.objects;
    ++objects_;
    if (truth_match[t] < 0) continue;
    const auto& d = detections[static_cast<std::size_t>(truth_match[t])];
    ++c.found;
    ++matched_;
    const bool type = d.type == o.type, colour = d.colour == o.colour;
    c.type_right += type;
    c.colour_right += colour;
    c.both_right += type && colour;
    type_right_ += type;
    colour_right_ += colour;
    both_right_ += type && colour;
    ++confusion_[o.type][d.type];
  }
  for (std::size_t d = 0; d < detections.size(); ++d) {
    const int t = det_match[d];
    if (t >= 0 && truth[static_cast<std::size_t>(t)].difficult) continue;
    auto& c = classes_[detections[d].type + " " + detections[d].colour];
    ++c.detections;
    ++detections_;
    if (t >= 0 && truth[static_cast<std::size_t>(t)].type == detections[d].type &&
        truth[static_cast<std::size_t>(t)].colour == detections[d].colour)
      ++c.detections_right;
  }
}

void ObjectScores::merge(const ObjectScores& o) {
  objects_ += o.objects_;
  detections_ += o.detections_;
  matched_ += o.matched_;
  type_right_ += o.type_right_;
  colour_right_ += o.colour_right_;
  both_right_ += o.both_right_;
  for (const auto& [name, c] : o.classes_) {
    auto& m = classes_[name];
    m.objects += c.objects;
    m.found += c.found;
    m.type_right += c.type_right;
    m.colour_right += c.colour_right;
    m.both_right += c.both_right;
    m.detections += c.detections;
    m.detections_right += c.detections_right;
  }
  for (const auto& [t, row] : o.confusion_)
    for (const auto& [d, n] : row) confusion_[t][d] += n;
}

double ObjectScores::precision() const { return share(matched_, detections_); }
double ObjectScores::recall() const { return share(matched_, objects_); }
double ObjectScores::accuracy() const { return share(both_right_, matched_); }
double ObjectScores::type_accuracy() const { return share(type_right_, matched_); }
double ObjectScores::colour_accuracy() const { return share(colour_right_, matched_); }

std::string format_object_scores(const ObjectScores& s, const std::string& title, bool confusion) {
  std::ostringstream out;
  char line[256];
  out << title << "\n";
  std::snprintf(line, sizeof line, "%-22s %7s %7s %7s %9s %9s %10s %10s\n", "class", "objects",
                "found", "recall", "type acc", "colour acc", "detections", "precision");
  out << line;
  for (const auto& [name, c] : s.classes()) {
    std::snprintf(line, sizeof line, "%-22s %7d %7d %7s %9s %9s %10d %10s\n", name.c_str(),
                  c.objects, c.found, fixed3(share(c.found, c.objects)).c_str(),
                  fixed3(share(c.type_right, c.found)).c_str(),
                  fixed3(share(c.colour_right, c.found)).c_str(), c.detections,
                  fixed3(share(c.detections_right, c.detections)).c_str());
    out << line;
  }
  if (confusion && !s.confusion().empty()) {
    std::set<std::string> detected;
    for (const auto& [t, row] : s.confusion())
      for (const auto& [d, n] : row) detected.insert(d);
    out << "type confusion (rows: truth, columns: detected, matched objects)\n";
    std::snprintf(line, sizeof line, "%-14s", "");
    out << line;
    for (const auto& d : detected) {
      std::snprintf(line, sizeof line, " %12s", d.c_str());
      out << line;
    }
    out << "\n";
    for (const auto& [t, row] : s.confusion()) {
      std::snprintf(line, sizeof line, "%-14s", t.c_str());
      out << line;
      for (const auto& d : detected) {
        const auto it = row.find(d);
        std::snprintf(line, sizeof line, " %12d", it == row.end() ? 0 : it->second);
        out << line;
      }
      out << "\n";
    }
  }
  out << "objects: " << s.objects() << ", detections: " << s.detections()
      << ", matched: " << s.matched() << "\n";
  out << "precision: " << fixed3(s.precision()) << "\nrecall: " << fixed3(s.recall())
      << "\naccuracy: " << fixed3(s.accuracy()) << "\ntype accuracy: " << fixed3(s.type_accuracy())
      << "\ncolour accuracy: " << fixed3(s.colour_accuracy()) << "\n";
  return out.str();
}

std::vector<int> fold_of_images(const std::vector<perception::LabelledImage>& images, int folds) {
  std::vector<std::string> groups;
  std::vector<int> out;
  for (const auto& li : images) {
    const std::string stem = li.image.stem().string();
    const std::string g = stem.size() > 13 ? stem.substr(0, 13) : stem;
    auto it = std::find(groups.begin(), groups.end(), g);
    if (it == groups.end()) {
      groups.push_back(g);
      it = groups.end() - 1;
    }
    out.push_back(static_cast<int>(it - groups.begin()) % std::max(1, folds));
  }
  return out;
}

ObjectEvaluationRun evaluate_objects(const perception::ObjectRecogniser& recogniser,
                                     const std::vector<perception::LabelledImage>& images,
                                     const EvaluationProgress& progress,
                                     const DetectionSink& sink) {
  ObjectEvaluationRun run;
  using clock = std::chrono::steady_clock;
  double ms_r = 0, ms_b = 0;
  for (std::size_t i = 0; i < images.size(); ++i) {
    const cv::Mat bgr = perception::read_image_as_stored(images[i].image);
    if (bgr.empty()) continue;
    auto t0 = clock::now();
    const auto found = recogniser.recognise(bgr);
    auto t1 = clock::now();
    const auto base = recogniser.recognise_baseline(bgr);
    auto t2 = clock::now();
    ms_r += std::chrono::duration<double, std::milli>(t1 - t0).count();
    ms_b += std::chrono::duration<double, std::milli>(t2 - t1).count();
    run.recogniser.add(images[i].objects, found);
    run.baseline.add(images[i].objects, base);
    if (sink) sink(images[i], bgr, found);
    ++run.images;
    if (progress) progress("evaluating", static_cast<int>(i) + 1, static_cast<int>(images.size()));
  }
  if (run.images > 0) {
    run.recogniser_ms = ms_r / run.images;
    run.baseline_ms = ms_b / run.images;
  }
  return run;
}

namespace {

// Train on `train` with `options`, score `test` into `total` (and the sink).
Status train_and_score(const std::vector<perception::LabelledImage>& train,
                       const std::vector<perception::LabelledImage>& test,
                       const perception::ObjectRecogniserOptions& options, const std::string& what,
                       const EvaluationProgress& progress, const DetectionSink& sink,
                       ObjectEvaluationRun& total, double& ms_r, double& ms_b) {
  auto model = perception::ObjectRecogniser::train(train, options, [&](int d, int n) {
    if (progress) progress(what + " training", d, n);
  });
  if (!model) return Error{what + ": " + model.error().message};
  const auto run = evaluate_objects(
      *model, test,
      [&](const std::string&, int d, int n) {
        if (progress) progress(what + " testing", d, n);
      },
      sink);
  total.recogniser.merge(run.recogniser);
  total.baseline.merge(run.baseline);
  ms_r += run.recogniser_ms * run.images;
  ms_b += run.baseline_ms * run.images;
  total.images += run.images;
  return ok_status();
}

std::pair<std::vector<perception::LabelledImage>, std::vector<perception::LabelledImage>> split(
    const std::vector<perception::LabelledImage>& images, const std::vector<int>& fold, int k) {
  std::pair<std::vector<perception::LabelledImage>, std::vector<perception::LabelledImage>> out;
  for (std::size_t i = 0; i < images.size(); ++i)
    (fold[i] == k ? out.second : out.first).push_back(images[i]);
  return out;
}

}  // namespace

Result<ObjectEvaluationRun> cross_validate_objects(
    const std::vector<perception::LabelledImage>& images, int folds,
    const std::vector<perception::ObjectRecogniserOptions>& candidates,
    const EvaluationProgress& progress, const DetectionSink& sink) {
  if (folds < 2)
    return Error{"cross-validation needs at least 2 folds, got " + std::to_string(folds)};
  if (candidates.empty()) return Error{"cross-validation needs at least one set of options"};
  const auto fold = fold_of_images(images, folds);
  ObjectEvaluationRun total;
  double ms_r = 0, ms_b = 0;
  for (int k = 0; k < folds; ++k) {
    const auto [train, test] = split(images, fold, k);
    if (train.empty() || test.empty()) continue;
    const std::string what = "fold " + std::to_string(k + 1) + "/" + std::to_string(folds);
    std::size_t best = 0;
    if (candidates.size() > 1) {
      // The nested split: the training folds' images only.
      const auto inner_fold = fold_of_images(train, kInnerFolds);
      std::vector<double> accuracy;
      for (std::size_t c = 0; c < candidates.size(); ++c) {
        ObjectEvaluationRun inner;
        double unused_r = 0, unused_b = 0;
        for (int j = 0; j < kInnerFolds; ++j) {
          const auto [inner_train, inner_test] = split(train, inner_fold, j);
          if (inner_train.empty() || inner_test.empty()) continue;
          const std::string inner_what = what + " candidate " + std::to_string(c + 1) + " inner " +
                                         std::to_string(j + 1) + "/" + std::to_string(kInnerFolds);
          if (auto s = train_and_score(inner_train, inner_test, candidates[c], inner_what, progress,
                                       {}, inner, unused_r, unused_b);
              !s)
            return s.error();
        }
        accuracy.push_back(inner.recogniser.accuracy());
        if (accuracy.back() > accuracy[best]) best = c;
      }
      total.chosen.push_back(static_cast<int>(best));
      total.inner_accuracy.push_back(accuracy);
    }
    if (auto s =
            train_and_score(train, test, candidates[best], what, progress, sink, total, ms_r, ms_b);
        !s)
      return s.error();
  }
  if (total.images > 0) {
    total.recogniser_ms = ms_r / total.images;
    total.baseline_ms = ms_b / total.images;
  }
  return total;
}

}  // namespace werkbank::eval
