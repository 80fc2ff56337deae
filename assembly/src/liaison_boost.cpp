// The Boost.Graph baseline for the isomorphism test: the liaison graph as a plain
// undirected graph with a vertex per part and a "slot" vertex per (line, position), so
// that Boost's isomorphism() with vertex invariants decides exactly what isomorphic()
// decides. Boost types stay in this file.
#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/isomorphism.hpp>
#include <map>

#include "werkbank/assembly/liaison.hpp"

namespace werkbank::assembly {

namespace {

using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS>;

struct Plain {
  Graph graph;
  std::vector<std::size_t> invariant;
};

Plain plain(const LiaisonGraph& g, std::map<std::string, std::size_t>& kinds) {
  Plain p;
  std::size_t slots = 0;
  for (const auto& l : g.lines()) slots += l.size() - 1;
  p.graph = Graph(g.size() + slots);
  for (const auto& part : g.parts()) {
    auto [it, fresh] = kinds.emplace(part.kind(), kinds.size());
    p.invariant.push_back(it->second);
  }
  std::size_t next = g.size();
  for (const auto& l : g.lines()) {
    for (std::size_t i = 1; i < l.size(); ++i, ++next) {
      boost::add_edge(static_cast<std::size_t>(l[0]), next, p.graph);
      boost::add_edge(next, static_cast<std::size_t>(l[i]), p.graph);
      p.invariant.push_back(1000 + i);  // slots: far above any kind
    }
  }
  return p;
}

struct Invariant {
  using argument_type = std::size_t;
  using result_type = std::size_t;
  const std::vector<std::size_t>* values;
  std::size_t max_value;
  std::size_t operator()(std::size_t v) const { return (*values)[v]; }
  std::size_t max() const { return max_value; }
};

}  // namespace

bool isomorphic_by_boost(const LiaisonGraph& a, const LiaisonGraph& b) {
  if (a.size() != b.size() || a.lines().size() != b.lines().size()) return false;
  std::map<std::string, std::size_t> kinds;
  Plain pa = plain(a, kinds);
  Plain pb = plain(b, kinds);
  if (boost::num_vertices(pa.graph) != boost::num_vertices(pb.graph)) return false;
  std::size_t max_invariant = 0;
  for (auto v : pa.invariant) max_invariant = std::max(max_invariant, v + 1);
  for (auto v : pb.invariant) max_invariant = std::max(max_invariant, v + 1);
  std::vector<std::size_t> mapping(boost::num_vertices(pa.graph));
  return boost::isomorphism(
      pa.graph, pb.graph,
      boost::isomorphism_map(boost::make_iterator_property_map(
                                 mapping.begin(), boost::get(boost::vertex_index, pa.graph)))
          .vertex_invariant1(Invariant{&pa.invariant, max_invariant})
          .vertex_invariant2(Invariant{&pb.invariant, max_invariant})
          .vertex_max_invariant(max_invariant));
}

}  // namespace werkbank::assembly
