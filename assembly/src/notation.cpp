#include "werkbank/assembly/notation.hpp"

#include <algorithm>

#include "assembly_internal.hpp"
#include "werkbank/core/text.hpp"

namespace werkbank::assembly {

std::string NotationError::message() const {
  return "error at column " + std::to_string(column) + ": " + reason;
}

namespace {

bool is_word_char(char c) {
  return !(c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '(' || c == ')' || c == '[' ||
           c == ']' || c == ':' || c == '@');
}

class Parser {
 public:
  Parser(std::string_view text, const Catalogue* catalogue) : s_(text), catalogue_(catalogue) {}

  ParsedAssembly run() {
    ParsedAssembly out;
    skip();
    if (pos_ >= s_.size()) {
      out.error = {1, "empty notation; write a part token or ( bolt … nut )"};
      return out;
    }
    std::optional<Assembly> a;
    if (s_[pos_] == '(' || s_[pos_] == '[') {
      a = group();
    } else if (s_[pos_] == ')' || s_[pos_] == ']') {
      fail(pos_, std::string("unexpected '") + s_[pos_] + "' without an opening bracket");
    } else {
      const std::size_t start = pos_;
      std::string word = read_word();
      if (pos_ < s_.size() && (s_[pos_] == ':' || s_[pos_] == '@')) {
        fail(start, "a role (" + core::quote(word) +
                        ") belongs to a nested assembly, not to the whole; leave it out");
      } else {
        a = single(word, start);
      }
    }
    if (!failed_) {
      skip();
      if (pos_ < s_.size()) {
        if (s_[pos_] == ')' || s_[pos_] == ']') {
          fail(pos_, std::string("unexpected '") + s_[pos_] + "' without an opening bracket");
        } else {
          fail(pos_, "unexpected text after the assembly; write one assembly");
        }
      }
    }
    if (failed_) {
      out.error = error_;
      return out;
    }
    out.assembly = std::move(a);
    return out;
  }

 private:
  void skip() {
    while (pos_ < s_.size() &&
           (s_[pos_] == ' ' || s_[pos_] == '\t' || s_[pos_] == '\n' || s_[pos_] == '\r')) {
      ++pos_;
    }
  }
  void fail(std::size_t at, std::string reason) {
    if (failed_) return;
    failed_ = true;
    error_ = {static_cast<int>(at) + 1, std::move(reason)};
  }
  std::string read_word() {
    const std::size_t start = pos_;
    while (pos_ < s_.size() && is_word_char(s_[pos_])) ++pos_;
    return std::string(s_.substr(start, pos_ - start));
  }

  std::optional<Assembly> single(const std::string& word, std::size_t at) {
    auto part = parse_part(word, catalogue_);
    if (!part) {
      fail(at, part.error().message);
      return std::nullopt;
    }
    auto a = Assembly::of(*part);
    if (!a) {
      fail(at, a.error().message);
      return std::nullopt;
    }
    return std::move(a).value();
  }

  struct Element {
    std::size_t column;
    std::optional<Role> role;
    std::string ref;  // after '@'
    std::size_t ref_column = 0;
  };

  std::optional<Assembly> group() {
    if (++depth_ > 64) {
      fail(pos_, "assemblies nested deeper than 64 levels");
      return std::nullopt;
    }
    const std::size_t open_at = pos_;
    const char open = s_[pos_++];
    const char close = open == '(' ? ')' : ']';
    std::vector<Assembly> components;
    std::vector<Element> elements;
    while (true) {
      skip();
      if (pos_ >= s_.size()) {
        fail(open_at, std::string("missing '") + close + "' to close the '" + open +
                          "' at column " + std::to_string(open_at + 1));
        return std::nullopt;
      }
      const char c = s_[pos_];
      if (c == ')' || c == ']') {
        if (c != close) {
          fail(pos_, std::string("'") + c + "' does not close the '" + open + "' at column " +
                         std::to_string(open_at + 1) + "; write '" + close + "'");
          return std::nullopt;
        }
        ++pos_;
        break;
      }
      if (c == '(' || c == '[') {
        fail(pos_, "a nested assembly needs a role: write misc:(…), nut:(…) or bolt:(…)");
        return std::nullopt;
      }
      if (c == ':' || c == '@') {
        fail(pos_, std::string("'") + c + "' without a role before it");
        return std::nullopt;
      }
      Element e{pos_, std::nullopt, {}, 0};
      std::string word = read_word();
      if (pos_ < s_.size() && (s_[pos_] == ':' || s_[pos_] == '@')) {
        Role role;
        if (word == "bolt") {
          role = Role::bolt;
        } else if (word == "misc") {
          role = Role::misc;
        } else if (word == "nut") {
          role = Role::nut;
        } else {
          fail(e.column, "unknown role " + core::quote(word) + " (roles: bolt, misc, nut)");
          return std::nullopt;
        }
        e.role = role;
        if (s_[pos_] == '@') {
          ++pos_;
          e.ref_column = pos_;
          e.ref = read_word();
          if (e.ref.empty()) {
            fail(pos_, "'@' must be followed by the function part (a part token or a number)");
            return std::nullopt;
          }
          if (pos_ >= s_.size() || s_[pos_] != ':') {
            fail(pos_, "expected ':' after " + word + "@" + e.ref);
            return std::nullopt;
          }
        }
        ++pos_;  // ':'
        skip();
        if (pos_ >= s_.size() || (s_[pos_] != '(' && s_[pos_] != '[')) {
          fail(pos_, "a role must be followed by a nested assembly: " + word + ":( … )");
          return std::nullopt;
        }
        auto sub = group();
        if (!sub) return std::nullopt;
        components.push_back(std::move(*sub));
      } else {
        auto part = single(word, e.column);
        if (!part) return std::nullopt;
        components.push_back(std::move(*part));
      }
      elements.push_back(std::move(e));
    }
    --depth_;
    const bool complete = open == '(';
    if (components.empty()) {
      fail(open_at, std::string("empty ") + open + close + "; an assembly needs a bolt part");
      return std::nullopt;
    }
    std::vector<int> functions(components.size(), -1);
    for (std::size_t i = 0; i < elements.size(); ++i) {
      const Element& e = elements[i];
      if (!e.role) continue;
      const bool last = i + 1 == elements.size();
      const Role at_position = i == 0 ? Role::bolt : (complete && last ? Role::nut : Role::misc);
      if (*e.role != at_position) {
        std::string where = i == 0 ? "the first element is the bolt part"
                            : at_position == Role::nut
                                ? "the last element of a complete assembly is its nut part"
                                : "an element between the bolt part and the nut part is a "
                                  "misc part";
        fail(e.column, std::string(to_string(*e.role)) + ":(…) cannot stand here; " + where +
                           ", write " + std::string(to_string(at_position)) + ":(…)");
        return std::nullopt;
      }
      if (!e.ref.empty()) {
        const Assembly& sub = components[i];
        int index = -1;
        if (std::all_of(e.ref.begin(), e.ref.end(),
                        [](char ch) { return ch >= '0' && ch <= '9'; })) {
          const long n = e.ref.size() > 6 ? 1000000 : std::stol(e.ref);
          if (n < 1 || n > static_cast<long>(sub.size())) {
            fail(e.ref_column, "function part " + e.ref + ": the subassembly has " +
                                   std::to_string(sub.size()) + " parts");
            return std::nullopt;
          }
          index = static_cast<int>(n) - 1;
        } else {
          auto part = parse_part(e.ref, catalogue_);
          if (!part) {
            fail(e.ref_column, part.error().message);
            return std::nullopt;
          }
          auto candidates = internal::function_candidates(sub, *e.role);
          for (int c : candidates) {
            if (sub.parts()[c] == *part) {
              index = c;
              break;
            }
          }
          if (index < 0) {
            for (std::size_t k = 0; k < sub.size() && index < 0; ++k) {
              if (sub.parts()[k] == *part) index = static_cast<int>(k);
            }
          }
          if (index < 0) {
            fail(e.ref_column, "the subassembly has no part " + e.ref);
            return std::nullopt;
          }
        }
        functions[i] = index;
      }
    }
    internal::ComposeFailure failure;
    auto a = internal::compose(std::move(components), std::move(functions), complete, failure);
    if (!a) {
      const std::size_t at = failure.component >= 0 && failure.component < int(elements.size())
                                 ? elements[failure.component].column
                                 : open_at;
      fail(at, failure.reason);
      return std::nullopt;
    }
    return a;
  }

  std::string_view s_;
  const Catalogue* catalogue_;
  std::size_t pos_ = 0;
  int depth_ = 0;
  bool failed_ = false;
  NotationError error_;
};

}  // namespace

ParsedAssembly parse_notation(std::string_view text, const Catalogue* catalogue) {
  return Parser(text, catalogue).run();
}

Result<Assembly> parse_assembly(std::string_view text, const Catalogue* catalogue) {
  auto parsed = parse_notation(text, catalogue);
  if (!parsed) return Result<Assembly>::failure(parsed.error.message());
  return std::move(*parsed.assembly);
}

std::string print_notation(const Assembly& a) {
  if (a.is_part()) return to_string(a.part());
  std::string out = a.is_complete() ? "(" : "[";
  for (std::size_t i = 0; i < a.components().size(); ++i) {
    const Assembly& c = a.components()[i];
    if (i > 0) out += ' ';
    if (c.is_part()) {
      out += to_string(c.part());
      continue;
    }
    const Role role = a.role(i);
    out += to_string(role);
    const int f = a.function_part(i);
    if (f != c.default_function_part(role)) {
      const Part& p = c.parts()[f];
      const auto n = std::count(c.parts().begin(), c.parts().end(), p);
      out.push_back('@');
      out.append(n == 1 ? to_string(p) : std::to_string(f + 1));
    }
    out.push_back(':');
    out.append(print_notation(c));
  }
  out += a.is_complete() ? ")" : "]";
  return out;
}

std::string Assembly::notation() const { return print_notation(*this); }

}  // namespace werkbank::assembly
