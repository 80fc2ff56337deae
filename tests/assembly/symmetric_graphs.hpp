#pragma once
// Liaison lines of highly symmetric graphs, the inputs that made the canonical form run for a
// minute before issue 33 (tests/assembly/canonical_limits_test.cpp and
// bench/assembly_canonical.cpp).
#include <string>

namespace werkbank::assembly::symmetric_graphs {

// `count` separate seven-hole bars, each with `bolts` bolts through it and nothing else
// (the probe's 20 and 200 bars with seven bolts: 4 KB and 44 KB of liaison lines).
inline std::string separate_bars(int count, int bolts) {
  std::string text;
  for (int k = 1; k <= count; ++k)
    for (int b = 0; b < bolts; ++b)
      text += "red-round-bolt - wood-bar7#" + std::to_string(k) + "\n";
  return text;
}

// A chain of `count` seven-hole bars, each joined to the next by a bolt through both, with
// `free_bolts` more bolts through each bar alone: symmetric end to end, and each bar's free
// bolts interchangeable.
inline std::string bar_chain(int count, int free_bolts) {
  std::string text;
  for (int k = 1; k <= count; ++k) {
    const std::string bar = "wood-bar7#" + std::to_string(k);
    if (k < count)
      text += "red-round-bolt - " + bar + " - wood-bar7#" + std::to_string(k + 1) + "\n";
    for (int b = 0; b < free_bolts; ++b) text += "red-round-bolt - " + bar + "\n";
  }
  return text;
}

// A ring of `count` three-hole bars, each joined to the next by a bolt through both and one
// more bolt through its middle hole: every bar like every other (rotations and reflections).
inline std::string bar_ring(int count) {
  std::string text;
  for (int k = 1; k <= count; ++k) {
    const std::string bar = "wood-bar3#" + std::to_string(k);
    text += "red-round-bolt - " + bar + " - wood-bar3#" + std::to_string(k % count + 1) + "\n";
    text += "red-round-bolt - " + bar + "\n";
  }
  return text;
}

}  // namespace werkbank::assembly::symmetric_graphs
