#pragma once
// Result<T>: the value of an operation that can fail in an expected way (bad input, an
// impossible action, a malformed line). A broken invariant is a bug and asserts instead
// (CONVENTIONS.md, "Two kinds of failure").
//
//   Result<Catalogue> c = Catalogue::load_file(path);
//   if (!c) { std::cerr << c.error().message << '\n'; return 1; }
//   use(c.value());

#include <cassert>
#include <string>
#include <utility>
#include <variant>

namespace werkbank {

namespace core {
std::string printable_message(std::string text);
}

// What went wrong, where, and what would be right, in words for the person. The message is
// made printable when the error is made (core/text.hpp): whatever input a message echoes,
// its raw bytes never reach the terminal.
struct Error {
  explicit Error(std::string text) : message(core::printable_message(std::move(text))) {}
  std::string message;
};

template <typename T>
class [[nodiscard]] Result {
 public:
  Result(T value) : state_(std::move(value)) {}      // NOLINT: implicit by design
  Result(Error error) : state_(std::move(error)) {}  // NOLINT: implicit by design
  static Result failure(std::string message) { return Result(Error{std::move(message)}); }

  bool ok() const { return std::holds_alternative<T>(state_); }
  explicit operator bool() const { return ok(); }

  const T& value() const& {
    assert(ok() && "Result::value() on an error");
    return std::get<T>(state_);
  }
  T& value() & {
    assert(ok() && "Result::value() on an error");
    return std::get<T>(state_);
  }
  T&& value() && {
    assert(ok() && "Result::value() on an error");
    return std::get<T>(std::move(state_));
  }
  const T& operator*() const& { return value(); }
  const T* operator->() const { return &value(); }

  const Error& error() const {
    assert(!ok() && "Result::error() on a value");
    return std::get<Error>(state_);
  }

 private:
  std::variant<T, Error> state_;
};

// A Status is a Result without a value.
struct Ok {};
using Status = Result<Ok>;
inline Status ok_status() { return Status(Ok{}); }

}  // namespace werkbank
