// The database's door to assembly/: notation -> liaison graph -> canonical key (thesis
// p. 138-139), the nested subassemblies with their roles, and the exact comparison.
#include "structure.hpp"

#include "werkbank/assembly/assembly.hpp"
#include "werkbank/assembly/canonical_form.hpp"
#include "werkbank/assembly/liaison.hpp"
#include "werkbank/assembly/notation.hpp"

namespace werkbank::db::detail {

namespace {

SubassemblyRole role_of(assembly::Role role) {
  switch (role) {
    case assembly::Role::bolt:
      return SubassemblyRole::bolt;
    case assembly::Role::misc:
      return SubassemblyRole::misc;
    case assembly::Role::nut:
      return SubassemblyRole::nut;
  }
  return SubassemblyRole::misc;
}

bool is_notation(std::string_view text) {
  for (char c : text) {
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r') continue;
    return c == '(' || c == '[';
  }
  return false;
}

}  // namespace

Result<Structure> describe(std::string_view text) {
  Structure s;
  if (is_notation(text)) {
    auto parsed = assembly::parse_assembly(text);
    if (!parsed) return Error{"the notation " + std::string(text) + ": " + parsed.error().message};
    const assembly::Assembly& a = parsed.value();
    const auto graph = assembly::LiaisonGraph::from_assembly(a);
    s.liaison_lines = graph.line_texts();
    s.canonical_key = graph.canonical_key();
    s.notation = std::string(text);
    const auto& components = a.components();
    for (std::size_t i = 0; i < components.size(); ++i) {
      if (components[i].is_part()) continue;
      s.nested.push_back(
          {static_cast<int>(i), role_of(a.role(i)), assembly::print_notation(components[i])});
    }
    return s;
  }
  auto graph = assembly::LiaisonGraph::parse(text);
  if (!graph)
    return Error{"the liaison lines '" + std::string(text) + "': " + graph.error().message};
  if (graph->empty()) return Error{"an empty structure: give a notation or liaison lines"};
  // One record is one assembly: lines that fall apart into several are refused, not stored
  // as one (store each on its own).
  if (const auto parts = assembly::component_count(*graph); parts > 1)
    return Error{"these are " + std::to_string(parts) +
                 " assemblies, not one: the liaison lines fall apart into " +
                 std::to_string(parts) + " groups joined by no bolt; store each on its own"};
  s.liaison_lines = graph->line_texts();
  s.canonical_key = graph->canonical_key();
  return s;
}

bool same_structure(const std::vector<std::string>& a, const std::vector<std::string>& b) {
  if (a == b) return true;
  auto ga = assembly::LiaisonGraph::parse(join_lines(a));
  auto gb = assembly::LiaisonGraph::parse(join_lines(b));
  return ga && gb && assembly::isomorphic(ga.value(), gb.value());
}

}  // namespace werkbank::db::detail
