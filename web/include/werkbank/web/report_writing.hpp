#pragma once
// `werkbank report`'s run: the page of a recorded run (report.hpp) written to a file (or
// "-", standard output), then its summary: "wrote FILE: N actions (M of T true actions
// found), A assemblies, H hand frames", or one JSON object (on `err` when the page went to
// `out`). Problems go to `err` as `werkbank report: …`.
//
//   return write_report({.run_dir = "run"}, "report.html", false, std::cout, std::cerr);

#include <iosfwd>
#include <string>

#include "werkbank/web/report.hpp"

namespace werkbank::web {

// The exit code: 0, or 1 when the report cannot be made or written.
int write_report(const ReportOptions& options, const std::string& file, bool json,
                 std::ostream& out, std::ostream& err);

}  // namespace werkbank::web
