// The canonical key as it was computed before issue 33 (colour refinement by whole rounds of
// sorted signatures, then a complete search over the remaining ties pruned only by the
// automorphisms found between equal leaves). Kept as the baseline of
// bench/assembly_canonical.cpp and as the reference the tests compare today's keys with:
// for every connected graph the two give the same key (canonical_form.hpp).
#include <algorithm>
#include <map>
#include <optional>
#include <set>

#include "werkbank/assembly/canonical_form.hpp"

namespace werkbank::assembly {

// The liaison graph as a vertex-coloured graph with labelled arcs bolt -> part (label: the
// position on the bolt). Colour refinement (1-dimensional Weisfeiler-Leman) splits the
// parts by kind and neighbourhood; the remaining ties are individualised one vertex at a
// time and the search tree is explored completely, pruned only by automorphisms found on
// the way (equal leaves), as in McKay's canonical labelling. The canonical text is the
// smallest leaf text, so it is exact: equal texts mean isomorphic graphs and vice versa.

namespace {

class CompleteSearch {
 public:
  CompleteSearch(const LiaisonGraph& g, std::size_t node_budget)
      : g_(g), n_(static_cast<int>(g.size())), budget_(node_budget) {
    std::vector<std::string> kinds;
    for (const auto& p : g.parts()) kinds.push_back(p.kind());
    std::vector<std::string> sorted = kinds;
    std::sort(sorted.begin(), sorted.end());
    sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
    initial_.resize(n_);
    for (int v = 0; v < n_; ++v) {
      initial_[v] = static_cast<int>(std::lower_bound(sorted.begin(), sorted.end(), kinds[v]) -
                                     sorted.begin());
    }
    out_.resize(n_);
    in_.resize(n_);
    head_line_.assign(n_, -1);
    occurrences_.assign(n_, 0);
    for (std::size_t l = 0; l < g.lines().size(); ++l) {
      const auto& line = g.lines()[l];
      head_line_[line[0]] = static_cast<int>(l);
      for (int v : line) ++occurrences_[v];
      for (std::size_t i = 1; i < line.size(); ++i) {
        out_[line[0]].push_back({static_cast<int>(i), line[i]});
        in_[line[i]].push_back({static_cast<int>(i), line[0]});
      }
    }
  }

  // False when the search needed more than the budget's nodes.
  bool run() {
    std::vector<int> colours = initial_;
    refine(colours);
    search(colours, {});
    return !exhausted_;
  }

  const std::string& text() const { return best_text_; }
  const std::vector<int>& order() const { return best_order_; }  // vertex -> rank

 private:
  // Refines until stable; colours become ranks 0..k-1 ordered consistently.
  void refine(std::vector<int>& colours) const {
    int classes = count(colours);
    std::vector<std::vector<int>> sig(n_);
    while (true) {
      for (int v = 0; v < n_; ++v) {
        auto& s = sig[v];
        s.clear();
        s.push_back(colours[v]);
        s.push_back(-1);
        for (auto [label, w] : out_[v]) {
          s.push_back(label);
          s.push_back(colours[w]);
        }
        s.push_back(-2);
        std::vector<std::pair<int, int>> ins;
        for (auto [label, b] : in_[v]) ins.push_back({label, colours[b]});
        std::sort(ins.begin(), ins.end());
        for (auto [label, c] : ins) {
          s.push_back(label);
          s.push_back(c);
        }
      }
      std::vector<int> idx(n_);
      for (int v = 0; v < n_; ++v) idx[v] = v;
      std::sort(idx.begin(), idx.end(), [&](int a, int b) { return sig[a] < sig[b]; });
      std::vector<int> next(n_);
      int rank = -1;
      for (int i = 0; i < n_; ++i) {
        if (i == 0 || sig[idx[i]] != sig[idx[i - 1]]) ++rank;
        next[idx[i]] = rank;
      }
      colours = std::move(next);
      const int now = rank + 1;
      if (now == classes) return;
      classes = now;
    }
  }

  static int count(const std::vector<int>& colours) {
    std::set<int> s(colours.begin(), colours.end());
    return static_cast<int>(s.size());
  }

  void search(std::vector<int> colours, std::vector<int> prefix) {
    if (exhausted_ || ++nodes_ > budget_) {
      exhausted_ = true;
      return;
    }
    // The first smallest colour class with several vertices is the target cell.
    std::vector<int> size(n_ + 1, 0);
    for (int c : colours) ++size[c];
    int target = -1;
    for (int c = 0; c < n_; ++c) {
      if (size[c] > 1) {
        target = c;
        break;
      }
    }
    if (target < 0) {
      leaf(colours);
      return;
    }
    std::vector<int> cell;
    for (int v = 0; v < n_; ++v) {
      if (colours[v] == target) cell.push_back(v);
    }
    std::vector<int> tried;
    for (int v : cell) {
      if (!tried.empty() && equivalent_to_tried(v, tried, prefix)) continue;
      std::vector<int> next(n_);
      for (int u = 0; u < n_; ++u) next[u] = 2 * colours[u] + (colours[u] == target && u != v);
      refine(next);
      std::vector<int> p = prefix;
      p.push_back(v);
      search(std::move(next), std::move(p));
      tried.push_back(v);
    }
  }

  // Whether an automorphism found so far that fixes `prefix` pointwise maps v into the
  // orbit of a vertex already tried.
  bool equivalent_to_tried(int v, const std::vector<int>& tried,
                           const std::vector<int>& prefix) const {
    std::vector<int> parent(n_);
    for (int i = 0; i < n_; ++i) parent[i] = i;
    auto find = [&](int x) {
      while (parent[x] != x) x = parent[x] = parent[parent[x]];
      return x;
    };
    bool any = false;
    for (const auto& gamma : automorphisms_) {
      bool fixes = true;
      for (int p : prefix) fixes = fixes && gamma[p] == p;
      if (!fixes) continue;
      any = true;
      for (int x = 0; x < n_; ++x) parent[find(x)] = find(gamma[x]);
    }
    if (!any) return false;
    for (int t : tried) {
      if (find(t) == find(v)) return true;
    }
    return false;
  }

  void leaf(const std::vector<int>& rank) {
    // Lines in the order of their heads' ranks; shared parts numbered per kind by rank.
    std::vector<int> by_rank(n_);
    for (int v = 0; v < n_; ++v) by_rank[rank[v]] = v;
    std::vector<std::string> ids(n_);
    std::map<int, int> counter;
    for (int r = 0; r < n_; ++r) {
      const int v = by_rank[r];
      if (occurrences_[v] >= 2) ids[v] = std::to_string(++counter[initial_[v]]);
    }
    std::string text;
    std::vector<int> layout;
    std::vector<int> line_order;
    for (int r = 0; r < n_; ++r) {
      const int v = by_rank[r];
      if (head_line_[v] < 0) continue;
      line_order.push_back(head_line_[v]);
      if (!text.empty()) text += "; ";
      const auto& line = g_.lines()[head_line_[v]];
      for (std::size_t i = 0; i < line.size(); ++i) {
        if (i > 0) text += " - ";
        text += g_.parts()[line[i]].kind();
        if (!ids[line[i]].empty()) {
          text += '#';
          text += ids[line[i]];
        }
        layout.push_back(line[i]);
      }
    }
    if (best_order_.empty() || text < best_text_) {
      best_text_ = std::move(text);
      best_layout_ = std::move(layout);
      best_order_ = rank;
      best_ids_ = std::move(ids);
      best_lines_ = std::move(line_order);
    } else if (text == best_text_) {
      std::vector<int> gamma(n_, -1);
      for (std::size_t k = 0; k < layout.size(); ++k) gamma[layout[k]] = best_layout_[k];
      automorphisms_.push_back(std::move(gamma));
    }
  }

 private:
  const LiaisonGraph& g_;
  int n_;
  std::vector<int> initial_;
  std::vector<std::vector<std::pair<int, int>>> out_, in_;
  std::vector<int> head_line_;
  std::vector<int> occurrences_;
  std::string best_text_;
  std::vector<int> best_layout_;
  std::vector<int> best_order_;
  std::vector<std::string> best_ids_;
  std::vector<int> best_lines_;
  std::vector<std::vector<int>> automorphisms_;
  std::size_t budget_;
  std::size_t nodes_ = 0;
  bool exhausted_ = false;
};

}  // namespace

std::optional<std::string> canonical_key_by_complete_search(const LiaisonGraph& g,
                                                            std::size_t node_budget) {
  if (g.empty()) return std::string();
  CompleteSearch search(g, node_budget);
  if (!search.run()) return std::nullopt;
  return search.text();
}

}  // namespace werkbank::assembly
