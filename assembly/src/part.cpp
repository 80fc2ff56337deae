#include "werkbank/assembly/part.hpp"

#include <algorithm>
#include <cassert>
#include <map>
#include <mutex>

#include "werkbank/core/text.hpp"

namespace werkbank::assembly {

namespace {

const Catalogue& catalogue_or_standard(const Catalogue* catalogue) {
  return catalogue != nullptr ? *catalogue : Catalogue::standard();
}

bool valid_id(std::string_view id) {
  if (id.empty()) return false;
  for (char c : id) {
    if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9'))) {
      return false;
    }
  }
  return true;
}

std::string join(const std::vector<std::string>& words) {
  std::string out;
  for (const auto& w : words) out += (out.empty() ? "" : ", ") + w;
  return out;
}

// The colours a (possibly generic) type comes in.
std::vector<std::string> colours_of(const Catalogue& c, std::string_view type) {
  if (type == "bolt") {
    std::vector<std::string> out;
    for (const auto& t : c.types()) {
      if (t.function != PartFunction::bolt) continue;
      for (const auto& col : t.colours) {
        if (std::find(out.begin(), out.end(), col) == out.end()) out.push_back(col);
      }
    }
    return out;
  }
  const PartType* t = c.find_type(type);
  return t != nullptr ? t->colours : std::vector<std::string>{};
}

bool is_type(const Catalogue& c, std::string_view name) {
  return name == "bolt" || c.find_type(name) != nullptr;
}

}  // namespace

std::string Part::kind() const { return colour.empty() ? type : colour + "-" + type; }

std::string to_string(const Part& part) {
  return part.id.empty() ? part.kind() : part.kind() + "#" + part.id;
}

const PartType* type_of(const Part& part, const Catalogue* catalogue) {
  const Catalogue& c = catalogue_or_standard(catalogue);
  if (part.type != "bolt") return c.find_type(part.type);
  static std::mutex mutex;
  static std::map<const Catalogue*, PartType> generic;
  std::lock_guard<std::mutex> lock(mutex);
  auto it = generic.find(&c);
  if (it != generic.end()) return &it->second;
  PartType bolt;
  bool found = false;
  for (const auto& t : c.types()) {
    if (t.function != PartFunction::bolt) continue;
    if (!found || t.thread_length < bolt.thread_length) bolt = t;
    found = true;
  }
  if (!found) return nullptr;
  bolt.name = "bolt";
  bolt.head.clear();
  bolt.colours = colours_of(c, "bolt");
  return &generic.emplace(&c, std::move(bolt)).first->second;
}

PartFunction function_of(const Part& part, const Catalogue* catalogue) {
  const PartType* t = type_of(part, catalogue);
  assert(t != nullptr && "function_of a part of unknown type");
  return t->function;
}

bool is_small(const Part& part, const Catalogue* catalogue) {
  const PartType* t = type_of(part, catalogue);
  return t != nullptr && t->function != PartFunction::bolt && !t->consumes_thread &&
         t->thickness <= 1.0;
}

namespace {

// Splits "colour-type" (either optional for patterns) against the catalogue.
Result<Part> split_token(std::string_view token, const Catalogue& c, bool pattern) {
  Part part;
  std::string_view name = token;
  if (auto hash = token.find('#'); hash != std::string_view::npos) {
    std::string_view id = token.substr(hash + 1);
    if (!valid_id(id)) {
      return Result<Part>::failure(core::quote(token) +
                                   ": the identity after '#' must be letters or digits");
    }
    part.id = std::string(id);
    name = token.substr(0, hash);
  }
  if (name.empty()) {
    return Result<Part>::failure(core::quote(token) + " names no part type");
  }
  if (is_type(c, name)) {
    part.type = std::string(name);
    return part;
  }
  if (pattern && c.is_colour(name)) {
    part.colour = std::string(name);
    return part;
  }
  // colour-type: colours may contain '-', so try every split.
  bool colour_known = false;
  bool type_known = false;
  std::string known_type;
  std::string known_colour;
  for (std::size_t i = name.find('-'); i != std::string_view::npos; i = name.find('-', i + 1)) {
    std::string_view colour = name.substr(0, i);
    std::string_view type = name.substr(i + 1);
    const bool ck = c.is_colour(colour);
    const bool tk = is_type(c, type);
    if (ck && tk) {
      part.colour = std::string(colour);
      part.type = std::string(type);
      auto colours = colours_of(c, type);
      if (std::find(colours.begin(), colours.end(), part.colour) == colours.end()) {
        return Result<Part>::failure("a " + part.type + " does not come in " + part.colour +
                                     " (its colours: " + join(colours) + ")");
      }
      return part;
    }
    if (ck && !colour_known) {
      colour_known = true;
      known_type = std::string(type);
    }
    if (tk && !type_known) {
      type_known = true;
      known_colour = std::string(colour);
    }
  }
  if (type_known) {
    return Result<Part>::failure("unknown colour " + core::quote(known_colour) +
                                 " (colours: " + join(c.colours()) + ")");
  }
  if (colour_known) {
    std::vector<std::string> types{"bolt"};
    for (const auto& t : c.types()) types.push_back(t.name);
    return Result<Part>::failure("unknown part type " + core::quote(known_type) +
                                 " (types: " + join(types) + ")");
  }
  std::vector<std::string> types{"bolt"};
  for (const auto& t : c.types()) types.push_back(t.name);
  return Result<Part>::failure("unknown part type " + core::quote(name) +
                               " (types: " + join(types) + ")");
}

}  // namespace

Result<Part> parse_part(std::string_view token, const Catalogue* catalogue) {
  return split_token(token, catalogue_or_standard(catalogue), false);
}

bool PartPattern::matches(const Part& part) const {
  if (!colour.empty() && part.colour != colour) return false;
  if (!id.empty() && part.id != id) return false;
  if (type.empty()) return true;
  if (type == part.type) return true;
  // "bolt" matches either bolt type, and a generic "bolt" part matches a bolt pattern.
  if (type == "bolt") return part.type == "bolt" || part.type.ends_with("-bolt");
  return part.type == "bolt" && type.ends_with("-bolt");
}

Result<PartPattern> parse_part_pattern(std::string_view text, const Catalogue* catalogue) {
  auto part = split_token(text, catalogue_or_standard(catalogue), true);
  if (!part) return Result<PartPattern>::failure(part.error().message);
  return PartPattern{part->colour, part->type, part->id};
}

std::string to_string(const PartPattern& pattern) {
  std::string out = pattern.colour;
  if (!pattern.type.empty()) out += (out.empty() ? "" : "-") + pattern.type;
  if (!pattern.id.empty()) out += "#" + pattern.id;
  return out;
}

}  // namespace werkbank::assembly
