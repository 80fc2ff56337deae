// `werkbank report RUN_DIR --out report.html [--truth EVENTS.jsonl] [--json]`: a recorded run
// (`werkbank run --record RUN_DIR`) as one self-contained HTML page (web/report_writing.hpp).
#include <iostream>
#include <memory>

#include "registry.hpp"
#include "werkbank/web/report_writing.hpp"

namespace werkbank::app {
namespace {

struct ReportOptions {
  std::string run_dir, out = "report.html", truth, title;
  bool json = false;
};

int run_report(const ReportOptions& o) {
  web::ReportOptions options;
  options.run_dir = o.run_dir;
  options.truth = o.truth;
  options.title = o.title;
  return web::write_report(options, o.out, o.json, std::cout, std::cerr);
}

void setup(CLI::App& root, Invocation& invocation) {
  auto* cmd = root.add_subcommand(
      "report",
      "A recorded run (werkbank run --record DIR) as one HTML page with pictures: actions "
      "against the truth, hands, table, assemblies, trajectories, end probabilities, dialog, "
      "stage timings");
  auto o = std::make_shared<ReportOptions>();
  cmd->add_option("run_dir", o->run_dir, "The recording folder of `werkbank run --record`")
      ->required();
  cmd->add_option("--out", o->out, "The HTML file to write (default report.html; - for stdout)");
  cmd->add_option("--truth", o->truth,
                  "True action events (the events stream's format; default "
                  "RUN_DIR/truth-events.jsonl when it exists)");
  cmd->add_option("--title", o->title, "The page's title (default: werkbank run RUN_DIR)");
  cmd->add_flag("--json", o->json, "Print the summary as one JSON object");
  on_run(cmd, invocation, [o] { return run_report(*o); });
}

const CommandRegistration registration{31, &setup};

}  // namespace
}  // namespace werkbank::app
