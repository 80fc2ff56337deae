#pragma once
// Liaison graphs (Bourjault; thesis p. 138-139): the parts of an assembly and which bolt
// passes through / screws into which part, in order from the bolt head. Written as one line
// per bolt, parts joined by " - " (docs/streams.md, "Liaison graphs"):
//
//   bolt#1 - rhomb-nut - bar5 - cube#1
//   bolt#2 - cube#1
//   bolt#3 - bar5 - cube#2            <- bar5 here is another bar unless both say bar5#x
//
// A part occurring on several lines carries the same identity on each. Parts without an
// identity occur on one line only. canonical() renames identities so that isomorphic graphs
// print the same text; canonical_key() is that text on one line, the key under which the
// database finds an assembly. The canonical form is exact (a canonical labelling found by
// partition refinement and a complete search over the remaining ties), not a hash.
//
//   auto g = LiaisonGraph::from_assembly(*parse_assembly("(bolt#2 misc:(bolt#1 bar3 cube#1)
//   nut:(bolt#3 cube#2))")); g.print();            // "bolt#1 - bar3#1 - cube#1\nbolt#2 - bar3#1 -
//   cube#2\nbolt#3 - cube#2" g.canonical_key();    // the same for all three descriptions of
//   Fig. 2.5

#include <string>
#include <string_view>
#include <vector>

#include "werkbank/assembly/assembly.hpp"

namespace werkbank::assembly {

class LiaisonGraph {
 public:
  LiaisonGraph() = default;
  // The liaison graph of a structural description (thesis p. 139: misc and nut
  // subassemblies are replaced by their function part, a bolt subassembly by all parts on
  // its bolt). Parts without identity that occur on several lines get the smallest free
  // identity of their kind.
  static LiaisonGraph from_assembly(const Assembly& assembly);
  // Lines separated by newlines or ';'; empty lines and '#' comments are skipped. Errors
  // name the line (1-based, after `source:` when given) and the reason: "line 2: wood-bar3#1
  // is on 4 bolts but has 3 holes".
  static Result<LiaisonGraph> parse(std::string_view text, std::string_view source = "",
                                    const Catalogue* catalogue = nullptr);
  // From parts and lines (indices into parts, bolt first), validated like parse.
  static Result<LiaisonGraph> make(std::vector<Part> parts, std::vector<std::vector<int>> lines,
                                   const Catalogue* catalogue = nullptr);

  const std::vector<Part>& parts() const { return parts_; }
  const std::vector<std::vector<int>>& lines() const { return lines_; }
  std::size_t size() const { return parts_.size(); }
  bool empty() const { return parts_.empty(); }

  // One line per bolt, lines joined by `separator`.
  std::string print(std::string_view separator = "\n") const;
  std::vector<std::string> line_texts() const;

  // The same graph with identities renamed canonically and lines in canonical order:
  // isomorphic graphs give identical canonical() text.
  LiaisonGraph canonical() const;
  // canonical().print("; ")
  std::string canonical_key() const;

  // Same parts (with identities) and the same lines, in any line order.
  friend bool operator==(const LiaisonGraph& a, const LiaisonGraph& b);

 private:
  std::vector<Part> parts_;
  std::vector<std::vector<int>> lines_;
};

// Whether there is a bijection between the parts, preserving colour and type, that maps the
// lines of one onto the lines of the other in order (identities do not matter).
bool isomorphic(const LiaisonGraph& a, const LiaisonGraph& b);
// The same test by Boost.Graph's isomorphism() on an equivalent plain graph (baseline for
// bench/assembly_canonical.cpp and a cross-check in the tests).
bool isomorphic_by_boost(const LiaisonGraph& a, const LiaisonGraph& b);

// Notation or liaison lines: text with '(' or '[' is parsed as notation, otherwise as
// liaison lines separated by ';' or newlines (`werkbank assembly same`).
Result<LiaisonGraph> parse_structure(std::string_view text, const Catalogue* catalogue = nullptr);

}  // namespace werkbank::assembly
