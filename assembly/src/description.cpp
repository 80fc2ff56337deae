#include "werkbank/assembly/description.hpp"

#include <algorithm>
#include <map>
#include <numeric>

#include "werkbank/assembly/notation.hpp"

namespace werkbank::assembly {

namespace {

using Lines = std::vector<std::vector<int>>;

// Enumerates the descriptions of a set of liaison lines (a subgraph) recursively: choose the
// top-level line; every other line hangs, through the parts it shares, from exactly one
// part of the top line (otherwise the grammar, a tree, cannot describe it with this top);
// the lines hanging from a part form the subassembly that acts through that part; a rhomb
// nut on the top line may close a bolt subassembly (Fig. 7.3). Thesis p. 35, 139.
class Describer {
 public:
  Describer(const LiaisonGraph& g, const DescribeOptions& options) : g_(g), options_(options) {}

  std::vector<Assembly> run() { return describe(g_.lines()); }

 private:
  const PartType* type(int v) const { return type_of(g_.parts()[v]); }

  std::vector<Assembly> describe(Lines lines) {
    Lines key = lines;
    std::sort(key.begin(), key.end());
    if (auto it = memo_.find(key); it != memo_.end()) return it->second;
    std::map<std::string, Assembly> found;
    if (lines.size() == 1 && lines[0].size() == 1) {
      auto a = Assembly::of(g_.parts()[lines[0][0]]);
      if (a) found.emplace(a->notation(), *a);
    }
    for (std::size_t t = 0; t < lines.size() && found.size() < options_.max_descriptions; ++t) {
      describe_with_top(lines, t, found);
    }
    std::vector<Assembly> out;
    for (auto& [text, a] : found) out.push_back(std::move(a));
    memo_.emplace(std::move(key), out);
    return out;
  }

  void describe_with_top(const Lines& lines, std::size_t t,
                         std::map<std::string, Assembly>& found) {
    const auto& top = lines[t];
    if (top.size() < 2) return;
    std::vector<bool> on_top(g_.size(), false);
    for (int v : top) on_top[v] = true;
    // Components of the other lines, connected through parts not on the top line.
    std::vector<std::size_t> others;
    for (std::size_t i = 0; i < lines.size(); ++i) {
      if (i != t) others.push_back(i);
    }
    std::vector<std::size_t> parent(lines.size());
    std::iota(parent.begin(), parent.end(), 0);
    auto find = [&](std::size_t x) {
      while (parent[x] != x) x = parent[x] = parent[parent[x]];
      return x;
    };
    std::map<int, std::size_t> owner;  // part not on top -> a line holding it
    for (std::size_t i : others) {
      for (int v : lines[i]) {
        if (on_top[v]) continue;
        auto [it, fresh] = owner.emplace(v, i);
        if (!fresh) parent[find(i)] = find(it->second);
      }
    }
    std::map<std::size_t, std::vector<int>> attachments;  // component root -> top parts
    for (std::size_t i : others) {
      auto& a = attachments[find(i)];
      for (int v : lines[i]) {
        if (on_top[v] && std::find(a.begin(), a.end(), v) == a.end()) a.push_back(v);
      }
    }
    std::map<int, Lines> hanging;  // top part -> the lines hanging from it
    for (std::size_t i : others) {
      const auto& a = attachments[find(i)];
      if (a.size() != 1) return;  // disconnected, or a cycle through the top line
      hanging[a[0]].push_back(lines[i]);
    }
    const bool complete = type(top.back())->function == PartFunction::nut;
    std::vector<std::size_t> cuts{0};
    for (std::size_t j = 1; j + 1 < top.size(); ++j) {
      const PartType* pt = type(top[j]);
      if (pt->function == PartFunction::nut && !pt->consumes_thread) cuts.push_back(j);
    }
    for (std::size_t cut : cuts) {
      // Options for each component: (assembly, function part index).
      std::vector<std::vector<std::pair<Assembly, int>>> options;
      if (cut == 0) {
        options.push_back({{*Assembly::of(g_.parts()[top[0]]), 0}});
      } else {
        Lines sub{std::vector<int>(top.begin(), top.begin() + static_cast<long>(cut) + 1)};
        for (std::size_t j = 1; j <= cut; ++j) {
          if (auto it = hanging.find(top[j]); it != hanging.end()) {
            sub.insert(sub.end(), it->second.begin(), it->second.end());
          }
        }
        options.push_back(sub_options(sub, top[0]));
      }
      for (std::size_t i = cut + 1; i < top.size(); ++i) {
        auto it = hanging.find(top[i]);
        if (it == hanging.end()) {
          options.push_back({{*Assembly::of(g_.parts()[top[i]]), 0}});
        } else {
          options.push_back(sub_options(it->second, top[i]));
        }
      }
      if (std::any_of(options.begin(), options.end(), [](const auto& o) { return o.empty(); })) {
        continue;
      }
      std::vector<std::size_t> choice(options.size(), 0);
      while (found.size() < options_.max_descriptions) {
        std::vector<Assembly> components;
        std::vector<int> functions;
        for (std::size_t k = 0; k < options.size(); ++k) {
          components.push_back(options[k][choice[k]].first);
          functions.push_back(options[k][choice[k]].second);
        }
        auto a = Assembly::compose(std::move(components), std::move(functions), complete);
        if (a) found.emplace(a->notation(), std::move(a).value());
        std::size_t k = 0;
        while (k < choice.size() && ++choice[k] == options[k].size()) choice[k++] = 0;
        if (k == choice.size()) break;
      }
    }
  }

  // The complete descriptions of a subassembly, each with the index of `function` in it.
  std::vector<std::pair<Assembly, int>> sub_options(const Lines& lines, int function) {
    std::vector<std::pair<Assembly, int>> out;
    for (Assembly& a : describe(lines)) {
      if (!a.is_complete()) continue;
      // The parts of a description are graph parts; find `function` by token and identity
      // (shared parts carry identities), or by elimination among equal tokens.
      int index = -1;
      const Part& p = g_.parts()[function];
      for (std::size_t k = 0; k < a.size(); ++k) {
        if (a.parts()[k] == p) {
          index = static_cast<int>(k);
          break;
        }
      }
      if (index >= 0) out.push_back({std::move(a), index});
    }
    return out;
  }

  const LiaisonGraph& g_;
  DescribeOptions options_;
  std::map<Lines, std::vector<Assembly>> memo_;
};

}  // namespace

std::vector<Assembly> describe(const LiaisonGraph& graph, const DescribeOptions& options) {
  if (graph.empty()) return {};
  return Describer(graph, options).run();
}

std::vector<Assembly> describe(const Assembly& assembly, const DescribeOptions& options) {
  const LiaisonGraph g = LiaisonGraph::from_assembly(assembly);
  // Graph part v is assembly part v; map the graph's tokens back.
  std::map<Part, Part> original;
  for (std::size_t v = 0; v < g.size(); ++v) original[g.parts()[v]] = assembly.parts()[v];
  std::map<std::string, Assembly> out;
  for (const Assembly& d : describe(g, options)) {
    auto back = relabel(d, [&](const Part& p) {
      auto it = original.find(p);
      return it != original.end() ? it->second : p;
    });
    if (back) out.emplace(back->notation(), std::move(back).value());
  }
  std::vector<Assembly> result;
  for (auto& [text, a] : out) result.push_back(std::move(a));
  return result;
}

}  // namespace werkbank::assembly
