#pragma once
// The baufix part catalogue (thesis p. 34, Eq. 6.15), loaded from data/parts.json.
//
// Each part type has a function in the assembly grammar (bolt / misc / nut part), its ports
// (holes a bolt passes through, threads a bolt screws into), its thickness on a bolt, and
// for bolts the thread length (p. 35: the thread length and the size of the misc parts
// determine how many misc parts fit on a bolt). Colours are words from the catalogue.
//
//   auto catalogue = Catalogue::load_file(data_file("parts.json"));
//   const PartType* bar = catalogue->find_type("bar3");   // 3 holes, misc
//   catalogue->offers("wood", "bar3");                   // true

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "werkbank/core/result.hpp"

namespace werkbank::assembly {

enum class PartFunction { bolt, misc, nut };

std::string_view to_string(PartFunction function);

struct PartType {
  std::string name;  // "round-bolt", "bar3", "rhomb-nut", …
  PartFunction function = PartFunction::misc;
  int holes = 0;                     // ports a bolt can pass through (misc parts)
  int threads = 0;                   // ports a bolt can be screwed into (nut parts)
  double thickness = 0;              // thread it uses on a bolt, in baufix length units
  double thread_length = 0;          // bolts only: thread available for misc and nut parts
  bool consumes_thread = false;      // nuts only: takes all remaining thread (cube)
  std::string head;                  // bolts only: "round" or "hexagon"
  std::vector<std::string> colours;  // the colours this type comes in
  std::vector<std::string> words;    // English words for it ("3-hole bar", "three-hole bar")
};

class Catalogue {
 public:
  // Parses the JSON text of a catalogue; `source` names it in error messages. A broken
  // entry is reported with its index, type and field: "parts.json: types[3] (bar5):
  // holes must be an integer >= 0, got -1".
  static Result<Catalogue> parse(std::string_view json_text, std::string_view source);
  static Result<Catalogue> load_file(const std::filesystem::path& path);
  // The catalogue in data_file("parts.json"), loaded once. Aborts with the error message
  // when the shipped catalogue is broken (a broken installation is a bug).
  static const Catalogue& standard();

  const std::vector<PartType>& types() const { return types_; }
  const PartType* find_type(std::string_view name) const;
  // Every colour any type comes in, sorted, without duplicates.
  const std::vector<std::string>& colours() const { return colours_; }
  bool is_colour(std::string_view colour) const;
  // Whether `type` comes in `colour`.
  bool offers(std::string_view colour, std::string_view type) const;

 private:
  std::vector<PartType> types_;
  std::vector<std::string> colours_;
};

}  // namespace werkbank::assembly
