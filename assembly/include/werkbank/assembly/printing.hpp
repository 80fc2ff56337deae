#pragma once
// The texts `werkbank assembly …` and `werkbank catalogue` print: every structural
// description of a text, a recognised cluster's structure and report, a cluster as JSON, a
// process structure's lines, and the part catalogue as a table or JSON lines.
//
//   auto all = describe_text("bolt#1 - bar3 - cube#1");  // the notations of one liaison graph
//   std::cout << recognition_report(cluster, *recognise(cluster));
//   std::cout << catalogue_table(Catalogue::standard());

#include <string>
#include <string_view>
#include <vector>

#include "werkbank/assembly/catalogue.hpp"
#include "werkbank/assembly/fusion.hpp"
#include "werkbank/assembly/recognition.hpp"

namespace werkbank::assembly {

// Every structural description of `text`, an assembly in the notation or liaison lines; an
// error when the grammar has none (a cycle, or parts that are not one assembly).
Result<std::vector<Assembly>> describe_text(std::string_view text);

// {"parts":[{"type":…,"x":…,"y":…,"colour":…,"axis":[…]}, …]}: what parse_cluster reads.
std::string cluster_json(const Cluster& cluster);
// "structure: …", a "liaison: …" line per bolt, "unexplained: …" and the report's "# …" lines.
std::string recognition_report(const Cluster& cluster, const RecognitionResult& result);

// "NAME: e - e" per line, the lines after the first indented by `indent`.
std::string process_text(const ProcessStructure& process, const std::string& indent);

// type, role, holes, threads, thickness, thread length and colours, one row per type.
std::string catalogue_table(const Catalogue& catalogue);
// One JSON object per type.
std::string catalogue_json_lines(const Catalogue& catalogue);

}  // namespace werkbank::assembly
