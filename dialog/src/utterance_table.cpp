// The dialog's utterance set from data/dialog/utterances.json.
#include "werkbank/dialog/utterance_table.hpp"

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "werkbank/assembly/notation.hpp"
#include "werkbank/core/json_problems.hpp"
#include "werkbank/reasoning/scene_io.hpp"

namespace werkbank::dialog {

Result<assembly::InMemoryAssemblyStore> UtteranceTable::store() const {
  assembly::InMemoryAssemblyStore store;
  for (const auto& n : names) {
    auto parsed = assembly::parse_assembly(n.assembly);
    if (!parsed)
      return Result<assembly::InMemoryAssemblyStore>::failure("name '" + n.name +
                                                              "': " + parsed.error().message);
    if (auto given = store.give_name(*parsed, n.name); !given)
      return Result<assembly::InMemoryAssemblyStore>::failure(given.error().message);
    if (!n.plan.empty())
      if (auto added = store.add_plan(n.name, n.plan); !added)
        return Result<assembly::InMemoryAssemblyStore>::failure(added.error().message);
  }
  return store;
}

Result<UtteranceTable> UtteranceTable::parse(std::string_view json_text, std::string_view source) {
  const std::string where(source);
  UtteranceTable table;
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(json_text);
  } catch (const nlohmann::json::exception& e) {
    return Result<UtteranceTable>::failure(where + ": " + core::json_problem(json_text, e.what()));
  }
  try {
    if (j.value("format", "") != "werkbank-utterance-table/1")
      return Result<UtteranceTable>::failure(where +
                                             ": format must be \"werkbank-utterance-table/1\"");
    auto scene = reasoning::parse_scene(j.at("scene").dump(), where + " (scene)");
    if (!scene) return Result<UtteranceTable>::failure(scene.error().message);
    table.scene = std::move(scene).value();
    for (const auto& n : j.at("names"))
      table.names.push_back({n.at("name"), n.at("assembly"), n.value("plan", "")});
    for (const auto& c : j.at("cases")) {
      UtteranceCase u;
      u.language = c.value("lang", "en");
      u.before = c.value("before", std::vector<std::string>{});
      u.utterance = c.at("utterance");
      u.act = c.at("act");
      u.referents = c.at("referents").get<std::vector<std::string>>();
      u.verb = c.value("verb", "");
      u.object = c.value("object", "");
      u.target = c.value("target", "");
      u.reply_contains = c.value("reply_contains", "");
      u.candidates = c.value("candidates", std::vector<std::string>{});
      table.cases.push_back(std::move(u));
    }
  } catch (const nlohmann::json::exception& e) {
    return Result<UtteranceTable>::failure(where + ": " + core::json_library_words(e.what()));
  }
  return table;
}

Result<UtteranceTable> UtteranceTable::load_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in)
    return Result<UtteranceTable>::failure(path.string() + ": cannot open the utterance table");
  std::stringstream text;
  text << in.rdbuf();
  return parse(text.str(), path.string());
}

}  // namespace werkbank::dialog
