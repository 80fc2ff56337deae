// Gesture models: JSON model files, validation, Eq. 5.11 and training from examples (p. 100).
#include "werkbank/perception/activities/gesture_model.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "werkbank/core/json_problems.hpp"

namespace werkbank::perception {
namespace {

using nlohmann::json;

template <typename T>
void read_if(const json& j, const char* key, T& value) {
  if (j.contains(key)) value = j.at(key).get<T>();
}

}  // namespace

Status RecogniserParameters::validate() const {
  std::ostringstream e;
  if (samples < 10 || samples > 10'000'000)
    e << "samples must be in [10, 1e7], got " << samples;
  else if (window < 1 || window > 1000)
    e << "window must be in [1, 1000], got " << window;
  else if (!(alpha_min > 0 && alpha_min <= 1 && alpha_max >= 1))
    e << "alpha interval must contain 1 and be positive, got [" << alpha_min << ", " << alpha_max
      << "]";
  else if (!(rho_min > 0 && rho_min <= 1 && rho_max >= 1))
    e << "rho interval must contain 1 and be positive, got [" << rho_min << ", " << rho_max << "]";
  else if (!(sigma_phi >= 0 && sigma_alpha >= 0 && sigma_rho >= 0))
    e << "sigma_phi, sigma_alpha, sigma_rho must be >= 0";
  else if (!(reinit_fraction >= 0 && reinit_fraction < 1))
    e << "reinit_fraction must be in [0, 1), got " << reinit_fraction;
  else if (!(end_fraction > 0 && end_fraction < 1))
    e << "end_fraction must be in (0, 1), got " << end_fraction;
  else if (!(threshold_factor > 0 && threshold_factor <= 1))
    e << "threshold_factor must be in (0, 1], got " << threshold_factor;
  else if (max_violations < 1)
    e << "max_violations must be >= 1";
  else if (!(sigma_min > 0 && sigma_max >= sigma_min))
    e << "need 0 < sigma_min <= sigma_max, got " << sigma_min << ", " << sigma_max;
  if (!e.str().empty()) return Status::failure("recogniser parameters: " + e.str());
  return ok_status();
}

int GestureModelSet::child_index(const std::string& child_name) const {
  for (size_t i = 0; i < children.size(); ++i)
    if (children[i].name == child_name) return static_cast<int>(i);
  return -1;
}
int GestureModelSet::parent_index(const std::string& parent_name) const {
  for (size_t i = 0; i < parents.size(); ++i)
    if (parents[i].name == parent_name) return static_cast<int>(i);
  return -1;
}

double GestureModelSet::recognition_threshold() const {
  // Eq. 5.11: D_rec = 0.2 * R(different final child models) / S(total number of child models)
  std::vector<int> finals;
  for (const auto& p : parents)
    if (!p.children.empty()) finals.push_back(p.children.back());
  std::sort(finals.begin(), finals.end());
  finals.erase(std::unique(finals.begin(), finals.end()), finals.end());
  if (children.empty()) return 0.0;
  return parameters.threshold_factor * static_cast<double>(finals.size()) /
         static_cast<double>(children.size());
}

bool GestureModelSet::trained() const {
  for (const auto& c : children)
    if (c.mean.empty()) return false;
  return !children.empty();
}

Status GestureModelSet::validate() const {
  if (auto s = parameters.validate(); !s) return Status::failure(name + ": " + s.error().message);
  if (features.empty()) return Status::failure(name + ": no features listed");
  if (children.empty() && !from_labels) return Status::failure(name + ": no child models");
  if (parents.empty() && !from_labels) return Status::failure(name + ": no parent models");
  const size_t m = features.size();
  for (const auto& c : children) {
    if (c.mean.empty()) continue;  // a spec (untrained)
    if (c.mean.size() < 2)
      return Status::failure(name + ": child model '" + c.name + "' needs at least 2 frames");
    for (const auto& f : c.mean)
      if (f.size() != m)
        return Status::failure(name + ": child model '" + c.name + "' has a frame with " +
                               std::to_string(f.size()) + " values, expected " + std::to_string(m));
    if (c.sigma.size() != m)
      return Status::failure(name + ": child model '" + c.name + "' needs " + std::to_string(m) +
                             " sigma values");
    for (double s : c.sigma)
      if (!(s > 0) || !std::isfinite(s))
        return Status::failure(name + ": child model '" + c.name + "' has a sigma <= 0");
  }
  for (const auto& p : parents) {
    if (p.children.empty()) return Status::failure(name + ": parent '" + p.name + "' is empty");
    for (int c : p.children)
      if (c < 0 || c >= static_cast<int>(children.size()))
        return Status::failure(name + ": parent '" + p.name + "' names an unknown child");
    const size_t k = p.children.size();
    if (p.transitions.size() != k)
      return Status::failure(name + ": parent '" + p.name + "' needs a " + std::to_string(k) + "x" +
                             std::to_string(k) + " transition matrix");
    for (const auto& row : p.transitions) {
      if (row.size() != k) return Status::failure(name + ": parent '" + p.name + "': bad a_ij");
      for (double a : row)
        if (!(a >= 0 && a <= 1))
          return Status::failure(name + ": parent '" + p.name + "': a_ij must be in [0, 1]");
    }
  }
  if (!(frame_rate > 0)) return Status::failure(name + ": frame_rate must be > 0");
  return ok_status();
}

Result<GestureModelSet> GestureModelSet::parse(const std::string& text, const std::string& where) {
  GestureModelSet set;
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {
    return Result<GestureModelSet>::failure(where + ": " + core::json_problem(text, e.what()));
  }
  try {
    set.name = j.value("name", where);
    set.features = j.at("features").get<std::vector<std::string>>();
    read_if(j, "frame_rate", set.frame_rate);
    read_if(j, "resample", set.resample);
    read_if(j, "clusters", set.clusters);
    if (set.clusters < 1)
      return Result<GestureModelSet>::failure(where + ": \"clusters\" must be at least 1");
    if (j.contains("parameters")) {
      const json& p = j.at("parameters");
      auto& r = set.parameters;
      read_if(p, "samples", r.samples);
      read_if(p, "window", r.window);
      if (p.contains("alpha")) {
        r.alpha_min = p.at("alpha").at(0).get<double>();
        r.alpha_max = p.at("alpha").at(1).get<double>();
      }
      if (p.contains("rho")) {
        r.rho_min = p.at("rho").at(0).get<double>();
        r.rho_max = p.at("rho").at(1).get<double>();
      }
      read_if(p, "sigma_phi", r.sigma_phi);
      read_if(p, "sigma_alpha", r.sigma_alpha);
      read_if(p, "sigma_rho", r.sigma_rho);
      read_if(p, "reinit_fraction", r.reinit_fraction);
      read_if(p, "end_fraction", r.end_fraction);
      read_if(p, "threshold_factor", r.threshold_factor);
      read_if(p, "max_violations", r.max_violations);
      read_if(p, "sigma_min", r.sigma_min);
      read_if(p, "sigma_max", r.sigma_max);
      read_if(p, "seed", r.seed);
    }
    if (j.at("children").is_string() && j.at("children").get<std::string>() == "labels") {
      set.from_labels = true;
      if (auto s = set.validate(); !s) return Result<GestureModelSet>::failure(s.error().message);
      return set;
    }
    for (const auto& c : j.at("children")) {
      ChildModel child;
      if (c.is_string()) {
        child.name = c.get<std::string>();
      } else {
        child.name = c.at("name").get<std::string>();
        read_if(c, "mean", child.mean);
        read_if(c, "sigma", child.sigma);
        read_if(c, "examples", child.examples);
      }
      set.children.push_back(std::move(child));
    }
    for (const auto& p : j.at("parents")) {
      ParentModel parent;
      parent.name = p.at("name").get<std::string>();
      for (const auto& c : p.at("children")) {
        const int idx = set.child_index(c.get<std::string>());
        if (idx < 0)
          return Result<GestureModelSet>::failure(where + ": parent '" + parent.name +
                                                  "' names unknown child '" + c.get<std::string>() +
                                                  "'");
        parent.children.push_back(idx);
      }
      if (p.contains("transitions")) {
        parent.transitions = p.at("transitions").get<std::vector<std::vector<double>>>();
      } else {
        // Eq. 5.5: a_ij = 1 if j = i + 1, else 0.
        const size_t k = parent.children.size();
        parent.transitions.assign(k, std::vector<double>(k, 0.0));
        for (size_t i = 0; i + 1 < k; ++i) parent.transitions[i][i + 1] = 1.0;
      }
      set.parents.push_back(std::move(parent));
    }
    if (j.contains("connect")) {
      const json& c = j.at("connect");
      read_if(c, "scale", set.connect.scale);
      read_if(c, "reject_distance", set.connect.reject_distance);
      for (const auto& r : c.at("references")) {
        ConnectReference ref;
        ref.label = r.at("label").get<std::string>();
        ref.mean = r.at("mean").get<std::vector<double>>();
        read_if(r, "examples", ref.examples);
        if (ref.mean.size() != 3)
          return Result<GestureModelSet>::failure(where + ": connect reference '" + ref.label +
                                                  "' needs 3 values");
        set.connect.references.push_back(std::move(ref));
      }
      if (set.connect.scale.size() != 3)
        return Result<GestureModelSet>::failure(where + ": connect scale needs 3 values");
    }
    if (j.contains("context")) set.context = j.at("context").dump();
  } catch (const std::exception& e) {
    return Result<GestureModelSet>::failure(
        where + ": not a gesture model file: " + core::json_library_words(e.what()));
  }
  if (auto s = set.validate(); !s) return Result<GestureModelSet>::failure(s.error().message);
  return set;
}

Result<GestureModelSet> GestureModelSet::load_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in)
    return Result<GestureModelSet>::failure("cannot read gesture model file " + path.string());
  std::stringstream buffer;
  buffer << in.rdbuf();
  return parse(buffer.str(), path.string());
}

std::string GestureModelSet::to_json() const {
  json j;
  j["name"] = name;
  j["features"] = features;
  j["frame_rate"] = frame_rate;
  if (resample > 0) j["resample"] = resample;
  const auto& r = parameters;
  j["parameters"] = {{"samples", r.samples},
                     {"window", r.window},
                     {"alpha", {r.alpha_min, r.alpha_max}},
                     {"rho", {r.rho_min, r.rho_max}},
                     {"sigma_phi", r.sigma_phi},
                     {"sigma_alpha", r.sigma_alpha},
                     {"sigma_rho", r.sigma_rho},
                     {"reinit_fraction", r.reinit_fraction},
                     {"end_fraction", r.end_fraction},
                     {"threshold_factor", r.threshold_factor},
                     {"max_violations", r.max_violations},
                     {"sigma_min", r.sigma_min},
                     {"sigma_max", r.sigma_max},
                     {"seed", r.seed}};
  json cs = json::array();
  for (const auto& c : children) {
    json jc{{"name", c.name}};
    if (!c.mean.empty()) {
      jc["mean"] = c.mean;
      jc["sigma"] = c.sigma;
      jc["examples"] = c.examples;
    }
    cs.push_back(jc);
  }
  j["children"] = cs;
  json ps = json::array();
  for (const auto& p : parents) {
    std::vector<std::string> names;
    for (int c : p.children) names.push_back(children[c].name);
    ps.push_back({{"name", p.name}, {"children", names}, {"transitions", p.transitions}});
  }
  j["parents"] = ps;
  if (!connect.empty()) {
    json refs = json::array();
    for (const auto& ref : connect.references)
      refs.push_back({{"label", ref.label}, {"mean", ref.mean}, {"examples", ref.examples}});
    j["connect"] = {{"references", refs},
                    {"scale", connect.scale},
                    {"reject_distance", connect.reject_distance}};
  }
  if (!context.empty()) j["context"] = json::parse(context);
  return j.dump(1);
}

std::vector<std::vector<double>> resample_frames(const std::vector<std::vector<double>>& frames,
                                                 int length) {
  std::vector<std::vector<double>> out;
  if (frames.empty() || length <= 0) return out;
  const size_t m = frames.front().size();
  out.assign(static_cast<size_t>(length), std::vector<double>(m, 0.0));
  const double n = static_cast<double>(frames.size() - 1);
  for (int i = 0; i < length; ++i) {
    const double pos = length == 1 ? 0.0 : n * i / (length - 1);
    const size_t a = static_cast<size_t>(std::floor(pos));
    const size_t b = std::min(a + 1, frames.size() - 1);
    const double f = pos - static_cast<double>(a);
    for (size_t j = 0; j < m; ++j)
      out[static_cast<size_t>(i)][j] = (1 - f) * frames[a][j] + f * frames[b][j];
  }
  return out;
}

namespace {

double squared_distance(const std::vector<std::vector<double>>& a,
                        const std::vector<std::vector<double>>& b) {
  double d = 0;
  for (size_t t = 0; t < a.size(); ++t)
    for (size_t j = 0; j < a[t].size(); ++j) d += (a[t][j] - b[t][j]) * (a[t][j] - b[t][j]);
  return d;
}

// k-means of equal-length frame sequences, deterministic: the first centre is the example
// nearest the mean, each further one the example farthest from the centres so far; then
// Lloyd's iterations. Returns each example's cluster in 0..k-1, clusters of fewer than
// `min_size` merged into their nearest, renumbered in order of first appearance.
std::vector<int> cluster_sequences(const std::vector<std::vector<std::vector<double>>>& x, int k,
                                   size_t min_size) {
  const size_t n = x.size();
  std::vector<int> of(n, 0);
  if (k <= 1 || n < 2 * min_size) return of;
  auto mean_of = [&](const std::vector<size_t>& members) {
    auto c = x[members.front()];
    for (auto& f : c) std::fill(f.begin(), f.end(), 0.0);
    for (size_t i : members)
      for (size_t t = 0; t < c.size(); ++t)
        for (size_t j = 0; j < c[t].size(); ++j) c[t][j] += x[i][t][j] / members.size();
    return c;
  };
  std::vector<size_t> all(n);
  for (size_t i = 0; i < n; ++i) all[i] = i;
  const auto centre_all = mean_of(all);
  std::vector<std::vector<std::vector<double>>> centres;
  auto nearest = [&](const auto& seq, const auto& cs) {
    size_t best = 0;
    for (size_t c = 1; c < cs.size(); ++c)
      if (squared_distance(seq, cs[c]) < squared_distance(seq, cs[best])) best = c;
    return best;
  };
  centres.push_back(x[nearest(centre_all, x)]);
  while (static_cast<int>(centres.size()) < std::min<int>(k, static_cast<int>(n))) {
    size_t far = 0;
    double far_d = -1;
    for (size_t i = 0; i < n; ++i) {
      const double d = squared_distance(x[i], centres[nearest(x[i], centres)]);
      if (d > far_d) {
        far_d = d;
        far = i;
      }
    }
    centres.push_back(x[far]);
  }
  for (int iteration = 0; iteration < 50; ++iteration) {
    bool moved = false;
    for (size_t i = 0; i < n; ++i) {
      const int c = static_cast<int>(nearest(x[i], centres));
      moved = moved || c != of[i];
      of[i] = c;
    }
    // Merge the smallest cluster below min_size into the nearest other, one at a time.
    for (;;) {
      std::vector<std::vector<size_t>> members(centres.size());
      for (size_t i = 0; i < n; ++i) members[static_cast<size_t>(of[i])].push_back(i);
      size_t small = members.size();
      for (size_t c = 0; c < members.size(); ++c)
        if (members[c].size() < min_size &&
            (small == members.size() || members[c].size() < members[small].size()))
          small = c;
      std::vector<std::vector<std::vector<double>>> next;
      std::vector<int> renumber(members.size(), -1);
      for (size_t c = 0; c < members.size(); ++c)
        if (c != small && !members[c].empty()) {
          renumber[c] = static_cast<int>(next.size());
          next.push_back(mean_of(members[c]));
        }
      for (size_t i = 0; i < n; ++i)
        of[i] = renumber[static_cast<size_t>(of[i])] >= 0 ? renumber[static_cast<size_t>(of[i])]
                                                          : static_cast<int>(nearest(x[i], next));
      centres = std::move(next);
      if (small == members.size()) break;
      moved = true;
    }
    if (!moved) break;
  }
  return of;
}

// The spec of one child (and one parent named as the label) per cluster of each label's
// examples, and the examples relabelled with their cluster's child name.
GestureModelSet clustered_spec(const GestureModelSet& spec, const std::vector<std::string>& labels,
                               std::vector<FeatureExample>& examples) {
  GestureModelSet set = one_child_per_label_spec({}, spec.parameters, spec.resample);
  for (const auto& label : labels) {
    std::vector<FeatureExample*> mine;
    double mean_len = 0;
    for (auto& e : examples)
      if (e.label == label && e.frames.size() >= 2) {
        mine.push_back(&e);
        mean_len += static_cast<double>(e.frames.size());
      }
    const int length =
        mine.empty() ? 2 : std::max(2, static_cast<int>(std::lround(mean_len / mine.size())));
    std::vector<std::vector<std::vector<double>>> x;
    for (const auto* e : mine) x.push_back(resample_frames(e->frames, length));
    const auto of = cluster_sequences(x, spec.clusters, 2);
    const int k = of.empty() ? 1 : *std::max_element(of.begin(), of.end()) + 1;
    for (int c = 0; c < k; ++c) {
      const std::string child = k == 1 ? label : label + "~" + std::to_string(c + 1);
      set.children.push_back(ChildModel{child, {}, {}, 0});
      set.parents.push_back(
          ParentModel{label, {static_cast<int>(set.children.size()) - 1}, {{0.0}}});
    }
    if (k > 1)
      for (size_t i = 0; i < mine.size(); ++i)
        mine[i]->label = label + "~" + std::to_string(of[i] + 1);
  }
  return set;
}

}  // namespace

Result<GestureModelSet> train_models(const GestureModelSet& spec,
                                     const std::vector<FeatureExample>& given) {
  GestureModelSet out = spec;
  std::vector<FeatureExample> clustered;
  const std::vector<FeatureExample>* use = &given;
  if (spec.from_labels) {
    std::vector<std::string> labels;
    for (const auto& e : given)
      if (std::find(labels.begin(), labels.end(), e.label) == labels.end())
        labels.push_back(e.label);
    std::sort(labels.begin(), labels.end());
    if (spec.clusters > 1) {
      clustered = given;
      out = clustered_spec(spec, labels, clustered);
      use = &clustered;
    } else {
      out = one_child_per_label_spec(labels, spec.parameters, spec.resample);
    }
    out.name = spec.name;
    out.features = spec.features;
    out.frame_rate = spec.frame_rate;
  }
  const auto& examples = *use;
  const size_t m = spec.features.size();
  for (auto& child : out.children) {
    std::vector<const FeatureExample*> mine;
    for (const auto& e : examples)
      if (e.label == child.name && e.frames.size() >= 2) mine.push_back(&e);
    if (mine.empty())
      return Result<GestureModelSet>::failure("training " + spec.name +
                                              ": no example (with >= 2 "
                                              "frames) labelled '" +
                                              child.name + "'");
    double mean_len = 0;
    for (const auto* e : mine) {
      for (const auto& f : e->frames)
        if (f.size() != m)
          return Result<GestureModelSet>::failure("training " + spec.name + ": an example of '" +
                                                  child.name + "' has " + std::to_string(f.size()) +
                                                  " features per frame, the spec lists " +
                                                  std::to_string(m));
      mean_len += static_cast<double>(e->frames.size());
    }
    const int length = std::max(2, static_cast<int>(std::lround(mean_len / mine.size())));
    std::vector<std::vector<std::vector<double>>> resampled;
    for (const auto* e : mine) resampled.push_back(resample_frames(e->frames, length));
    child.mean.assign(length, std::vector<double>(m, 0.0));
    for (const auto& r : resampled)
      for (int t = 0; t < length; ++t)
        for (size_t j = 0; j < m; ++j) child.mean[t][j] += r[t][j] / resampled.size();
    child.sigma.assign(m, 0.0);
    for (size_t j = 0; j < m; ++j) {
      double var = 0;
      for (int t = 0; t < length; ++t) {
        double v = 0;
        for (const auto& r : resampled)
          v += (r[t][j] - child.mean[t][j]) * (r[t][j] - child.mean[t][j]);
        var += resampled.size() > 1 ? v / (resampled.size() - 1) : 0.0;
      }
      child.sigma[j] =
          std::clamp(std::sqrt(var / length), spec.parameters.sigma_min, spec.parameters.sigma_max);
    }
    child.examples = static_cast<int>(mine.size());
  }
  if (auto s = out.validate(); !s) return Result<GestureModelSet>::failure(s.error().message);
  return out;
}

GestureModelSet one_child_per_label_spec(const std::vector<std::string>& labels,
                                         const RecogniserParameters& parameters, int resample) {
  GestureModelSet set;
  set.name = "one-hand";
  set.features = {"vx", "vy"};
  set.resample = resample;
  set.parameters = parameters;
  for (size_t i = 0; i < labels.size(); ++i) {
    set.children.push_back(ChildModel{labels[i], {}, {}, 0});
    set.parents.push_back(ParentModel{labels[i], {static_cast<int>(i)}, {{0.0}}});
  }
  return set;
}

}  // namespace werkbank::perception
