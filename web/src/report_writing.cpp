// `werkbank report`'s run (report_writing.hpp).
#include "werkbank/web/report_writing.hpp"

#include <fstream>
#include <nlohmann/json.hpp>
#include <ostream>

namespace werkbank::web {
namespace {

void print_summary(const ReportResult& report, const std::string& file, bool json,
                   std::ostream& out, std::ostream& err) {
  if (json) {
    nlohmann::json j{{"out", file},
                     {"actions", report.actions},
                     {"assemblies", report.assemblies},
                     {"hand_frames", report.hand_frames},
                     {"events", report.events},
                     {"problems", report.problems.size()}};
    if (report.truth_actions >= 0) {
      j["truth_actions"] = report.truth_actions;
      j["matched"] = report.matched;
    }
    (file == "-" ? err : out) << j.dump() << "\n";
  } else if (file != "-") {
    if (!report.events) {
      out << "wrote " << file << ": the run had no events (nothing picked, placed or said), "
          << report.hand_frames << " hand frames\n";
      return;
    }
    out << "wrote " << file << ": " << report.actions << " actions";
    if (report.truth_actions >= 0)
      out << " (" << report.matched << " of " << report.truth_actions << " true actions found)";
    out << ", " << report.assemblies << " assemblies, " << report.hand_frames << " hand frames\n";
  }
}

}  // namespace

int write_report(const ReportOptions& options, const std::string& file, bool json,
                 std::ostream& out, std::ostream& err) {
  auto report = make_report(options);
  if (!report) {
    err << "werkbank report: " << report.error().message << "\n";
    return 1;
  }
  for (const auto& p : report->problems) err << "werkbank report: " << p << "\n";
  if (file == "-") {
    out << report->html;
  } else {
    std::ofstream page(file, std::ios::binary);
    page << report->html;
    if (!page) {
      err << "werkbank report: cannot write " << file << "\n";
      return 1;
    }
  }
  print_summary(*report, file, json, out, err);
  return 0;
}

}  // namespace werkbank::web
