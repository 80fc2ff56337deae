// The canonical form of liaison graphs (liaison.hpp): each connected component is given a
// canonical labelling by partition refinement and individualisation (McKay's scheme, as in
// nauty), and the components' texts are sorted and numbered on.
//
// The liaison graph is a vertex-coloured graph with labelled arcs bolt -> part (label: the
// position on the bolt). The search tree is the one the key has always been defined by:
// colour refinement in whole rounds (1-dimensional Weisfeiler-Leman; each round orders a
// cell's vertices by their own colour, the colours of the parts on their line in order and
// the sorted (position, colour) pairs of the bolts they are on), the first non-singleton cell
// as the target, its vertices individualised one at a time, and the smallest leaf text as
// the key. What keeps it fast on symmetric graphs:
//   - refinement recomputes only the cells next to the vertices whose cell split in the last
//     round, and only for those vertices ("all but the largest" new cell, as in nauty); the
//     ordered partition it ends in is the same as that of whole rounds;
//   - interchangeable lines (the same parts at the same positions, apart from parts that are
//     on no other line) are known automorphisms from the start;
//   - children of a node in one orbit of the automorphisms found so far that fix the node's
//     path are skipped, and a leaf equal to the first or the best leaf proves the rest of its
//     subtree is a copy of one explored before, so the search jumps back to where the two
//     paths part (McKay 1981, "Practical graph isomorphism", the automorphism pruning of
//     nauty);
//   - the components of a disconnected graph are canonised separately.
// The key is exact: equal texts mean isomorphic graphs and vice versa.
#include <algorithm>
#include <cassert>
#include <map>
#include <numeric>

#include "werkbank/assembly/canonical_form.hpp"
#include "werkbank/assembly/liaison.hpp"

namespace werkbank::assembly {

namespace {

// A connected graph in local indices.
struct Local {
  int n = 0;
  std::vector<int> kind;                              // rank of the part's kind in the graph
  std::vector<const Part*> part;                      // for the text
  std::vector<std::vector<int>> lines;                // local vertices, bolt first
  std::vector<std::vector<std::pair<int, int>>> out;  // bolt -> (position, part)
  std::vector<std::vector<std::pair<int, int>>> in;   // part -> (position, bolt)
  std::vector<int> head_line;                         // line a vertex begins, or -1
  std::vector<int> occurrences;                       // lines a vertex is on
};

// An ordered partition: lab lists the vertices cell by cell; a cell's colour is the position
// where it starts, so splitting a cell leaves every other colour as it was.
struct Partition {
  std::vector<int> lab;   // position -> vertex
  std::vector<int> pos;   // vertex -> position
  std::vector<int> cell;  // vertex -> start of its cell
  std::vector<int> len;   // start of a cell -> its size
};

// An automorphism by the points it moves.
using Moves = std::vector<std::pair<int, int>>;

struct Leaf {
  std::string text;
  std::vector<int> lab;   // rank -> vertex
  std::vector<int> pos;   // vertex -> rank
  std::vector<int> path;  // the individualised vertices
};

class Search {
 public:
  explicit Search(const Local& g) : g_(g), n_(g.n) {
    vmark_.assign(n_, 0);
    cmark_.assign(n_, 0);
    members_.resize(n_);
    in_path_.assign(n_, 0);
    add_interchangeable_lines();
  }

  void run() {
    Partition p;
    p.lab.resize(n_);
    std::iota(p.lab.begin(), p.lab.end(), 0);
    std::stable_sort(p.lab.begin(), p.lab.end(),
                     [&](int a, int b) { return g_.kind[a] < g_.kind[b]; });
    p.pos.resize(n_);
    p.cell.resize(n_);
    p.len.assign(n_, 0);
    for (int i = 0; i < n_; ++i) {
      const int v = p.lab[i];
      p.pos[v] = i;
      const bool starts = i == 0 || g_.kind[p.lab[i - 1]] != g_.kind[v];
      p.cell[v] = starts ? i : p.cell[p.lab[i - 1]];
      ++p.len[p.cell[v]];
    }
    refine(p, {}, true);
    search(p, 0);
  }

  const Leaf& best() const { return best_; }
  // Per vertex: its number among the shared parts of its kind in the best leaf, or 0.
  std::vector<int> ids(const std::vector<int>& lab) const {
    std::vector<int> ids(n_, 0);
    std::map<int, int> counter;
    for (int v : lab)
      if (g_.occurrences[v] >= 2) ids[v] = ++counter[g_.kind[v]];
    return ids;
  }

 private:
  // Lines with the same bolt kind and, position by position, the same shared part or a part
  // of the same kind that is on no other line, can be swapped: an automorphism known before
  // the search (the seven bolts through one bar, the lone cubes of a table).
  void add_interchangeable_lines() {
    std::map<std::vector<int>, std::vector<int>> by_shape;
    for (std::size_t l = 0; l < g_.lines.size(); ++l) {
      const auto& line = g_.lines[l];
      std::vector<int> shape{g_.kind[line[0]]};
      for (std::size_t i = 1; i < line.size(); ++i) {
        const int v = line[i];
        shape.push_back(g_.occurrences[v] >= 2 ? v + 1 : -(g_.kind[v] + 1));
      }
      by_shape[shape].push_back(static_cast<int>(l));
    }
    for (const auto& [shape, lines] : by_shape) {
      for (std::size_t k = 1; k < lines.size(); ++k) {
        const auto& a = g_.lines[lines[k - 1]];
        const auto& b = g_.lines[lines[k]];
        Moves moves;
        for (std::size_t i = 0; i < a.size(); ++i) {
          if (a[i] == b[i]) continue;
          moves.push_back({a[i], b[i]});
          moves.push_back({b[i], a[i]});
        }
        automorphisms_.push_back(std::move(moves));
      }
    }
  }

  // Appends the signature of v under the current colours to sig_: the colours of the parts
  // on its line in order, then the sorted (position, colour) of the bolts it is on. (Its own
  // colour, the first element of the whole-round signature, is the same within a cell.)
  void signature(const Partition& p, int v) {
    sig_.push_back(-1);
    for (auto [label, w] : g_.out[v]) {
      sig_.push_back(label);
      sig_.push_back(p.cell[w]);
    }
    sig_.push_back(-2);
    pairs_.clear();
    for (auto [label, b] : g_.in[v]) pairs_.push_back({label, p.cell[b]});
    std::sort(pairs_.begin(), pairs_.end());
    for (auto [label, c] : pairs_) {
      sig_.push_back(label);
      sig_.push_back(c);
    }
  }

  struct Entry {
    int vertex;  // -1: the vertices of the cell next to nothing that changed
    std::size_t offset, size;
  };

  bool less(const Entry& a, const Entry& b) const {
    return std::lexicographical_compare(sig_.begin() + a.offset, sig_.begin() + a.offset + a.size,
                                        sig_.begin() + b.offset, sig_.begin() + b.offset + b.size);
  }
  bool equal(const Entry& a, const Entry& b) const {
    return a.size == b.size && std::equal(sig_.begin() + a.offset, sig_.begin() + a.offset + a.size,
                                          sig_.begin() + b.offset);
  }

  // Refines until no cell splits. `changed`: the vertices whose cell split last (all but one
  // of the new cells of each split); `all`: recompute every cell (the first refinement).
  // A cell's vertices next to no changed vertex had equal signatures and still have (their
  // neighbours' colours changed alike), so one of them stands for all.
  void refine(Partition& p, std::vector<int> changed, bool all) {
    std::vector<std::pair<int, std::vector<Entry>>> splits;
    while (true) {
      ++stamp_;
      touched_cells_.clear();
      auto touch = [&](int y) {
        if (vmark_[y] == stamp_) return;
        vmark_[y] = stamp_;
        const int s = p.cell[y];
        if (p.len[s] == 1) return;
        if (cmark_[s] != stamp_) {
          cmark_[s] = stamp_;
          touched_cells_.push_back(s);
          members_[s].clear();
        }
        members_[s].push_back(y);
      };
      if (all) {
        for (int i = 0; i < n_; ++i) touch(p.lab[i]);
        all = false;
      } else {
        for (int x : changed) {
          for (auto [label, w] : g_.out[x]) touch(w);
          for (auto [label, b] : g_.in[x]) touch(b);
        }
      }
      sig_.clear();
      splits.clear();
      for (int s : touched_cells_) {
        std::vector<Entry> entries;
        for (int v : members_[s]) {
          const std::size_t offset = sig_.size();
          signature(p, v);
          entries.push_back({v, offset, sig_.size() - offset});
        }
        if (static_cast<int>(members_[s].size()) < p.len[s]) {
          int rest = -1;
          for (int i = s; i < s + p.len[s] && rest < 0; ++i)
            if (vmark_[p.lab[i]] != stamp_) rest = p.lab[i];
          const std::size_t offset = sig_.size();
          signature(p, rest);
          entries.push_back({-1, offset, sig_.size() - offset});
        }
        std::stable_sort(entries.begin(), entries.end(),
                         [&](const Entry& a, const Entry& b) { return less(a, b); });
        if (equal(entries.front(), entries.back())) continue;
        splits.push_back({s, std::move(entries)});
      }
      if (splits.empty()) return;
      changed.clear();
      for (auto& [s, entries] : splits) split(p, s, entries, changed);
    }
  }

  // Rewrites cell s in the order of its sorted entries; appends the vertices of every new
  // cell but the largest to `changed`.
  void split(Partition& p, int s, const std::vector<Entry>& entries, std::vector<int>& changed) {
    const int len = p.len[s];
    order_.clear();
    std::vector<int> starts;
    for (std::size_t k = 0; k < entries.size(); ++k) {
      if (k == 0 || !equal(entries[k - 1], entries[k]))
        starts.push_back(static_cast<int>(order_.size()));
      if (entries[k].vertex >= 0) {
        order_.push_back(entries[k].vertex);
        continue;
      }
      for (int i = s; i < s + len; ++i)
        if (vmark_[p.lab[i]] != stamp_) order_.push_back(p.lab[i]);
    }
    starts.push_back(len);
    int largest = 0;
    for (std::size_t c = 1; c + 1 < starts.size(); ++c)
      if (starts[c + 1] - starts[c] > starts[largest + 1] - starts[largest])
        largest = static_cast<int>(c);
    for (std::size_t c = 0; c + 1 < starts.size(); ++c) {
      const int start = s + starts[c];
      p.len[start] = starts[c + 1] - starts[c];
      for (int i = starts[c]; i < starts[c + 1]; ++i) {
        const int v = order_[i];
        p.lab[s + i] = v;
        p.pos[v] = s + i;
        p.cell[v] = start;
        if (static_cast<int>(c) != largest) changed.push_back(v);
      }
    }
  }

  // Gives v a cell of its own at the front of its cell, then refines.
  void individualise(Partition& p, int v) {
    const int s = p.cell[v];
    const int len = p.len[s];
    const int at = p.pos[v];
    std::swap(p.lab[s], p.lab[at]);
    p.pos[p.lab[at]] = at;
    p.pos[v] = s;
    p.len[s] = 1;
    p.len[s + 1] = len - 1;
    for (int i = s + 1; i < s + len; ++i) p.cell[p.lab[i]] = s + 1;
    refine(p, {v}, false);
  }

  // Returns the depth of the node where the search goes on: depth - 1 normally, less when a
  // leaf below proved the rest of an ancestor's subtree explored.
  int search(const Partition& p, int depth) {
    int target = 0;
    while (target < n_ && p.len[target] == 1) target += 1;
    if (target >= n_) return leaf(p, depth);
    const int size = p.len[target];
    std::vector<int> cell(p.lab.begin() + target, p.lab.begin() + target + size);
    std::sort(cell.begin(), cell.end());
    // Orbits, within the cell, of the automorphisms found so far that fix the path.
    std::vector<int> parent(size);
    std::iota(parent.begin(), parent.end(), 0);
    auto find = [&](int x) {
      while (parent[x] != x) x = parent[x] = parent[parent[x]];
      return x;
    };
    std::size_t applied = 0;
    std::vector<int> tried;
    for (int v : cell) {
      for (; applied < automorphisms_.size(); ++applied) {
        const Moves& moves = automorphisms_[applied];
        bool fixes = true;
        for (auto [x, y] : moves) fixes = fixes && !in_path_[x];
        if (!fixes) continue;
        for (auto [x, y] : moves) {
          if (p.cell[x] != target) continue;
          parent[find(p.pos[x] - target)] = find(p.pos[y] - target);
        }
      }
      const int root = find(p.pos[v] - target);
      bool equivalent = false;
      for (int t : tried) equivalent = equivalent || find(p.pos[t] - target) == root;
      if (equivalent) continue;
      Partition q = p;
      individualise(q, v);
      path_.push_back(v);
      in_path_[v] = 1;
      const int resume = search(q, depth + 1);
      in_path_[v] = 0;
      path_.pop_back();
      if (resume < depth) return resume;
      tried.push_back(v);
    }
    return depth - 1;
  }

  std::string text_of(const std::vector<int>& lab) const {
    const std::vector<int> id = ids(lab);
    std::string text;
    for (int v : lab) {
      if (g_.head_line[v] < 0) continue;
      if (!text.empty()) text += "; ";
      const auto& line = g_.lines[g_.head_line[v]];
      for (std::size_t i = 0; i < line.size(); ++i) {
        if (i > 0) text += " - ";
        text += g_.part[line[i]]->kind();
        if (id[line[i]] > 0) {
          text += '#';
          text += std::to_string(id[line[i]]);
        }
      }
    }
    return text;
  }

  // The map that takes the vertex of each rank in `from` to the vertex of that rank in `to`,
  // when it is an automorphism.
  std::optional<Moves> automorphism(const Leaf& from, const Leaf& to) const {
    std::vector<int> gamma(n_);
    for (int v = 0; v < n_; ++v) gamma[v] = to.lab[from.pos[v]];
    for (int v = 0; v < n_; ++v)
      if (g_.kind[gamma[v]] != g_.kind[v]) return std::nullopt;
    for (const auto& line : g_.lines) {
      const int l = g_.head_line[gamma[line[0]]];
      if (l < 0 || g_.lines[l].size() != line.size()) return std::nullopt;
      for (std::size_t i = 0; i < line.size(); ++i)
        if (g_.lines[l][i] != gamma[line[i]]) return std::nullopt;
    }
    Moves moves;
    for (int v = 0; v < n_; ++v)
      if (gamma[v] != v) moves.push_back({v, gamma[v]});
    return moves;
  }

  static int common_depth(const std::vector<int>& a, const std::vector<int>& b) {
    std::size_t k = 0;
    while (k < a.size() && k < b.size() && a[k] == b[k]) ++k;
    return static_cast<int>(k);
  }

  int leaf(const Partition& p, int depth) {
    Leaf here{text_of(p.lab), p.lab, p.pos, path_};
    if (first_.lab.empty()) {
      first_ = here;
      best_ = std::move(here);
      return depth - 1;
    }
    // Equal to the first or the best leaf: the subtree where the paths part is the image of
    // one explored before, so go back there.
    for (const Leaf* other : {&first_, &best_}) {
      if (here.text != other->text) continue;
      if (auto moves = automorphism(here, *other)) {
        automorphisms_.push_back(std::move(*moves));
        return std::min(depth - 1, common_depth(here.path, other->path));
      }
    }
    if (here.text < best_.text) best_ = std::move(here);
    return depth - 1;
  }

  const Local& g_;
  int n_;
  std::vector<Moves> automorphisms_;
  Leaf first_, best_;
  std::vector<int> path_;
  std::vector<char> in_path_;
  // refinement scratch
  unsigned stamp_ = 0;
  std::vector<unsigned> vmark_, cmark_;
  std::vector<std::vector<int>> members_;
  std::vector<int> touched_cells_, order_;
  std::vector<int> sig_;
  std::vector<std::pair<int, int>> pairs_;
};

// The canonical labelling of a whole graph: its components canonised, sorted by their text
// and numbered on (the shared parts of each kind continue their numbers from one component
// to the next).
struct Labelling {
  std::vector<int> order;        // rank -> vertex of the graph
  std::vector<std::string> ids;  // per vertex of the graph
  std::vector<int> lines;        // the graph's lines in canonical order
  std::string text;
};

Labelling canonical_labelling(const LiaisonGraph& g) {
  const int n = static_cast<int>(g.size());
  std::vector<std::string> kinds;
  for (const auto& p : g.parts()) kinds.push_back(p.kind());
  std::vector<std::string> sorted = kinds;
  std::sort(sorted.begin(), sorted.end());
  sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
  std::vector<int> kind(n);
  for (int v = 0; v < n; ++v)
    kind[v] =
        static_cast<int>(std::lower_bound(sorted.begin(), sorted.end(), kinds[v]) - sorted.begin());
  // Components: parts joined by lines.
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (const auto& line : g.lines())
    for (int v : line) parent[find(v)] = find(line[0]);
  std::map<int, int> component_of_root;
  std::vector<int> component(n);
  for (int v = 0; v < n; ++v) {
    auto [it, fresh] =
        component_of_root.emplace(find(v), static_cast<int>(component_of_root.size()));
    component[v] = it->second;
  }
  const int count = static_cast<int>(component_of_root.size());
  std::vector<Local> locals(count);
  std::vector<std::vector<int>> global(count);   // local -> graph vertex
  std::vector<std::vector<int>> line_of(count);  // local line -> graph line
  std::vector<int> local(n);
  for (int v = 0; v < n; ++v) {
    Local& c = locals[component[v]];
    local[v] = c.n++;
    global[component[v]].push_back(v);
    c.kind.push_back(kind[v]);
    c.part.push_back(&g.parts()[v]);
  }
  for (auto& c : locals) {
    c.out.resize(c.n);
    c.in.resize(c.n);
    c.head_line.assign(c.n, -1);
    c.occurrences.assign(c.n, 0);
  }
  for (std::size_t l = 0; l < g.lines().size(); ++l) {
    const auto& line = g.lines()[l];
    const int k = component[line[0]];
    Local& c = locals[k];
    std::vector<int> mapped;
    for (int v : line) mapped.push_back(local[v]);
    c.head_line[mapped[0]] = static_cast<int>(c.lines.size());
    for (int v : mapped) ++c.occurrences[v];
    for (std::size_t i = 1; i < mapped.size(); ++i) {
      c.out[mapped[0]].push_back({static_cast<int>(i), mapped[i]});
      c.in[mapped[i]].push_back({static_cast<int>(i), mapped[0]});
    }
    c.lines.push_back(std::move(mapped));
    line_of[k].push_back(static_cast<int>(l));
  }
  std::vector<Leaf> leaves(count);
  for (int k = 0; k < count; ++k) {
    Search search(locals[k]);
    search.run();
    leaves[k] = search.best();
  }
  std::vector<int> by_text(count);
  std::iota(by_text.begin(), by_text.end(), 0);
  std::stable_sort(by_text.begin(), by_text.end(),
                   [&](int a, int b) { return leaves[a].text < leaves[b].text; });
  Labelling out;
  out.ids.resize(n);
  std::map<int, int> counter;
  for (int k : by_text) {
    const Local& c = locals[k];
    for (int v : leaves[k].lab) {
      const int gv = global[k][v];
      out.order.push_back(gv);
      if (c.occurrences[v] >= 2) out.ids[gv] = std::to_string(++counter[c.kind[v]]);
    }
    for (int v : leaves[k].lab)
      if (c.head_line[v] >= 0) out.lines.push_back(line_of[k][c.head_line[v]]);
  }
  for (int l : out.lines) {
    if (!out.text.empty()) out.text += "; ";
    bool first = true;
    for (int v : g.lines()[l]) {
      if (!first) out.text += " - ";
      first = false;
      out.text += kinds[v];
      if (!out.ids[v].empty()) {
        out.text += '#';
        out.text += out.ids[v];
      }
    }
  }
  return out;
}

}  // namespace

std::size_t component_count(const LiaisonGraph& g) {
  const int n = static_cast<int>(g.size());
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  std::size_t count = g.size();
  for (const auto& line : g.lines())
    for (int v : line) {
      const int a = find(v), b = find(line[0]);
      if (a != b) {
        parent[a] = b;
        --count;
      }
    }
  return count;
}

LiaisonGraph LiaisonGraph::canonical() const {
  if (parts_.empty()) return {};
  const Labelling labelling = canonical_labelling(*this);
  const int n = static_cast<int>(parts_.size());
  std::vector<int> new_index(n);
  std::vector<Part> parts;
  for (int r = 0; r < n; ++r) {
    const int v = labelling.order[r];
    new_index[v] = r;
    Part p = parts_[v];
    p.id = labelling.ids[v];
    parts.push_back(std::move(p));
  }
  std::vector<std::vector<int>> lines;
  for (int l : labelling.lines) {
    std::vector<int> line;
    for (int v : lines_[l]) line.push_back(new_index[v]);
    lines.push_back(std::move(line));
  }
  return *LiaisonGraph::make(std::move(parts), std::move(lines));
}

std::string LiaisonGraph::canonical_key() const {
  if (parts_.empty()) return {};
  return canonical_labelling(*this).text;
}

}  // namespace werkbank::assembly
