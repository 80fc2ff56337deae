#include "werkbank/assembly/liaison.hpp"
#include "werkbank/core/text.hpp"

#include <algorithm>
#include <map>
#include <set>
#include <sstream>

#include "werkbank/assembly/notation.hpp"

namespace werkbank::assembly {

namespace {

bool numeric(const std::string& s) {
  return !s.empty() && s.size() < 10 &&
         std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// Natural order of identities: numbers by value, before words.
bool id_less(const std::string& a, const std::string& b) {
  const bool na = numeric(a), nb = numeric(b);
  if (na && nb) return std::stol(a) < std::stol(b);
  if (na != nb) return na;
  return a < b;
}

bool part_less(const Part& a, const Part& b) {
  if (a.kind() != b.kind()) return a.kind() < b.kind();
  return id_less(a.id, b.id);
}

// Gives parts that occur on several lines without an identity the smallest free number of
// their kind, so that printing keeps them one part.
void name_shared_parts(std::vector<Part>& parts, const std::vector<std::vector<int>>& lines) {
  std::vector<int> occurrences(parts.size(), 0);
  for (const auto& l : lines) {
    for (int v : l) ++occurrences[v];
  }
  std::map<std::string, std::set<std::string>> used;
  for (const auto& p : parts) {
    if (!p.id.empty()) used[p.kind()].insert(p.id);
  }
  for (std::size_t v = 0; v < parts.size(); ++v) {
    if (occurrences[v] < 2 || !parts[v].id.empty()) continue;
    auto& ids = used[parts[v].kind()];
    int n = 1;
    while (ids.count(std::to_string(n)) != 0) ++n;
    parts[v].id = std::to_string(n);
    ids.insert(parts[v].id);
  }
}

struct LineFailure {
  int line = -1;  // index into lines, -1 for the whole graph
  std::string reason;
};

std::optional<LineFailure> validate(const std::vector<Part>& parts,
                                    const std::vector<std::vector<int>>& lines,
                                    const Catalogue* catalogue) {
  const int n = static_cast<int>(parts.size());
  std::vector<int> on_lines(parts.size(), 0);
  std::vector<int> heads(parts.size(), 0);
  for (std::size_t li = 0; li < lines.size(); ++li) {
    const auto& line = lines[li];
    const int l = static_cast<int>(li);
    if (line.empty()) return LineFailure{l, "an empty line"};
    for (int v : line) {
      if (v < 0 || v >= n) return LineFailure{l, "part index out of range"};
    }
    const Part& head = parts[line[0]];
    const PartType* ht = type_of(head, catalogue);
    if (ht == nullptr) return LineFailure{l, "unknown part type \"" + head.type + "\""};
    if (line.size() > 1 && ht->function != PartFunction::bolt) {
      return LineFailure{l, "a line begins with its bolt; " + to_string(head) + " is a " +
                                std::string(to_string(ht->function)) + " part"};
    }
    if (++heads[line[0]] > 1) {
      return LineFailure{l, to_string(head) + " begins two lines; a bolt has one line"};
    }
    double used = 0;
    std::set<int> seen{line[0]};
    for (std::size_t i = 1; i < line.size(); ++i) {
      const Part& p = parts[line[i]];
      const PartType* t = type_of(p, catalogue);
      if (t == nullptr) return LineFailure{l, "unknown part type \"" + p.type + "\""};
      if (t->function == PartFunction::bolt) {
        return LineFailure{l, to_string(p) + " is a bolt; a bolt can only begin a line"};
      }
      if (!seen.insert(line[i]).second) {
        return LineFailure{l, to_string(p) + " occurs twice on the line of " + to_string(head)};
      }
      if (t->consumes_thread && i + 1 != line.size()) {
        return LineFailure{l, to_string(p) + " takes all the thread of " + to_string(head) +
                                  "; it must be the last part on its line"};
      }
      used += t->thickness;
      ++on_lines[line[i]];
      const int capacity = t->function == PartFunction::misc ? t->holes : t->threads;
      if (on_lines[line[i]] > capacity) {
        return LineFailure{l, to_string(p) + " is on " + std::to_string(on_lines[line[i]]) +
                                  " bolts but has " + std::to_string(capacity) +
                                  (t->function == PartFunction::misc ? " holes" : " threads")};
      }
    }
    if (used > ht->thread_length) {
      return LineFailure{l, to_string(head) + " carries " + core::format_number(used) +
                                " units of parts but its thread is " +
                                core::format_number(ht->thread_length) + " long"};
    }
  }
  for (int v = 0; v < n; ++v) {
    const PartFunction f = type_of(parts[v], catalogue)->function;
    if (f == PartFunction::bolt && heads[v] == 0) {
      return LineFailure{-1, to_string(parts[v]) + " begins no line"};
    }
    if (f != PartFunction::bolt && heads[v] + on_lines[v] == 0) {
      return LineFailure{-1, to_string(parts[v]) + " is on no line"};
    }
    if (f != PartFunction::bolt && heads[v] > 0 && on_lines[v] > 0) {
      return LineFailure{-1, to_string(parts[v]) + " stands alone on a line and is on a bolt"};
    }
  }
  return std::nullopt;
}

}  // namespace

LiaisonGraph LiaisonGraph::from_assembly(const Assembly& assembly) {
  LiaisonGraph g;
  g.parts_ = assembly.parts();
  g.lines_ = assembly.lines();
  if (g.lines_.empty() && !g.parts_.empty()) g.lines_.push_back({0});  // a single misc part
  name_shared_parts(g.parts_, g.lines_);
  std::stable_sort(g.lines_.begin(), g.lines_.end(), [&](const auto& a, const auto& b) {
    return part_less(g.parts_[a[0]], g.parts_[b[0]]);
  });
  return g;
}

Result<LiaisonGraph> LiaisonGraph::make(std::vector<Part> parts,
                                        std::vector<std::vector<int>> lines,
                                        const Catalogue* catalogue) {
  if (auto failure = validate(parts, lines, catalogue)) {
    std::string where =
        failure->line >= 0 ? "line " + std::to_string(failure->line + 1) + ": " : "";
    return Result<LiaisonGraph>::failure(where + failure->reason);
  }
  LiaisonGraph g;
  name_shared_parts(parts, lines);
  g.parts_ = std::move(parts);
  g.lines_ = std::move(lines);
  return g;
}

Result<LiaisonGraph> LiaisonGraph::parse(std::string_view text, std::string_view source,
                                         const Catalogue* catalogue) {
  auto where = [&](int number) {
    return (source.empty() ? "line " + std::to_string(number)
                           : std::string(source) + ":" + std::to_string(number)) +
           ": ";
  };
  std::vector<Part> parts;
  std::vector<std::vector<int>> lines;
  std::vector<int> line_numbers;
  std::map<std::string, int> named;
  // Lines are separated by newlines or ';'. Comment lines ('#' first) are dropped whole.
  // Errors count newline lines, or ';' segments when the text is one line.
  const bool one_line = text.find('\n') == std::string_view::npos;
  std::vector<std::pair<int, std::string>> segments;
  {
    int line_number = 0;
    std::size_t start = 0;
    while (start <= text.size()) {
      std::size_t end = text.find('\n', start);
      if (end == std::string_view::npos) end = text.size();
      std::string_view line = text.substr(start, end - start);
      ++line_number;
      const auto first = line.find_first_not_of(" \t\r");
      if (first != std::string_view::npos && line[first] != '#') {
        std::size_t s0 = 0;
        int segment = 0;
        while (true) {
          const std::size_t e = line.find(';', s0);
          ++segment;
          segments.push_back(
              {one_line ? segment : line_number,
               std::string(line.substr(
                   s0, e == std::string_view::npos ? std::string_view::npos : e - s0))});
          if (e == std::string_view::npos) break;
          s0 = e + 1;
        }
      }
      if (end == text.size()) break;
      start = end + 1;
    }
  }
  for (const auto& [number, segment] : segments) {
    std::istringstream words{segment};
    std::vector<std::string> tokens;
    for (std::string w; words >> w;) tokens.push_back(w);
    if (tokens.empty()) continue;
    std::vector<int> line;
    for (std::size_t i = 0; i < tokens.size(); ++i) {
      const bool separator_expected = i % 2 == 1;
      if (separator_expected) {
        if (tokens[i] != "-") {
          return Result<LiaisonGraph>::failure(where(number) + "expected ' - ' between " +
                                               core::quote(tokens[i - 1]) + " and " +
                                               core::quote(tokens[i]));
        }
        if (i + 1 == tokens.size()) {
          return Result<LiaisonGraph>::failure(where(number) + "a line cannot end with '-'");
        }
        continue;
      }
      if (tokens[i] == "-") {
        return Result<LiaisonGraph>::failure(where(number) + "a part is missing before '-'");
      }
      auto part = parse_part(tokens[i], catalogue);
      if (!part) return Result<LiaisonGraph>::failure(where(number) + part.error().message);
      int v;
      if (!part->id.empty()) {
        auto [it, fresh] = named.emplace(to_string(*part), static_cast<int>(parts.size()));
        if (fresh) parts.push_back(*part);
        v = it->second;
      } else {
        v = static_cast<int>(parts.size());
        parts.push_back(*part);
      }
      line.push_back(v);
    }
    lines.push_back(std::move(line));
    line_numbers.push_back(number);
  }
  if (lines.empty()) {
    return Result<LiaisonGraph>::failure(
        (source.empty() ? std::string() : std::string(source) + ": ") +
        "no liaison lines (write one line per bolt: bolt - part - … - nut)");
  }
  if (auto failure = validate(parts, lines, catalogue)) {
    if (failure->line >= 0) {
      return Result<LiaisonGraph>::failure(where(line_numbers[failure->line]) + failure->reason);
    }
    return Result<LiaisonGraph>::failure(
        (source.empty() ? std::string() : std::string(source) + ": ") + failure->reason);
  }
  LiaisonGraph g;
  g.parts_ = std::move(parts);
  g.lines_ = std::move(lines);
  return g;
}

std::vector<std::string> LiaisonGraph::line_texts() const {
  std::vector<std::string> out;
  for (const auto& line : lines_) {
    std::string text;
    for (int v : line) {
      if (!text.empty()) text += " - ";
      text += to_string(parts_[v]);
    }
    out.push_back(std::move(text));
  }
  return out;
}

std::string LiaisonGraph::print(std::string_view separator) const {
  std::string out;
  for (const auto& line : line_texts()) {
    if (!out.empty()) out += separator;
    out += line;
  }
  return out;
}

bool operator==(const LiaisonGraph& a, const LiaisonGraph& b) {
  if (a.parts_.size() != b.parts_.size()) return false;
  auto ta = a.line_texts();
  auto tb = b.line_texts();
  std::sort(ta.begin(), ta.end());
  std::sort(tb.begin(), tb.end());
  return ta == tb;
}

bool isomorphic(const LiaisonGraph& a, const LiaisonGraph& b) {
  if (a.size() != b.size() || a.lines().size() != b.lines().size()) return false;
  return a.canonical_key() == b.canonical_key();
}

Result<LiaisonGraph> parse_structure(std::string_view text, const Catalogue* catalogue) {
  if (text.find_first_of("([") != std::string_view::npos) {
    auto a = parse_assembly(text, catalogue);
    if (!a) return Result<LiaisonGraph>::failure(a.error().message);
    return LiaisonGraph::from_assembly(*a);
  }
  return LiaisonGraph::parse(text, "", catalogue);
}

}  // namespace werkbank::assembly
