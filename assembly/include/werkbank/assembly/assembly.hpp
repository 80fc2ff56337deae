#pragma once
// A baufix assembly as a value: a single part, a partial assembly `[BOLT MISC+]` (not yet
// tightened, the two-hand model's "BOLT-PART - MISC-PART+") or a complete assembly
// `(BOLT MISC* NUT)` of the recursive grammar of thesis p. 35:
//
//   ASSEMBLY  -> BOLT-PART MISC-PART* NUT-PART
//   BOLT-PART -> ASSEMBLY | round-bolt | hexagon-bolt
//   MISC-PART -> ASSEMBLY | bar3 | bar5 | bar7 | felly | socket | ring
//   NUT-PART  -> ASSEMBLY | cube | rhomb-nut
//
// Each component is a part or a subassembly with a role; a subassembly acts through one of
// its parts (the "function part"): a misc subassembly through a part with a free hole, a
// nut subassembly through a part with a free thread, a bolt subassembly through a bolt
// with thread left. Port accounting (free holes, free threads, remaining bolt thread) and
// the thread-length limit of p. 35 are checked whenever an assembly is made, so every
// Assembly value is valid.
//
//   auto bolt = Assembly::of(*parse_part("red-round-bolt#1"));
//   auto bar = Assembly::of(*parse_part("wood-bar3"));
//   auto partial = put(*bolt, *bar);                 // [red-round-bolt#1 wood-bar3]
//   auto whole = screw(*partial, *Assembly::of(*parse_part("yellow-cube")));
//   whole->notation();                                // "(red-round-bolt#1 wood-bar3 yellow-cube)"

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "werkbank/assembly/part.hpp"
#include "werkbank/core/result.hpp"

namespace werkbank::assembly {

enum class Role { bolt, misc, nut };
std::string_view to_string(Role role);

// What an assembly (or part) still offers to a larger assembly (thesis p. 35).
struct FreePorts {
  int holes = 0;    // free holes: it can act as MISC-PART when > 0
  int threads = 0;  // free threads: it can act as NUT-PART when > 0
  // Thread left on the best bolt that can still take parts (0 when none): it can act as
  // BOLT-PART when > 0. A bolt with a rhomb nut has thread left; one in a cube has none.
  double bolt_thread = 0;
  bool can_be_misc() const { return holes > 0; }
  bool can_be_nut() const { return threads > 0; }
  bool can_be_bolt() const { return bolt_thread > 0; }
};

// How one part of an assembly is used: bolts through it (holes) or into it (threads), and
// for a bolt the thread its parts take.
struct PartUse {
  int holes_used = 0;
  int threads_used = 0;
  double thread_used = 0;      // bolts: thickness of the parts on it
  bool thread_closed = false;  // bolts: screwed into a part that takes all thread (cube)
};

class Assembly;
namespace internal {
struct ComposeFailure;
std::optional<Assembly> compose(std::vector<Assembly> components, std::vector<int> functions,
                                bool complete, ComposeFailure& failure);
}  // namespace internal

class Assembly {
 public:
  // A single part; fails for an unknown type or colour.
  static Result<Assembly> of(const Part& part);
  // A composite from its components: components[0] the bolt part, then the misc parts in
  // the order they sit on the bolt, and for a complete assembly the nut part last.
  // functions[i] names, for a subassembly component, the index into
  // components[i].parts() of its function part, or -1 for the default (the first
  // suitable part, parts of the subassembly's own bolt first). A partial bolt part is
  // flattened into this assembly. Errors say which component and why.
  static Result<Assembly> compose(std::vector<Assembly> components, std::vector<int> functions,
                                  bool complete);

  bool is_part() const { return kind_ == Kind::part; }
  bool is_partial() const { return kind_ == Kind::partial; }
  bool is_complete() const { return kind_ == Kind::complete; }

  // The part, when is_part().
  const Part& part() const;
  // Components (empty for a part); role(i) is bolt for 0, nut for the last of a complete
  // assembly, misc otherwise.
  const std::vector<Assembly>& components() const { return components_; }
  Role role(std::size_t component) const;
  // Index into components()[i].parts() of the part through which component i acts.
  int function_part(std::size_t component) const;

  // Every part, depth first in notation order.
  const std::vector<Part>& parts() const { return parts_; }
  std::size_t size() const { return parts_.size(); }
  // One line per bolt: indices into parts(), the bolt first, then the parts on it from
  // head to end (the liaison lines of thesis p. 139).
  const std::vector<std::vector<int>>& lines() const { return lines_; }
  const std::vector<PartUse>& uses() const { return uses_; }
  FreePorts free_ports() const;
  // Index into parts() of the part that would give this assembly the role, or -1 when it
  // has no free port for it (for a single part: 0 when its type has the function).
  int default_function_part(Role role) const;

  // The assembly notation of docs/streams.md (implemented in notation.cpp).
  std::string notation() const;

  friend bool operator==(const Assembly& a, const Assembly& b);

 private:
  friend std::optional<Assembly> internal::compose(std::vector<Assembly>, std::vector<int>, bool,
                                                   internal::ComposeFailure&);
  enum class Kind { part, partial, complete };
  Kind kind_ = Kind::part;
  std::vector<Assembly> components_;
  std::vector<int> functions_;
  std::vector<Part> parts_;
  std::vector<std::vector<int>> lines_;
  std::vector<PartUse> uses_;
};

// The same structure with every part replaced by rename(part) (colours, types or
// identities); fails when the new parts do not fit (another function, a duplicate identity).
Result<Assembly> relabel(const Assembly& assembly, const std::function<Part(const Part&)>& rename);

// The two-hand model's Put (thesis p. 41): `misc_part` put onto `bolt_part`; the result is
// a partial assembly. Errors: "a yellow-cube is a nut part; it cannot be put onto a bolt
// like a bar", "(…) has no free hole left", "red-round-bolt#1 has no thread left for
// wood-bar3 (thread 6, used 6, needs 2)".
Result<Assembly> put(const Assembly& bolt_part, const Assembly& misc_part);
// The two-hand model's Screw: `nut_part` screwed onto `bolt_part`; the result is complete.
Result<Assembly> screw(const Assembly& bolt_part, const Assembly& nut_part);

}  // namespace werkbank::assembly
