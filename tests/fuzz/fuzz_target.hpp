#pragma once
// One fuzz target per parser (tests/fuzz/README.md). A target is a function of the input
// bytes that must never crash, leak, hang or trip the sanitizers, whatever the bytes are,
// and checks what the parser promises of what it accepts (FUZZ_CHECK: a printed value
// parses back to the same).
//
//   WERKBANK_FUZZ_TARGET(plan) {
//     if (auto plan = assembly::parse_plan(input))
//     FUZZ_CHECK(assembly::parse_plan(print_plan(*plan)));
//   }
//
// Built with clang and -DWERKBANK_FUZZ=ON, each target file is a libFuzzer program
// (LLVMFuzzerTestOneInput); in the normal build all targets register themselves in one test
// binary that runs every seed and every regression input of tests/fuzz/ through them, so a
// crash the fuzzer once found stays a test of every build.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <string_view>

namespace werkbank::fuzz {

using Target = void (*)(std::string_view input);

// The targets of the regression test binary, by name.
inline std::map<std::string, Target>& targets() {
  static std::map<std::string, Target> all;
  return all;
}

struct Registration {
  Registration(const char* name, Target target) { targets()[name] = target; }
};

[[noreturn]] inline void check_failed(const char* condition, const char* file, int line) {
  std::fprintf(stderr, "%s:%d: FUZZ_CHECK(%s) failed\n", file, line, condition);
  std::abort();
}

}  // namespace werkbank::fuzz

// A promise of the parser on an accepted input; a violation aborts (a finding).
#define FUZZ_CHECK(condition) \
  ((condition) ? (void)0 : ::werkbank::fuzz::check_failed(#condition, __FILE__, __LINE__))

#ifdef WERKBANK_LIBFUZZER
#define WERKBANK_FUZZ_ENTRY(name)                                                      \
  extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {  \
    werkbank_fuzz_##name(std::string_view(reinterpret_cast<const char*>(data), size)); \
    return 0;                                                                          \
  }
#else
#define WERKBANK_FUZZ_ENTRY(name)                                                \
  static const ::werkbank::fuzz::Registration werkbank_fuzz_registration_##name( \
      #name, &werkbank_fuzz_##name);
#endif

#define WERKBANK_FUZZ_TARGET(name)                          \
  static void werkbank_fuzz_##name(std::string_view input); \
  WERKBANK_FUZZ_ENTRY(name)                                 \
  static void werkbank_fuzz_##name(std::string_view input)
