// The dialog's demo section (dialog_demo.hpp).
#include "werkbank/pipeline/dialog_demo.hpp"

#include <fstream>
#include <iterator>
#include <ostream>

#include "werkbank/core/data_files.hpp"
#include "werkbank/db/assembly_store.hpp"
#include "werkbank/db/database.hpp"
#include "werkbank/dialog/verification.hpp"
#include "werkbank/pipeline/dialog_attachment.hpp"
#include "werkbank/reasoning/scene_io.hpp"

namespace werkbank::pipeline {
namespace {

// One "verify PLAN against NAME" line of the demo script: the verdict as `werkbank plan
// verify` gives it; false (after printing why) on an error.
bool verify(const std::string& line, const db::DatabaseAssemblyStore& store, std::ostream& out) {
  const auto against = line.find(" against ");
  const std::string file = line.substr(7, against - 7), name = line.substr(against + 9);
  std::ifstream in(data_file(file), std::ios::binary);
  const std::string text(std::istreambuf_iterator<char>(in), {});
  auto verification = dialog::verify_plan_against(text, file, name, store);
  if (!verification)
    return out << "  " << file << ": " << verification.error().message << "\n", false;
  out << "  werkbank plan verify data/" << file << " --against \"" << name << "\"  ->  "
      << verification->report() << "   (exit " << (verification->match ? 0 : 1) << ")\n";
  return true;
}

// Plays the script; false (after printing why) when an event is refused.
bool play(const std::vector<std::string>& script, Conversation& conversation,
          const db::DatabaseAssemblyStore& store, std::ostream& out) {
  for (const auto& line : script) {
    if (line.rfind("== ", 0) == 0) {
      out << "\n" << line.substr(3) << "\n";
    } else if (line.rfind("verify ", 0) == 0) {
      if (!verify(line, store, out)) return false;
    } else if (line[0] == '{') {
      out << "  [observed] " << line << "\n";
      auto observed = conversation.observe(line);
      if (!observed) return out << "  werkbank: " << observed.error().message << "\n", false;
      if (observed->has_value()) out << "  werkbank: " << (*observed)->text << "\n";
    } else {
      auto reply = conversation.respond(line);
      out << "  person:   " << line << "\n  werkbank: " << reply.text << "   ["
          << to_string(reply.act) << "]\n";
    }
  }
  return !script.empty();
}

}  // namespace

int dialog_demo(const std::filesystem::path& database,
                const std::function<std::vector<std::string>()>& script, std::ostream& out) {
  const auto path = database.empty() ? db::Database::default_path() : database;
  auto opened = db::Database::open(path);
  if (!opened) return out << "cannot open the database: " << opened.error().message << "\n", 1;
  auto scene = reasoning::load_scene(data_file("dialog/demo_scene.json"));
  if (!scene) return out << scene.error().message << "\n", 1;
  db::DatabaseAssemblyStore store(opened.value());
  Conversation conversation(*scene, &store);
  out << "Scene " << data_file("dialog/demo_scene.json").string() << ", database " << path.string()
      << ".\n"
      << "Lines starting with '{' are actions the cameras observed.\n\n";
  return play(script(), conversation, store, out) ? 0 : 1;
}

}  // namespace werkbank::pipeline
