// `werkbank plan verify PLAN --against NAME [--db DB]`: does a construction plan build the
// stored assembly? Runs the plan on reasoning's two-hand model (as `werkbank db add --plan`
// and the dialog's guide do) and compares liaison graphs exactly (dialog/verification.hpp).
#include <iostream>
#include <memory>

#include "registry.hpp"
#include "werkbank/core/bounded_lines.hpp"
#include "werkbank/db/assembly_store.hpp"
#include "werkbank/dialog/verification.hpp"

namespace werkbank::app {
namespace {

struct VerifyOptions {
  std::string plan, against, database;
};

// Exit 0: match; 1: mismatch (the differences on stdout) or a plan or database that cannot
// be read or used (on stderr); 2 is left to usage errors.
int run_verify(const VerifyOptions& options) {
  auto text = core::read_text_lines(options.plan);
  if (!text)
    return fail("plan verify", std::filesystem::exists(options.plan)
                                   ? "the plan file: " + text.error().message
                                   : "cannot open the plan file " + options.plan);
  auto database =
      db::Database::open(options.database.empty() ? db::Database::default_path()
                                                  : std::filesystem::path(options.database),
                         {.create = false, .read_only = true});
  if (!database) return fail("plan verify", database.error().message);
  db::DatabaseAssemblyStore store(database.value());
  auto verification = dialog::verify_plan_against(*text, options.plan, options.against, store);
  if (!verification) return fail("plan verify", verification.error().message);
  std::cout << verification->report() << "\n";
  return verification->match ? 0 : 1;
}

void setup(CLI::App& root, Invocation& invocation) {
  auto* plan =
      root.add_subcommand("plan", "Construction plans: verify one against a stored assembly");
  plan->require_subcommand(1);
  auto* verify = plan->add_subcommand(
      "verify",
      "Run PLAN with two hands and compare what it builds with the stored assembly NAME: "
      "prints 'match' (exit 0) or the differences (exit 1, as for a plan that cannot be read)");
  auto options = std::make_shared<VerifyOptions>();
  verify->add_option("PLAN", options->plan, "Plan file (one step per line)")->required();
  verify->add_option("--against", options->against, "Name of the stored assembly")->required();
  verify->add_option("--db", options->database, database_help());
  on_run(verify, invocation, [options] { return run_verify(*options); });
}

const CommandRegistration registration{51, &setup};

}  // namespace
}  // namespace werkbank::app
