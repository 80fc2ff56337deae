// `werkbank dialog`: talk to werkbank in text about the table, the hands and the named
// assemblies (thesis p. 42, 133-136); and the demo's scripted conversation.
#include <unistd.h>

#include <chrono>
#include <deque>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>

#include "dialog_speech.hpp"
#include "registry.hpp"
#include "werkbank/core/data_files.hpp"
#include "werkbank/db/assembly_store.hpp"
#include "werkbank/db/database.hpp"
#include "werkbank/dialog/memory.hpp"
#include "werkbank/dialog/verification.hpp"
#include "werkbank/dialog/virtual_constructor.hpp"
#include "werkbank/pipeline/dialog_attachment.hpp"
#include "werkbank/reasoning/scene_io.hpp"

namespace werkbank::app {
namespace {

struct DialogOptions {
  std::string database;
  std::string scene;
  bool json = false;
  bool act = false;           // --act: the virtual constructor
  std::string session;        // --session: a recorded session to answer questions about the past
  std::string lang = "auto";  // --lang: en, de, auto
  SpeechFlags speech;         // --speech-in, --speech-out (dialog_speech.hpp)
};

// --act: every instruction understood is carried out on the scene (dialog/
// virtual_constructor.hpp) — its event lines are read before the next typed line, applied
// through the two-hand model like typed ones, and the hands are shown after each.
struct VirtualConstructor {
  std::deque<std::string> pending;  // event lines still to apply

  void instructed(const dialog::Reply& reply, const reasoning::SceneState& scene) {
    if (reply.act != dialog::Act::instruction || !reply.action) return;
    for (auto& line : dialog::enact(*reply.action, scene)) pending.push_back(std::move(line));
  }
  // The typed lines, with the pending event lines first.
  std::unique_ptr<pipeline::Source> source(std::unique_ptr<pipeline::Source> typed, bool json) {
    auto shared = std::shared_ptr<pipeline::Source>(std::move(typed));
    return std::make_unique<pipeline::GeneratorSource>(
        "stdin", pipeline::StreamType::observations,
        [this, shared, json]() -> std::optional<pipeline::Packet> {
          if (pending.empty()) return shared->next();
          const std::string line = pending.front();
          pending.pop_front();
          if (!json) std::cout << "  [act] " << line << "\n";
          return pipeline::Packet(*pipeline::dialog_line_observation(line));
        });
  }
  // After each action event: what the hands hold (JSON: the event line).
  void show(pipeline::Workbench& workbench, bool json) {
    workbench.subscribe([json](const pipeline::WorkbenchEvent& e) {
      if (e.kind != pipeline::WorkbenchEvent::Kind::action ||
          e.action.kind == reasoning::ActionKind::fusion)
        return;
      if (json)
        std::cout << reasoning::to_json_line(e.action) << "\n";
      else
        std::cout << "  [hands] " << reasoning::describe(e.action.hands) << "\n";
    });
  }
};

// Typed lines carry the seconds since the dialog started (an event line's own "t" is kept),
// so that answers about the past say "12 seconds ago".
std::unique_ptr<pipeline::Source> timed(std::unique_ptr<pipeline::Source> typed) {
  auto shared = std::shared_ptr<pipeline::Source>(std::move(typed));
  const auto start = std::chrono::steady_clock::now();
  return std::make_unique<pipeline::GeneratorSource>(
      "stdin", pipeline::StreamType::observations, [shared, start]() {
        auto packet = shared->next();
        if (packet && std::holds_alternative<reasoning::Observation>(*packet))
          std::get<reasoning::Observation>(*packet).t =
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        return packet;
      });
}

void add_act_options(CLI::App* cmd, DialogOptions& options) {
  cmd->add_flag("--act", options.act,
                "Virtual constructor: carry out each instruction understood on the scene "
                "(as observed pick/put/screw/place events) and show the hands after each");
}

// --session N|last: questions about the past are answered from that session's log.
Status recall_option(const DialogOptions& options, db::Database& database, dialog::Dialog& dialog) {
  if (options.session.empty()) return ok_status();
  db::SessionId id = 0;
  if (options.session == "last") {
    auto sessions = database.list_sessions();
    if (!sessions) return sessions.error();
    if (sessions->empty()) return Status::failure("the database has no recorded session");
    id = sessions->back().id;
  } else {
    try {
      std::size_t used = 0;
      id = std::stoll(options.session, &used);
      if (used != options.session.size()) throw std::invalid_argument("");
    } catch (const std::exception&) {
      return Status::failure("--session must be a session number or 'last', got '" +
                             options.session + "'");
    }
  }
  auto recalled = dialog::recall_session(database, id);
  if (!recalled) return recalled.error();
  for (const auto& p : recalled->problems) std::cerr << "werkbank dialog: " << p << "\n";
  dialog.recall(std::move(recalled->memory));
  return ok_status();
}

// Prints one reply: the text, or one JSON line.
void print(const dialog::Reply& reply, bool json, std::ostream& out) {
  if (json)
    out << dialog::to_json(reply) << "\n";
  else
    out << reply.text << "\n";
  out.flush();
}

// `werkbank dialog` is a configuration of the Workbench: the scene file as its start, the
// database as the dialog's store of names, standard input as a source of utterances and
// event lines; the dialog attached reads the Workbench's scene (the only one).
int run_dialog(const DialogOptions& options) {
  pipeline::WorkbenchOptions bench;
  bench.scene = options.scene;
  auto workbench = pipeline::Workbench::create(bench);
  if (!workbench) {
    std::cerr << "werkbank dialog: " << workbench.error().message << "\n";
    return 1;
  }
  const auto path = options.database.empty() ? db::Database::default_path()
                                             : std::filesystem::path(options.database);
  auto database = db::Database::open(path);
  if (!database) {
    std::cerr << "werkbank dialog: " << database.error().message << "\n";
    return 1;
  }
  db::DatabaseAssemblyStore store(database.value());
  dialog::Dialog dialog(&store);
  dialog.set_language(*dialog::language_choice(options.lang));
  if (auto recalled = recall_option(options, database.value(), dialog); !recalled) {
    std::cerr << "werkbank dialog: " << recalled.error().message << "\n";
    return 1;
  }
  std::unique_ptr<SpokenDialog> speech;
  if (options.speech.active()) {
    auto spoken = SpokenDialog::create(options.speech, store);
    if (!spoken) {
      std::cerr << "werkbank dialog: " << spoken.error().message << "\n";
      return 1;
    }
    speech = std::move(spoken).value();
  }
  VirtualConstructor constructor;
  auto& bench_ref = workbench.value();
  pipeline::attach_dialog(bench_ref, dialog, [&](const dialog::Reply& reply) {
    if (speech)
      speech->reply(reply, options.json, std::cout);
    else
      print(reply, options.json, std::cout);
    if (options.act) constructor.instructed(reply, bench_ref.scene());
  });
  if (options.act) constructor.show(bench_ref, options.json);
  if (speech && speech->listens()) return speech->listen(bench_ref, options.json, std::cout);
  const bool terminal = isatty(STDIN_FILENO) == 1;
  auto typed = pipeline::dialog_line_source(std::cin, "stdin", [terminal] {
    if (terminal) std::cout << "> " << std::flush;
  });
  workbench.value().add_source(
      timed(options.act ? constructor.source(std::move(typed), options.json) : std::move(typed)));
  if (auto run = workbench.value().run(); !run) {
    std::cerr << "werkbank dialog: " << run.error().message << "\n";
    return 1;
  }
  if (terminal) std::cout << "\n";
  return 0;
}

void setup(CLI::App& root, Invocation& invocation) {
  auto* cmd = root.add_subcommand(
      "dialog",
      "Talk to werkbank in text: instructions, questions about the hands and the table, names, "
      "guided building. Reads stdin line by line; a line starting with '{' is a JSON event "
      "(pick, place, put, screw, new) applied to the scene");
  auto options = std::make_shared<DialogOptions>();
  cmd->add_option("--db", options->database,
                  "Assembly database (default: " + db::Database::default_path().string() + ")");
  cmd->add_option("--scene", options->scene,
                  "Scene file: {\"table\":[{\"id\":…,\"part\"|\"assembly\":…,\"x\":…,\"y\":…}],"
                  "\"hands\":{\"left\":…,\"right\":…}}");
  cmd->add_flag("--json", options->json,
                "One JSON line per reply: input, reply, act, referents, action (and candidates)");
  cmd->add_option("--session", options->session,
                  "Answer questions about the past ('what did I do last?', 'how did I build the "
                  "propeller?') from this recorded session of the database (a number, as "
                  "`werkbank db list` shows, or 'last'); default: the scene's own history");
  cmd->add_option("--lang", options->lang,
                  "Language of utterances and replies: en, de (German, data/dialog/"
                  "lexicon-de.json) or auto (each utterance's own; default)")
      ->check(CLI::IsMember({"en", "de", "auto"}));
  add_act_options(cmd, *options);
  add_speech_options(cmd, options->speech);
  on_run(cmd, invocation, [options] { return run_dialog(*options); });
}

// Plays a script of utterances and event lines; false (after printing why) when an event is
// refused, which a demo script must never have.
template <std::size_t N>
bool play(pipeline::Conversation& conversation, const char* const (&script)[N], std::ostream& out) {
  for (const char* line : script) {
    if (line[0] == '{') {
      out << "  [observed] " << line << "\n";
      auto observed = conversation.observe(line);
      if (!observed) {
        out << "  werkbank: " << observed.error().message << "\n";
        return false;
      }
      if (observed->has_value()) out << "  werkbank: " << (*observed)->text << "\n";
      continue;
    }
    auto reply = conversation.respond(line);
    out << "  person:   " << line << "\n  werkbank: " << reply.text << "   ["
        << to_string(reply.act) << "]\n";
  }
  return true;
}

// The demo: a short conversation over a small session, with the demo's database.
int demo_dialog(DemoContext& context) {
  auto& out = context.out;
  const auto path = context.database.empty() ? db::Database::default_path() : context.database;
  auto database = db::Database::open(path);
  if (!database) {
    out << "cannot open the database: " << database.error().message << "\n";
    return 1;
  }
  auto scene = reasoning::load_scene(data_file("dialog/demo_scene.json"));
  if (!scene) {
    out << scene.error().message << "\n";
    return 1;
  }
  db::DatabaseAssemblyStore store(database.value());
  pipeline::Conversation conversation(*scene, &store);
  out << "Scene " << data_file("dialog/demo_scene.json").string() << ", database " << path.string()
      << ".\n"
      << "Lines starting with '{' are actions the cameras observed.\n\n";
  const char* const script[] = {
      "what is on the table?",
      "what is in my hands?",
      "take the bolt",
      "the red one",
      R"({"event":"pick","hand":"left","id":"p1"})",
      "put the cube on the bar",
      "take the three-hole bar",
      R"({"event":"pick","hand":"right","id":"p4"})",
      "what am I holding?",
      R"({"event":"put","hand":"left"})",
      "is it complete?",
      "what can I put on it?",
      R"({"event":"pick","hand":"right","id":"p5"})",
      R"({"event":"screw","hand":"left"})",
      R"({"event":"place","hand":"left","x":250,"y":320})",
      "this is the demo propeller",
      "where is the demo propeller?",
      "take the sprocket",
      "does this match the demo propeller?",
  };
  if (!play(conversation, script, out)) return 1;
  // Plan verification against the assembly just named (werkbank plan verify).
  out << "\nPlan verification against the stored demo propeller:\n";
  for (const char* file : {"plans/demo-propeller.plan", "plans/demo-propeller-with-ring.plan",
                           "plans/demo-propeller-impossible.plan"}) {
    std::ifstream in(data_file(file));
    std::stringstream text;
    text << in.rdbuf();
    auto verification = dialog::verify_plan_against(text.str(), file, "demo propeller", store);
    if (!verification) {
      out << "  " << file << ": " << verification.error().message << "\n";
      return 1;
    }
    out << "  werkbank plan verify data/" << file << " --against \"demo propeller\"  ->  "
        << verification->report() << "   (exit " << (verification->match ? 0 : 1) << ")\n";
  }
  // Guided rebuild from the stored structure, with feedback on each observed action.
  out << "\nGuided rebuild:\n";
  const char* const rebuild[] = {
      "let's build the demo propeller",
      R"({"event":"pick","hand":"left","id":"p2"})",
      R"({"event":"place","hand":"left","x":220,"y":310})",
      R"({"event":"new","id":"p8","part":"red-round-bolt","x":100,"y":420})",
      R"({"event":"new","id":"p9","part":"wood-bar3","x":200,"y":420})",
      R"({"event":"new","id":"p10","part":"yellow-cube","x":300,"y":420})",
      R"({"event":"pick","hand":"left","id":"p8"})",
      "what next?",
      R"({"event":"pick","hand":"right","id":"p9"})",
      R"({"event":"put","hand":"left"})",
      R"({"event":"pick","hand":"right","id":"p10"})",
      R"({"event":"screw","hand":"left"})",
      R"({"event":"place","hand":"left","x":400,"y":420})",
      "how many demo propellers are there?",
  };
  if (!play(conversation, rebuild, out)) return 1;
  return 0;
}

const CommandRegistration registration{50, &setup};
const DemoRegistration demo{50, "Talking to werkbank", &demo_dialog};

}  // namespace
}  // namespace werkbank::app
