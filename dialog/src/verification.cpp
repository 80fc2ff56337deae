// Plan verification against a stored assembly (verification.hpp).
#include "werkbank/dialog/verification.hpp"

#include <algorithm>
#include <map>

#include "werkbank/assembly/liaison.hpp"
#include "werkbank/assembly/notation.hpp"
#include "werkbank/reasoning/plan_execution.hpp"

namespace werkbank::dialog {

std::string Verification::report() const {
  if (match) return "match";
  std::string out;
  for (const auto& d : differences) out += (out.empty() ? "" : "\n") + d;
  return out;
}

namespace {

std::map<std::string, int> part_counts(const assembly::Assembly& a) {
  std::map<std::string, int> counts;
  for (const auto& p : a.parts()) ++counts[p.kind()];
  return counts;
}

// A bolt's line as kinds without identities: "red-round-bolt - wood-bar3 - yellow-cube".
std::vector<std::string> line_texts(const assembly::Assembly& a) {
  std::vector<std::string> lines;
  for (const auto& line : a.lines()) {
    std::string text;
    for (int index : line) text += (text.empty() ? "" : " - ") + a.parts()[index].kind();
    lines.push_back(text);
  }
  return lines;
}

std::vector<std::string> sorted_kinds(const assembly::Assembly& a, const std::vector<int>& line) {
  std::vector<std::string> kinds;
  for (int index : line) kinds.push_back(a.parts()[index].kind());
  std::sort(kinds.begin() + 1, kinds.end());
  return kinds;
}

}  // namespace

std::vector<std::string> compare_assemblies(const assembly::Assembly& built,
                                            const assembly::Assembly& expected) {
  using assembly::LiaisonGraph;
  if (assembly::isomorphic(LiaisonGraph::from_assembly(built),
                           LiaisonGraph::from_assembly(expected)))
    return {};
  std::vector<std::string> differences;
  const auto have = part_counts(built), want = part_counts(expected);
  for (const auto& [kind, n] : want) {
    const int got = have.count(kind) ? have.at(kind) : 0;
    for (int i = got; i < n; ++i) differences.push_back("missing: " + kind);
  }
  for (const auto& [kind, n] : have) {
    const int wanted = want.count(kind) ? want.at(kind) : 0;
    for (int i = wanted; i < n; ++i) differences.push_back("extra: " + kind);
  }
  if (!differences.empty()) return differences;
  // Same parts: look for a bolt whose line has the same parts in another order.
  const auto built_lines = line_texts(built), expected_lines = line_texts(expected);
  std::vector<bool> used(expected_lines.size(), false);
  for (std::size_t i = 0; i < built.lines().size(); ++i) {
    if (std::find(expected_lines.begin(), expected_lines.end(), built_lines[i]) !=
        expected_lines.end())
      continue;
    const auto mine = sorted_kinds(built, built.lines()[i]);
    for (std::size_t k = 0; k < expected.lines().size(); ++k) {
      if (used[k] || sorted_kinds(expected, expected.lines()[k]) != mine) continue;
      used[k] = true;
      differences.push_back("different order on " + mine.front() + ": built " + built_lines[i] +
                            ", stored " + expected_lines[k]);
      break;
    }
  }
  if (differences.empty()) {
    std::string b, e;
    for (const auto& l : built_lines) b += (b.empty() ? "" : "; ") + l;
    for (const auto& l : expected_lines) e += (e.empty() ? "" : "; ") + l;
    differences.push_back("same parts, connected differently: built " + b + ", stored " + e);
  }
  return differences;
}

Verification verify_plan(const assembly::Plan& plan, const assembly::Assembly& expected,
                         const assembly::AssemblyStore* store) {
  Verification v;
  // The plan on reasoning's two-hand model, with the action detector's hand assignment.
  const auto run = reasoning::run_plan(plan, store);
  if (!run.ok()) {
    v.differences.push_back("impossible step: " + run.failure);
    return v;
  }
  if (!run.result) {
    v.differences.push_back("the plan places no assembly on the table");
    return v;
  }
  const auto& built = *run.result;
  v.built = built.notation();
  v.differences = compare_assemblies(built, expected);
  v.match = v.differences.empty();
  return v;
}

Result<Verification> verify_plan_against(std::string_view plan_text, std::string_view source,
                                         const std::string& name,
                                         const assembly::AssemblyStore& store) {
  auto plan = assembly::parse_plan(plan_text, source);
  if (!plan) return Result<Verification>::failure(plan.error().message);
  auto expected = store.assembly_by_name(name);
  if (!expected) {
    if (!store.graph_by_name(name))
      return Result<Verification>::failure("no stored assembly is called \"" + name + "\"");
    return Result<Verification>::failure(expected.error().message);
  }
  return verify_plan(*plan, *expected, &store);
}

}  // namespace werkbank::dialog
