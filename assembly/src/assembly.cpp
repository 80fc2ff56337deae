#include "werkbank/assembly/assembly.hpp"
#include "werkbank/core/text.hpp"

#include <algorithm>
#include <cassert>
#include <set>
#include <sstream>

#include "assembly_internal.hpp"
#include "werkbank/core/enum_words.hpp"

namespace werkbank::assembly {

namespace {
constexpr core::EnumWords<Role, 3> kRoleWords{{{
    {Role::bolt, "bolt"},
    {Role::misc, "misc"},
    {Role::nut, "nut"},
}}};
}  // namespace

std::string_view to_string(Role role) { return kRoleWords.word(role); }

namespace {

// Order in which parts are preferred as function parts: the direct parts of the assembly
// first, then the parts of each subassembly in the same order (recursively).
void preference_order(const Assembly& a, int offset, std::vector<int>& out) {
  if (a.is_part()) {
    out.push_back(offset);
    return;
  }
  std::vector<int> offsets;
  int o = offset;
  for (const auto& c : a.components()) {
    offsets.push_back(o);
    if (c.is_part()) out.push_back(o);
    o += static_cast<int>(c.size());
  }
  for (std::size_t i = 0; i < a.components().size(); ++i) {
    if (!a.components()[i].is_part()) preference_order(a.components()[i], offsets[i], out);
  }
}

bool offers_role(const Assembly& a, int index, Role role) {
  const Part& p = a.parts()[index];
  const PartType* t = type_of(p);
  const PartUse& use = a.uses()[index];
  switch (role) {
    case Role::misc:
      return t->function == PartFunction::misc && use.holes_used < t->holes;
    case Role::nut:
      return t->function == PartFunction::nut && use.threads_used < t->threads;
    case Role::bolt:
      return t->function == PartFunction::bolt && !use.thread_closed &&
             use.thread_used < t->thread_length;
  }
  return false;
}

std::string describe_article(const Part& p) { return "a " + to_string(p); }

}  // namespace

namespace internal {

std::vector<int> function_candidates(const Assembly& a, Role role) {
  std::vector<int> order;
  preference_order(a, 0, order);
  std::vector<int> out;
  for (int i : order) {
    if (offers_role(a, i, role)) out.push_back(i);
  }
  return out;
}

std::optional<Assembly> compose(std::vector<Assembly> components, std::vector<int> functions,
                                bool complete, ComposeFailure& failure) {
  functions.resize(components.size(), -1);
  auto fail = [&](int component, std::string reason) {
    failure = ComposeFailure{component, std::move(reason)};
    return std::optional<Assembly>();
  };
  if (components.empty()) return fail(-1, "an assembly needs a bolt part");
  // A partial bolt part is not a subassembly: its parts simply continue on the bolt.
  int shift = 0;
  if (components[0].is_partial()) {
    Assembly inner = components[0];
    std::vector<Assembly> flat = inner.components();
    std::vector<int> flat_functions;
    for (std::size_t i = 0; i < flat.size(); ++i) {
      flat_functions.push_back(inner.function_part(i));
    }
    shift = static_cast<int>(flat.size()) - 1;
    flat.insert(flat.end(), components.begin() + 1, components.end());
    flat_functions.insert(flat_functions.end(), functions.begin() + 1, functions.end());
    components = std::move(flat);
    functions = std::move(flat_functions);
  }
  auto at = [&](std::size_t i) { return static_cast<int>(i) - shift < 0 ? 0 : int(i) - shift; };
  if (complete && components.size() < 2) {
    return fail(-1, "an assembly needs a bolt part and a nut part");
  }
  if (!complete && components.size() < 2) {
    return fail(-1, "a partial assembly needs at least one misc part after its bolt part");
  }
  const std::size_t last = components.size() - 1;
  for (std::size_t i = 0; i < components.size(); ++i) {
    const Assembly& c = components[i];
    const Role role = i == 0 ? Role::bolt : (complete && i == last ? Role::nut : Role::misc);
    if (c.is_part()) {
      const Part& p = c.part();
      const PartFunction f = type_of(p)->function;
      if (role == Role::bolt && f != PartFunction::bolt) {
        return fail(at(i), "an assembly starts with its bolt part; " + to_string(p) + " is a " +
                               std::string(to_string(f)) + " part");
      }
      if (role == Role::misc && f == PartFunction::nut) {
        std::string hint = type_of(p)->consumes_thread
                               ? ""
                               : " (a bolt with a " + p.type +
                                     " that carries more parts is written bolt:(bolt " + p.type +
                                     ") …)";
        if (complete) {
          return fail(at(i), to_string(p) +
                                 " is a nut part; only the last element of an assembly can be "
                                 "one" +
                                 hint);
        }
        return fail(at(i), describe_article(p) +
                               " is a nut part; it cannot be put onto a bolt like a bar" + hint);
      }
      if (role == Role::misc && f == PartFunction::bolt) {
        return fail(at(i), to_string(p) +
                               " is a bolt; only the first element of an assembly is its bolt "
                               "part");
      }
      if (role == Role::nut && f != PartFunction::nut) {
        return fail(at(i), "the assembly is complete but its last element " + to_string(p) +
                               " is not a nut part; write [ … ] for a partial assembly");
      }
      functions[i] = 0;
      continue;
    }
    if (c.is_partial()) {
      return fail(at(i), "a partial assembly can only be the bolt part; " + c.notation() +
                             " must be tightened with a nut part first");
    }
    auto candidates = function_candidates(c, role);
    const char* port = role == Role::bolt   ? "bolt with thread left"
                       : role == Role::misc ? "free hole"
                                            : "free thread";
    if (candidates.empty()) {
      return fail(at(i), std::string(to_string(role)) + ":" + c.notation() + " has no " + port +
                             " to act as a " + std::string(to_string(role)) + " part");
    }
    if (functions[i] < 0) {
      functions[i] = candidates.front();
    } else if (functions[i] >= static_cast<int>(c.size()) ||
               std::find(candidates.begin(), candidates.end(), functions[i]) == candidates.end()) {
      if (functions[i] >= static_cast<int>(c.size())) {
        return fail(at(i), "function part " + std::to_string(functions[i] + 1) + " of " +
                               c.notation() + ": the subassembly has only " +
                               std::to_string(c.size()) + " parts");
      }
      return fail(at(i), to_string(c.parts()[functions[i]]) + " in " + c.notation() + " has no " +
                             port + " to act as a " + std::string(to_string(role)) + " part");
    }
  }
  // Identities must be unique: one token, one physical part.
  std::set<std::string> seen;
  for (std::size_t i = 0; i < components.size(); ++i) {
    for (const Part& p : components[i].parts()) {
      if (p.id.empty()) continue;
      if (!seen.insert(to_string(p)).second) {
        return fail(at(i), to_string(p) + " occurs twice; an identity names one part");
      }
    }
  }
  Assembly a;
  a.kind_ = complete ? Assembly::Kind::complete : Assembly::Kind::partial;
  std::vector<int> offsets;
  for (const auto& c : components) {
    offsets.push_back(static_cast<int>(a.parts_.size()));
    a.parts_.insert(a.parts_.end(), c.parts().begin(), c.parts().end());
    a.uses_.insert(a.uses_.end(), c.uses().begin(), c.uses().end());
  }
  std::vector<int> main;
  std::vector<std::vector<int>> others;
  auto add_lines = [&](const Assembly& c, int offset, int skip_head) {
    for (const auto& line : c.lines()) {
      std::vector<int> shifted;
      for (int v : line) shifted.push_back(v + offset);
      if (line.front() == skip_head) {
        main = shifted;
      } else {
        others.push_back(std::move(shifted));
      }
    }
  };
  if (components[0].is_part()) {
    main.push_back(offsets[0]);
  } else {
    add_lines(components[0], offsets[0], functions[0]);
  }
  const int bolt = main.front();
  const PartType* bolt_type = type_of(a.parts_[bolt]);
  for (std::size_t i = 1; i < components.size(); ++i) {
    const int q = offsets[i] + functions[i];
    PartUse& use = a.uses_[q];
    PartUse& bolt_use = a.uses_[bolt];
    const PartType* t = type_of(a.parts_[q]);
    if (bolt_use.thread_closed) {
      return fail(at(i), to_string(a.parts_[bolt]) + " has no thread left for " +
                             to_string(a.parts_[q]) + " (it is screwed into a " +
                             a.parts_[main.back()].type + ")");
    }
    if (bolt_use.thread_used + t->thickness > bolt_type->thread_length) {
      return fail(at(i), to_string(a.parts_[bolt]) + " has no thread left for " +
                             to_string(a.parts_[q]) + " (thread " +
                             core::format_number(bolt_type->thread_length) + ", used " +
                             core::format_number(bolt_use.thread_used) + ", needs " +
                             core::format_number(t->thickness) + ")");
    }
    bolt_use.thread_used += t->thickness;
    if (t->consumes_thread) bolt_use.thread_closed = true;
    if (t->function == PartFunction::misc) {
      ++use.holes_used;
    } else {
      ++use.threads_used;
    }
    main.push_back(q);
    if (!components[i].is_part()) add_lines(components[i], offsets[i], -1);
  }
  a.lines_.push_back(std::move(main));
  for (auto& l : others) a.lines_.push_back(std::move(l));
  a.components_ = std::move(components);
  a.functions_ = std::move(functions);
  return a;
}

}  // namespace internal

Result<Assembly> Assembly::of(const Part& part) {
  const PartType* t = type_of(part);
  if (t == nullptr) {
    return Result<Assembly>::failure("unknown part type \"" + part.type + "\"");
  }
  if (!part.colour.empty() &&
      std::find(t->colours.begin(), t->colours.end(), part.colour) == t->colours.end()) {
    return Result<Assembly>::failure("a " + part.type + " does not come in " + part.colour);
  }
  Assembly a;
  a.kind_ = Kind::part;
  a.parts_ = {part};
  a.uses_ = {PartUse{}};
  a.lines_.clear();
  if (t->function == PartFunction::bolt) a.lines_.push_back({0});
  return a;
}

Result<Assembly> Assembly::compose(std::vector<Assembly> components, std::vector<int> functions,
                                   bool complete) {
  internal::ComposeFailure failure;
  auto a = internal::compose(std::move(components), std::move(functions), complete, failure);
  if (!a) {
    std::string where =
        failure.component >= 0 ? "component " + std::to_string(failure.component + 1) + ": " : "";
    return Result<Assembly>::failure(where + failure.reason);
  }
  return std::move(*a);
}

const Part& Assembly::part() const {
  assert(is_part() && "Assembly::part() of a composite");
  return parts_.front();
}

Role Assembly::role(std::size_t component) const {
  assert(component < components_.size());
  if (component == 0) return Role::bolt;
  if (is_complete() && component + 1 == components_.size()) return Role::nut;
  return Role::misc;
}

int Assembly::function_part(std::size_t component) const {
  assert(component < functions_.size());
  return functions_[component];
}

FreePorts Assembly::free_ports() const {
  FreePorts ports;
  for (std::size_t i = 0; i < parts_.size(); ++i) {
    const PartType* t = type_of(parts_[i]);
    const PartUse& u = uses_[i];
    if (t->function == PartFunction::misc) ports.holes += t->holes - u.holes_used;
    if (t->function == PartFunction::nut) ports.threads += t->threads - u.threads_used;
    if (t->function == PartFunction::bolt && !u.thread_closed) {
      ports.bolt_thread = std::max(ports.bolt_thread, t->thread_length - u.thread_used);
    }
  }
  return ports;
}

int Assembly::default_function_part(Role role) const {
  auto c = internal::function_candidates(*this, role);
  return c.empty() ? -1 : c.front();
}

bool operator==(const Assembly& a, const Assembly& b) {
  return a.kind_ == b.kind_ && a.parts_ == b.parts_ && a.functions_ == b.functions_ &&
         a.components_ == b.components_;
}

namespace {

Result<Assembly> join(const Assembly& bolt_part, const Assembly& other, Role role) {
  const char* verb = role == Role::misc ? "put" : "screw";
  if (bolt_part.is_part() && type_of(bolt_part.part())->function != PartFunction::bolt) {
    return Result<Assembly>::failure(describe_article(bolt_part.part()) + " is not a bolt part; " +
                                     verb +
                                     " needs a bolt or an assembly with a bolt that has thread "
                                     "left");
  }
  if (bolt_part.is_complete() && bolt_part.default_function_part(Role::bolt) < 0) {
    return Result<Assembly>::failure(bolt_part.notation() +
                                     " has no bolt with thread left to take more parts");
  }
  if (other.is_part()) {
    const Part& p = other.part();
    const PartFunction f = type_of(p)->function;
    if (role == Role::misc && f == PartFunction::nut) {
      return Result<Assembly>::failure(describe_article(p) +
                                       " is a nut part; it cannot be put onto a bolt like a bar "
                                       "(screw it on)");
    }
    if (role == Role::nut && f == PartFunction::misc) {
      return Result<Assembly>::failure(describe_article(p) +
                                       " is a misc part; it has no thread to screw a bolt into "
                                       "(put it on)");
    }
    if (f == PartFunction::bolt) {
      return Result<Assembly>::failure(describe_article(p) + " is a bolt; it cannot be " +
                                       (role == Role::misc ? "put onto" : "screwed onto") +
                                       " another bolt");
    }
  } else if (other.is_partial()) {
    return Result<Assembly>::failure("the partial assembly " + other.notation() +
                                     " must be tightened with a nut part before it can be " +
                                     (role == Role::misc ? "put onto" : "screwed onto") +
                                     " a bolt");
  } else if (other.default_function_part(role) < 0) {
    return Result<Assembly>::failure(other.notation() + " has no " +
                                     (role == Role::misc ? "free hole" : "free thread") + " left");
  }
  internal::ComposeFailure failure;
  auto a = internal::compose({bolt_part, other}, {}, role == Role::nut, failure);
  if (!a) return Result<Assembly>::failure(failure.reason);
  return std::move(*a);
}

}  // namespace

Result<Assembly> relabel(const Assembly& assembly, const std::function<Part(const Part&)>& rename) {
  if (assembly.is_part()) return Assembly::of(rename(assembly.part()));
  std::vector<Assembly> components;
  std::vector<int> functions;
  for (std::size_t i = 0; i < assembly.components().size(); ++i) {
    auto c = relabel(assembly.components()[i], rename);
    if (!c) return c;
    components.push_back(std::move(c).value());
    functions.push_back(assembly.function_part(i));
  }
  return Assembly::compose(std::move(components), std::move(functions), assembly.is_complete());
}

Result<Assembly> put(const Assembly& bolt_part, const Assembly& misc_part) {
  return join(bolt_part, misc_part, Role::misc);
}

Result<Assembly> screw(const Assembly& bolt_part, const Assembly& nut_part) {
  return join(bolt_part, nut_part, Role::nut);
}

}  // namespace werkbank::assembly
