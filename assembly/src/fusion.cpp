#include "werkbank/assembly/fusion.hpp"

#include <algorithm>
#include <functional>
#include <map>
#include <set>
#include <sstream>

namespace werkbank::assembly {

namespace {

std::string trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string_view::npos) return {};
  const auto e = s.find_last_not_of(" \t\r");
  return std::string(s.substr(b, e - b + 1));
}

bool looks_like_token(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-' || c == '#';
  });
}

std::string location(const std::string& source, int line) {
  return (source.empty() ? "line " + std::to_string(line) : source + ":" + std::to_string(line)) +
         ": ";
}

// Whether a visual and a process part can be the same part: same type (or "bolt" for either
// bolt type) and the same colour where both know it.
bool compatible(const Part& a, const Part& b) {
  if (!a.colour.empty() && !b.colour.empty() && a.colour != b.colour) return false;
  if (a.type == b.type) return true;
  auto bolt = [](const std::string& t) { return t == "bolt" || t.ends_with("-bolt"); };
  return (a.type == "bolt" && bolt(b.type)) || (b.type == "bolt" && bolt(a.type));
}

}  // namespace

Status FusionOptions::validate() const {
  if (!(small_part_max_thickness >= 0)) {
    return Status::failure("fusion.small_part_max_thickness must be >= 0, got " +
                           std::to_string(small_part_max_thickness));
  }
  return ok_status();
}

Result<ProcessStructure> parse_process(std::string_view text, std::string_view source) {
  ProcessStructure out;
  out.source = std::string(source);
  std::istringstream in{std::string(text)};
  int number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    const std::string t = trim(line);
    if (t.empty() || t.front() == '#') continue;
    const auto colon = t.find(':');
    if (colon == std::string::npos || trim(t.substr(0, colon)).empty()) {
      return Result<ProcessStructure>::failure(location(out.source, number) +
                                               "expected NAME: element - element …");
    }
    ProcessLine p;
    p.name = trim(t.substr(0, colon));
    p.line_number = number;
    const std::string rest = t.substr(colon + 1);
    std::size_t start = 0;
    while (true) {
      const auto dash = rest.find(" - ", start);
      const std::string e =
          trim(rest.substr(start, dash == std::string::npos ? std::string::npos : dash - start));
      if (e.empty()) {
        return Result<ProcessStructure>::failure(location(out.source, number) +
                                                 "an element is missing between ' - '");
      }
      p.elements.push_back(e);
      if (dash == std::string::npos) break;
      start = dash + 3;
    }
    out.lines.push_back(std::move(p));
  }
  if (out.lines.empty()) {
    return Result<ProcessStructure>::failure(
        (out.source.empty() ? std::string() : out.source + ": ") +
        "no process lines (write NAME: element - element …)");
  }
  // Elements that are not names of this text must be part tokens (or names for the store).
  std::set<std::string> names;
  for (const auto& l : out.lines) names.insert(l.name);
  for (const auto& l : out.lines) {
    for (const auto& e : l.elements) {
      if (names.count(e) || !looks_like_token(e)) continue;
      if (auto p = parse_part(e); !p && e.find('-') != std::string::npos) {
        return Result<ProcessStructure>::failure(location(out.source, l.line_number) +
                                                 p.error().message);
      }
    }
  }
  return out;
}

namespace {

// A process line whose elements named subassemblies: the alternatives for its part
// sequence (a subassembly may act through more than one part).
struct ProcessLineAlternatives {
  std::string label;
  std::vector<std::vector<int>> alternatives;
};

struct Unit {
  std::vector<ProcessLineAlternatives> lines;  // one alternative when explicit
};

class Fuser {
 public:
  Fuser(const LiaisonGraph& visual, const ProcessStructure& process, const AssemblyStore* store,
        const FusionOptions& options)
      : visual_(visual), process_(process), store_(store), options_(options) {}

  Result<FusionResult> run() {
    if (auto s = options_.validate(); !s) return Result<FusionResult>::failure(s.error().message);
    // Step 1: complete the process graph with the subassemblies it names.
    auto top = expand(process_.lines.front().name, process_.lines.front().line_number);
    if (!top) return Result<FusionResult>::failure(top.error().message);
    std::vector<ProcessLineAlternatives> explicit_lines, composite_lines;
    for (auto& l : top->lines) {
      (l.alternatives.size() == 1 && !composite_.count(l.label + "#" + key(l.alternatives[0]))
           ? explicit_lines
           : composite_lines)
          .push_back(l);
    }
    report_.push_back("step 1: the process graph has " + std::to_string(top->lines.size()) +
                      " lines");
    visual_to_process_.assign(visual_.size(), -1);
    std::vector<bool> visual_done(visual_.lines().size(), false);
    fused_lines_ = visual_.lines();
    fused_parts_ = visual_.parts();
    // Step 2: visual lines identical to lines of known subassemblies bind identities.
    std::vector<bool> process_done(explicit_lines.size(), false);
    while (true) {
      bool progress = false;
      int fallback = -1, fallback_visual = -1;
      for (std::size_t p = 0; p < explicit_lines.size(); ++p) {
        if (process_done[p]) continue;
        const auto& seq = explicit_lines[p].alternatives[0];
        std::vector<int> candidates;
        for (std::size_t v = 0; v < visual_.lines().size(); ++v) {
          if (!visual_done[v] && same_line(visual_.lines()[v], seq)) {
            candidates.push_back(static_cast<int>(v));
          }
        }
        if (candidates.size() == 1) {
          bind(visual_.lines()[candidates[0]], seq, explicit_lines[p].label, candidates[0]);
          visual_done[candidates[0]] = process_done[p] = true;
          progress = true;
        } else if (!candidates.empty() && fallback < 0) {
          fallback = static_cast<int>(p);
          fallback_visual = candidates[0];
        }
      }
      if (!progress && fallback >= 0) {
        bind(visual_.lines()[fallback_visual], explicit_lines[fallback].alternatives[0],
             explicit_lines[fallback].label, fallback_visual);
        visual_done[fallback_visual] = process_done[fallback] = true;
        progress = true;
      }
      if (!progress) break;
    }
    for (std::size_t p = 0; p < explicit_lines.size(); ++p) {
      if (!process_done[p]) composite_lines.push_back(explicit_lines[p]);
    }
    // Step 3: the remaining process lines (subassemblies replaced by their function parts)
    // complete the remaining visual lines with small parts the camera missed.
    for (const auto& pl : composite_lines) {
      int best_visual = -1;
      std::vector<int> best_embedding;
      const std::vector<int>* best_seq = nullptr;
      for (const auto& seq : pl.alternatives) {
        for (std::size_t v = 0; v < visual_.lines().size(); ++v) {
          if (visual_done[v]) continue;
          std::vector<int> embedding;
          if (!embed(visual_.lines()[v], seq, embedding)) continue;
          if (best_visual < 0 || missing(embedding) < missing(best_embedding)) {
            best_visual = static_cast<int>(v);
            best_embedding = embedding;
            best_seq = &seq;
          }
        }
      }
      if (best_visual < 0) {
        report_.push_back("step 3: process line " + pl.label + " (" + text(pl.alternatives[0]) +
                          ") matches no remaining visual line");
        continue;
      }
      visual_done[best_visual] = true;
      enrich(best_visual, *best_seq, best_embedding, pl.label);
    }
    for (std::size_t v = 0; v < visual_done.size(); ++v) {
      if (!visual_done[v]) {
        report_.push_back("visual line A" + std::to_string(v + 1) +
                          " is not explained by the process; kept as seen");
      }
    }
    auto fused = LiaisonGraph::make(fused_parts_, fused_lines_);
    if (!fused) {
      return Result<FusionResult>::failure("the fused liaison graph is not valid: " +
                                           fused.error().message);
    }
    return FusionResult{std::move(fused).value(), report_};
  }

 private:
  static std::string key(const std::vector<int>& seq) {
    std::string k;
    for (int v : seq) k += std::to_string(v) + ",";
    return k;
  }

  std::string text(const std::vector<int>& seq) const {
    std::string t;
    for (int v : seq) t += (t.empty() ? "" : " - ") + to_string(nodes_[v]);
    return t;
  }

  int node_for_token(const Part& part, const std::string& scope) {
    if (!part.id.empty()) {
      auto [it, fresh] = named_nodes_.emplace(scope + "|" + to_string(part), nodes_.size());
      if (fresh) nodes_.push_back(part);
      return static_cast<int>(it->second);
    }
    nodes_.push_back(part);
    return static_cast<int>(nodes_.size()) - 1;
  }

  // The lines of a named (sub)assembly, over process nodes.
  Result<Unit> expand(const std::string& name, int line_number) {
    if (auto it = units_.find(name); it != units_.end()) return it->second;
    if (!expanding_.insert(name).second) {
      return Result<Unit>::failure(location(process_.source, line_number) + "\"" + name +
                                   "\" contains itself");
    }
    Unit unit;
    bool in_text = false;
    for (const auto& pl : process_.lines) {
      if (pl.name != name) continue;
      in_text = true;
      auto line = expand_line(pl, unit);
      if (!line) return Result<Unit>::failure(line.error().message);
    }
    if (!in_text) {
      if (store_ == nullptr) {
        return Result<Unit>::failure(location(process_.source, line_number) + "\"" + name +
                                     "\" is neither a part nor an assembly named in the process");
      }
      auto g = store_->graph_by_name(name);
      if (!g) {
        return Result<Unit>::failure(location(process_.source, line_number) + "\"" + name +
                                     "\" is neither a part nor a known assembly (" +
                                     g.error().message + ")");
      }
      report_.push_back("step 1: " + name +
                        " retrieved from the assembly store: " + g->print("; "));
      std::vector<int> index;
      for (const Part& p : g->parts()) {
        Part q = p;
        index.push_back(node_for_token(q, "store:" + name));
      }
      for (const auto& l : g->lines()) {
        std::vector<int> seq;
        for (int v : l) seq.push_back(index[v]);
        unit.lines.push_back({name, {seq}});
      }
    }
    expanding_.erase(name);
    units_[name] = unit;
    return unit;
  }

  // Use of the parts of a subassembly (its first alternatives) to find free ports.
  struct Use {
    std::map<int, int> ports;  // node -> bolts through / into it
  };

  Status expand_line(const ProcessLine& pl, Unit& unit) {
    std::vector<std::vector<std::vector<int>>> positions;  // alternatives per element group
    bool composite = false;
    for (std::size_t i = 0; i < pl.elements.size(); ++i) {
      const std::string& e = pl.elements[i];
      const bool is_name = std::any_of(process_.lines.begin(), process_.lines.end(),
                                       [&](const ProcessLine& l) { return l.name == e; });
      std::optional<Part> part;
      if (!is_name && looks_like_token(e)) {
        if (auto p = parse_part(e)) part = *p;
      }
      if (part) {
        positions.push_back({{node_for_token(*part, "text")}});
        continue;
      }
      composite = true;
      auto sub = expand(e, pl.line_number);
      if (!sub) return Status::failure(sub.error().message);
      Unit s = *sub;
      const bool first = i == 0;
      const bool last = i + 1 == pl.elements.size() && i > 0;
      // Port use inside the subassembly.
      std::map<int, int> used;
      std::map<int, bool> closed;
      for (const auto& l : s.lines) {
        const auto& seq = l.alternatives[0];
        for (std::size_t k = 1; k < seq.size(); ++k) ++used[seq[k]];
        if (seq.size() > 1) closed[seq[0]] = type_of(nodes_[seq.back()])->consumes_thread;
      }
      if (first) {
        // A bolt subassembly: its bolt's line continues on this line.
        int chosen = -1;
        for (std::size_t k = 0; k < s.lines.size(); ++k) {
          const int head = s.lines[k].alternatives[0][0];
          if (type_of(nodes_[head])->function == PartFunction::bolt && !closed[head]) {
            chosen = static_cast<int>(k);
            break;
          }
        }
        if (chosen < 0) {
          return Status::failure(location(process_.source, pl.line_number) + "\"" + e +
                                 "\" has no bolt with thread left to be the bolt part");
        }
        positions.push_back(s.lines[chosen].alternatives);
        s.lines.erase(s.lines.begin() + chosen);
      } else {
        std::vector<std::vector<int>> candidates;
        for (std::size_t v = 0; v < nodes_.size(); ++v) {
          bool in_sub = false;
          for (const auto& l : s.lines) {
            for (int x : l.alternatives[0]) in_sub = in_sub || x == static_cast<int>(v);
          }
          if (!in_sub) continue;
          const PartType* t = type_of(nodes_[v]);
          const int u = used[static_cast<int>(v)];
          const bool misc_ok = t->function == PartFunction::misc && u < t->holes;
          const bool nut_ok = t->function == PartFunction::nut && u < t->threads;
          if ((last && nut_ok) || (!last && misc_ok) || (last && misc_ok && !nut_ok)) {
            candidates.push_back({static_cast<int>(v)});
          }
        }
        // Nut parts first at the end of a line, misc parts between.
        if (candidates.empty()) {
          return Status::failure(location(process_.source, pl.line_number) + "\"" + e +
                                 "\" has no free " + (last ? "thread" : "hole") +
                                 " to act in position " + std::to_string(i + 1));
        }
        positions.push_back(candidates);
      }
      for (auto& l : s.lines) unit.lines.push_back(std::move(l));
    }
    // Cartesian product of the alternatives (bounded).
    std::vector<std::vector<int>> alternatives{{}};
    for (const auto& options : positions) {
      std::vector<std::vector<int>> next;
      for (const auto& prefix : alternatives) {
        for (const auto& o : options) {
          if (next.size() >= 256) break;
          auto seq = prefix;
          seq.insert(seq.end(), o.begin(), o.end());
          next.push_back(std::move(seq));
        }
      }
      alternatives = std::move(next);
    }
    if (composite) {
      for (const auto& a : alternatives) composite_.insert(pl.name + "#" + key(a));
    }
    unit.lines.push_back({pl.name, std::move(alternatives)});
    return ok_status();
  }

  bool consistent(int v, int p) const {
    if (!compatible(visual_.parts()[v], nodes_[p])) return false;
    if (visual_to_process_[v] >= 0) return visual_to_process_[v] == p;
    auto it = process_to_visual_.find(p);
    return it == process_to_visual_.end() || it->second == v;
  }

  bool same_line(const std::vector<int>& v, const std::vector<int>& p) const {
    if (v.size() != p.size()) return false;
    std::map<int, int> local;
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (!consistent(v[i], p[i])) return false;
    }
    return true;
  }

  void bind(const std::vector<int>& v, const std::vector<int>& p, const std::string& label,
            int visual_line) {
    std::string eq;
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (visual_to_process_[v[i]] < 0 && !visual_.parts()[v[i]].id.empty() &&
          !nodes_[p[i]].id.empty()) {
        eq += (eq.empty() ? "" : ", ") + to_string(visual_.parts()[v[i]]) + " = " +
              to_string(nodes_[p[i]]);
      }
      visual_to_process_[v[i]] = p[i];
      process_to_visual_[p[i]] = v[i];
    }
    report_.push_back("step 2: A" + std::to_string(visual_line + 1) + " is " + label + " (" +
                      text(p) + ")" + (eq.empty() ? "" : ": " + eq));
  }

  // Embeds visual line v into process sequence p in order (embedding[i] = position of p
  // matched by v[i]); every part of p left out must be small.
  bool embed(const std::vector<int>& v, const std::vector<int>& p,
             std::vector<int>& embedding) const {
    embedding.assign(v.size(), -1);
    std::function<bool(std::size_t, std::size_t)> go = [&](std::size_t i, std::size_t j) {
      if (i == v.size()) {
        for (std::size_t k = j; k < p.size(); ++k) {
          if (!small(p[k])) return false;
        }
        return true;
      }
      for (std::size_t k = j; k < p.size(); ++k) {
        if (consistent(v[i], p[k])) {
          embedding[i] = static_cast<int>(k);
          if (go(i + 1, k + 1)) return true;
        }
        if (!small(p[k])) return false;  // only small parts may be skipped
      }
      return false;
    };
    embedding.push_back(static_cast<int>(p.size()));  // sentinel: length of p
    embedding.pop_back();
    const bool ok = go(0, 0);
    if (ok) embedding.push_back(static_cast<int>(p.size()));
    return ok;
  }

  static int missing(const std::vector<int>& embedding) {
    return embedding.back() - static_cast<int>(embedding.size() - 1);
  }

  bool small(int p) const {
    const PartType* t = type_of(nodes_[p]);
    return t->function != PartFunction::bolt && !t->consumes_thread &&
           t->thickness <= options_.small_part_max_thickness;
  }

  void enrich(int visual_line, const std::vector<int>& p, const std::vector<int>& embedding,
              const std::string& label) {
    const auto& v = visual_.lines()[visual_line];
    std::vector<int> line;
    std::string added;
    std::size_t i = 0;
    for (std::size_t k = 0; k < p.size(); ++k) {
      if (i < v.size() && embedding[i] == static_cast<int>(k)) {
        visual_to_process_[v[i]] = p[k];
        process_to_visual_[p[k]] = v[i];
        line.push_back(v[i++]);
        continue;
      }
      Part part = nodes_[p[k]];
      // Keep the process identity only when the visual graph does not use it.
      for (const Part& q : fused_parts_) {
        if (q == part) part.id.clear();
      }
      fused_parts_.push_back(part);
      line.push_back(static_cast<int>(fused_parts_.size()) - 1);
      added += (added.empty() ? "" : ", ") + to_string(part);
    }
    fused_lines_[visual_line] = line;
    std::string fused;
    for (int x : line) fused += (fused.empty() ? "" : " - ") + to_string(fused_parts_[x]);
    report_.push_back("step 3: A" + std::to_string(visual_line + 1) + " matches " + label + " (" +
                      text(p) + ")" + (added.empty() ? "" : "; small parts added: " + added) +
                      " -> A" + std::to_string(visual_line + 1) + (added.empty() ? "" : "*") +
                      ": " + fused);
  }

  const LiaisonGraph& visual_;
  const ProcessStructure& process_;
  const AssemblyStore* store_;
  FusionOptions options_;
  std::vector<Part> nodes_;
  std::map<std::string, std::size_t> named_nodes_;
  std::map<std::string, Unit> units_;
  std::set<std::string> expanding_;
  std::set<std::string> composite_;
  std::vector<int> visual_to_process_;
  std::map<int, int> process_to_visual_;
  std::vector<Part> fused_parts_;
  std::vector<std::vector<int>> fused_lines_;
  std::vector<std::string> report_;
};

}  // namespace

Result<FusionResult> fuse(const LiaisonGraph& visual, const ProcessStructure& process,
                          const AssemblyStore* store, const FusionOptions& options) {
  if (process.lines.empty()) return Result<FusionResult>::failure("the process has no lines");
  return Fuser(visual, process, store, options).run();
}

}  // namespace werkbank::assembly
