// The part memory of thesis p. 42-44 (part_memory.hpp).
#include "werkbank/reasoning/part_memory.hpp"
#include "werkbank/core/text.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numeric>
#include <optional>
#include <sstream>
#include <unordered_map>

namespace werkbank::reasoning {

namespace {

// Points in square cells a little larger than `radius`, so that two points within `radius`
// of each other are in the same or neighbouring cells: what keeps the matching and the
// clustering of one frame linear in its objects (a table line of 200 000 objects took 41 s
// with the pairwise loops). Non-finite points are never within any radius and are left out.
class Grid {
 public:
  explicit Grid(double radius) : cell_(radius > 0 ? radius * (1 + 1e-6) : 1.0) {}
  static bool finite(double x, double y) { return std::isfinite(x) && std::isfinite(y); }
  void add(double x, double y, std::size_t index) {
    if (finite(x, y)) cells_[key(cell_of(x), cell_of(y))].push_back(index);
  }
  // The buckets of the 3 x 3 cells around (x, y) (none for a non-finite point).
  template <typename Visit>
  void around(double x, double y, Visit&& visit) {
    if (!finite(x, y)) return;
    const long long cx = cell_of(x), cy = cell_of(y);
    for (long long i = cx - 1; i <= cx + 1; ++i)
      for (long long j = cy - 1; j <= cy + 1; ++j) {
        const auto it = cells_.find(key(i, j));
        if (it != cells_.end()) visit(it->second);
      }
  }

 private:
  long long cell_of(double v) const {
    const double c = std::floor(v / cell_);
    constexpr double limit = 1e15;  // beyond it, one cell at each end
    return static_cast<long long>(std::clamp(c, -limit, limit));
  }
  struct Key {
    long long x, y;
    bool operator==(const Key&) const = default;
  };
  struct Hash {
    std::size_t operator()(const Key& k) const {
      return std::hash<long long>()(k.x) * 1000003u ^ std::hash<long long>()(k.y);
    }
  };
  static Key key(long long x, long long y) { return {x, y}; }
  double cell_;
  std::unordered_map<Key, std::vector<std::size_t>, Hash> cells_;
};

// Above this many object-track pairs a frame is matched through the grid; below it the
// plain loop is quicker. Both choose the same track.
constexpr std::size_t kPlainMatchingPairs = 4096;

}  // namespace

Status PartMemoryOptions::validate() const {
  auto fail = [](const std::string& what) { return Status::failure("part_memory." + what); };
  if (n_rec < 1) return fail("n_rec must be >= 1, got " + std::to_string(n_rec));
  if (!(t_skip >= 0))
    return fail("t_skip must be >= 0 seconds, got " + core::format_number(t_skip));
  if (!(candidate_timeout >= 0))
    return fail("candidate_timeout must be >= 0 seconds, got " +
                core::format_number(candidate_timeout));
  if (!(position_tolerance > 0))
    return fail("position_tolerance must be > 0, got " + core::format_number(position_tolerance));
  if (!(position_smoothing > 0 && position_smoothing <= 1))
    return fail("position_smoothing must be in (0,1], got " +
                core::format_number(position_smoothing));
  if (!(cluster_radius >= 0))
    return fail("cluster_radius must be >= 0, got " + core::format_number(cluster_radius));
  if (!(cluster_window >= 0))
    return fail("cluster_window must be >= 0 seconds, got " + core::format_number(cluster_window));
  return ok_status();
}

Result<PartMemoryOptions> PartMemoryOptions::parse(std::string_view json_text,
                                                   std::string_view source) {
  auto j = nlohmann::json::parse(json_text, nullptr, false);
  const std::string where(source);
  if (j.is_discarded() || !j.is_object())
    return Result<PartMemoryOptions>::failure(where + ": not a JSON object");
  PartMemoryOptions o;
  auto number = [&](const char* key, double& field) -> Status {
    if (!j.contains(key)) return ok_status();
    if (!j[key].is_number()) return Status::failure(where + ": \"" + key + "\" must be a number");
    field = j[key].get<double>();
    return ok_status();
  };
  double n_rec = o.n_rec;
  for (auto s :
       {number("n_rec", n_rec), number("t_skip", o.t_skip),
        number("candidate_timeout", o.candidate_timeout),
        number("position_tolerance", o.position_tolerance),
        number("position_smoothing", o.position_smoothing),
        number("cluster_radius", o.cluster_radius), number("cluster_window", o.cluster_window)})
    if (!s) return s.error();
  if (n_rec != std::floor(n_rec) || std::abs(n_rec) > 1e6)
    return Result<PartMemoryOptions>::failure(where + ": \"n_rec\" must be an integer");
  o.n_rec = static_cast<int>(n_rec);
  if (j.contains("replace_labels")) {
    if (!j["replace_labels"].is_boolean())
      return Result<PartMemoryOptions>::failure(where +
                                                ": \"replace_labels\" must be true or false");
    o.replace_labels = j["replace_labels"].get<bool>();
  }
  if (auto s = o.validate(); !s) return Error{where + ": " + s.error().message};
  return o;
}

Result<PartMemoryOptions> PartMemoryOptions::load_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) return Result<PartMemoryOptions>::failure("cannot open " + path.string());
  std::stringstream text;
  text << in.rdbuf();
  return parse(text.str(), path.string());
}

PartMemoryOptions PartMemoryOptions::unfiltered() {
  PartMemoryOptions o;
  o.n_rec = 1;
  o.t_skip = 0;
  o.candidate_timeout = 0;
  o.replace_labels = false;
  o.position_smoothing = 1;
  return o;
}

PartMemory::PartMemory(PartMemoryOptions options) : options_(options) {
  assert(options_.validate().ok());
  tracks_.reserve(64);
}

int PartMemory::intern(std::string_view text) {
  key_.assign(text);
  auto it = label_ids_.find(key_);
  if (it != label_ids_.end()) return it->second;
  int id = static_cast<int>(labels_.size());
  labels_.push_back(key_);
  label_ids_.emplace(key_, id);
  return id;
}

int PartMemory::intern_colour(std::string_view text) {
  key_.assign(text);
  auto it = colour_ids_.find(key_);
  if (it != colour_ids_.end()) return it->second;
  int id = static_cast<int>(colours_.size());
  colours_.push_back(key_);
  colour_ids_.emplace(key_, id);
  return id;
}

TableObject PartMemory::object_of(const Track& track) const {
  TableObject o;
  o.position = {track.x, track.y};
  o.confidence = track.confidence;
  const std::string& label = labels_[track.label];
  if (!label.empty() && (label.front() == '(' || label.front() == '[')) {
    o.assembly = label;
    return o;
  }
  o.colour = colours_[track.colour];
  o.type = label.size() > o.colour.size() ? label.substr(o.colour.size() + 1) : label;
  return o;
}

std::vector<StableObject> PartMemory::stable_objects() const {
  std::vector<StableObject> out;
  for (const auto& t : tracks_)
    if (t.stable) out.push_back({t.id, object_of(t)});
  return out;
}

const std::vector<SceneChange>& PartMemory::process(const TableFrame& frame) {
  changes_.clear();
  const double t = frame.t;
  ++statistics_.frames;
  for (auto& track : tracks_) track.matched = false;
  const double tol2 = options_.position_tolerance * options_.position_tolerance;
  const double a = options_.position_smoothing;
  // The tracks before this frame (new ones are matched at once, so never looked up).
  const std::size_t tracks_before = tracks_.size();
  std::optional<Grid> grid;
  if (frame.objects.size() * tracks_.size() > kPlainMatchingPairs) {
    grid.emplace(options_.position_tolerance);
    for (std::size_t i = 0; i < tracks_.size(); ++i) grid->add(tracks_[i].x, tracks_[i].y, i);
  }

  for (const auto& object : frame.objects) {
    ++statistics_.detections;
    int colour;
    int label;
    if (object.is_assembly()) {
      colour = intern_colour("#assembly");
      label = intern(object.assembly);
    } else {
      colour = intern_colour(object.colour);
      std::string& k = key_;
      k.assign(object.colour);
      k += '-';
      k += object.type;
      auto it = label_ids_.find(k);
      if (it != label_ids_.end()) {
        label = it->second;
      } else {
        std::string copy = k;
        label = intern(copy);
      }
    }
    // Nearest unmatched object of the same colour (and label, without replacement); of
    // equally near ones the last in the memory's order.
    Track* best = nullptr;
    double best_d2 = tol2;
    std::size_t best_index = 0;
    const auto consider = [&](std::size_t i) {
      Track& track = tracks_[i];
      if (track.matched || track.colour != colour) return;
      if (!options_.replace_labels && track.label != label) return;
      const double dx = track.x - object.position.x;
      const double dy = track.y - object.position.y;
      const double d2 = dx * dx + dy * dy;
      if (d2 < best_d2 || (d2 == best_d2 && (best == nullptr || i > best_index))) {
        best_d2 = d2;
        best = &track;
        best_index = i;
      }
    };
    if (grid) {
      grid->around(object.position.x, object.position.y, [&](std::vector<std::size_t>& bucket) {
        for (std::size_t k = 0; k < bucket.size();) {
          if (tracks_[bucket[k]].matched) {  // matched earlier in this frame: out of the way
            bucket[k] = bucket.back();
            bucket.pop_back();
            continue;
          }
          consider(bucket[k++]);
        }
      });
    } else {
      for (std::size_t i = 0; i < tracks_before; ++i) consider(i);
    }
    if (!best) {
      Track track;
      track.id = next_track_++;
      track.colour = colour;
      track.label = label;
      track.x = object.position.x;
      track.y = object.position.y;
      track.first_seen = track.last_seen = t;
      track.confidence = object.confidence;
      track.recognitions = 1;
      track.votes.push_back({label, 1});
      track.matched = true;
      tracks_.push_back(std::move(track));
      continue;
    }
    Track& track = *best;
    track.matched = true;
    track.last_seen = t;
    track.x += a * (object.position.x - track.x);
    track.y += a * (object.position.y - track.y);
    if (track.stable) {
      // p. 43: a differing label of the same colour at about the same position is
      // replaced with the stored true label.
      if (label != track.label) ++statistics_.replaced_labels;
      if (track.missing) {
        ++statistics_.bridged_gaps;
        track.missing = false;
      }
      continue;
    }
    // p. 43: accumulate the labels of a new region over its first N_rec recognitions.
    ++track.recognitions;
    auto vote = std::find_if(track.votes.begin(), track.votes.end(),
                             [label](const Vote& v) { return v.label == label; });
    if (vote == track.votes.end())
      track.votes.push_back({label, 1});
    else
      ++vote->count;
    const Vote* dominant = &track.votes.front();
    for (const auto& v : track.votes)
      if (v.count > dominant->count) dominant = &v;  // ties: the label seen first
    track.label = dominant->label;
    track.confidence = std::max(track.confidence, object.confidence);
  }

  // Missing objects: stored ones disappear after T_skip, candidates after the timeout (the
  // others keep their order).
  std::size_t kept = 0;
  for (std::size_t i = 0; i < tracks_.size(); ++i) {
    Track& track = tracks_[i];
    bool drop = false;
    if (!track.matched) {
      const double missing_for = t - track.last_seen;
      if (track.stable) {
        track.missing = true;
        if (missing_for > options_.t_skip) {
          SceneChange change;
          change.t = t;
          change.kind = SceneChangeKind::disappeared;
          change.last_seen = track.last_seen;
          change.objects.push_back({track.id, object_of(track)});
          change.reason = labels_[track.label] + " missing for " +
                          core::format_number(missing_for) + " s > T_skip " +
                          core::format_number(options_.t_skip) + " s";
          changes_.push_back(std::move(change));
          drop = true;
        }
      } else if (missing_for > options_.candidate_timeout) {
        ++statistics_.dropped_candidates;
        drop = true;
      }
    }
    if (drop) continue;
    if (kept != i) tracks_[kept] = std::move(track);
    ++kept;
  }
  tracks_.resize(kept);
  promote_candidates(t);
  return changes_;
}

void PartMemory::promote_candidates(double t) {
  std::vector<size_t> candidates;
  for (size_t i = 0; i < tracks_.size(); ++i)
    if (!tracks_[i].stable) candidates.push_back(i);
  if (candidates.empty()) return;
  // Single-linkage groups of candidates close in space and in first-seen time.
  std::vector<size_t> parent(candidates.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto root = [&](size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  const double r2 = options_.cluster_radius * options_.cluster_radius;
  const auto join = [&](size_t i, size_t j) {
    const Track& p = tracks_[candidates[i]];
    const Track& q = tracks_[candidates[j]];
    const double dx = p.x - q.x, dy = p.y - q.y;
    if (dx * dx + dy * dy <= r2 && std::abs(p.first_seen - q.first_seen) <= options_.cluster_window)
      parent[root(i)] = root(j);
  };
  // Pairs within the radius: all pairs for a few candidates, neighbouring cells for many
  // (the groups do not depend on the order in which pairs are joined).
  if (candidates.size() * candidates.size() <= kPlainMatchingPairs) {
    for (size_t i = 0; i < candidates.size(); ++i)
      for (size_t j = i + 1; j < candidates.size(); ++j) join(i, j);
  } else {
    Grid grid(options_.cluster_radius);
    for (size_t i = 0; i < candidates.size(); ++i) {
      const Track& p = tracks_[candidates[i]];
      grid.around(p.x, p.y, [&](std::vector<std::size_t>& bucket) {
        for (size_t j : bucket) join(j, i);
      });
      grid.add(p.x, p.y, i);
    }
  }
  // The groups in the order of their first member, members in order.
  std::vector<std::vector<size_t>> groups;
  {
    std::unordered_map<size_t, size_t> group_of_root;
    for (size_t i = 0; i < candidates.size(); ++i) {
      auto [it, fresh] = group_of_root.emplace(root(i), groups.size());
      if (fresh) groups.emplace_back();
      groups[it->second].push_back(i);
    }
  }
  for (const auto& members : groups) {
    bool ready = true;
    for (size_t m : members)
      if (tracks_[candidates[m]].recognitions < options_.n_rec) ready = false;
    if (!ready) continue;  // wait until every member of the group is confirmed
    SceneChange change;
    change.t = t;
    change.kind =
        members.size() == 1 ? SceneChangeKind::appeared : SceneChangeKind::cluster_appeared;
    std::ostringstream reason;
    for (size_t m : members) {
      Track& track = tracks_[candidates[m]];
      track.stable = true;
      change.objects.push_back({track.id, object_of(track)});
      if (members.size() == 1) {
        reason << labels_[track.label] << " recognised " << track.recognitions << " times (N_rec "
               << options_.n_rec << ")";
        if (track.votes.size() > 1) {
          reason << ", dominant among";
          for (const auto& v : track.votes) reason << " " << labels_[v.label] << " x" << v.count;
        }
      }
      track.votes.clear();
      track.votes.shrink_to_fit();
    }
    if (members.size() > 1)
      reason << members.size() << " new parts at once within " << options_.cluster_radius
             << " mm and " << options_.cluster_window << " s";
    change.reason = reason.str();
    changes_.push_back(std::move(change));
  }
}

}  // namespace werkbank::reasoning
