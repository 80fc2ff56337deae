// `werkbank dialog`: talk to werkbank in text (or speech, speech/voice_dialog.hpp) about the
// table, the hands and the named assemblies (thesis p. 42, 133-136); and the demo's scripted
// conversation (data/demo/dialog-*.txt).
#include <unistd.h>

#include <chrono>
#include <deque>
#include <iostream>
#include <memory>
#include <sstream>

#include "registry.hpp"
#include "werkbank/core/data_files.hpp"
#include "werkbank/db/assembly_store.hpp"
#include "werkbank/dialog/memory.hpp"
#include "werkbank/dialog/verification.hpp"
#include "werkbank/dialog/virtual_constructor.hpp"
#include "werkbank/pipeline/dialog_attachment.hpp"
#include "werkbank/reasoning/scene_io.hpp"
#include "werkbank/speech/voice_dialog.hpp"

namespace werkbank::app {
namespace {

struct DialogOptions {
  std::string database, scene;
  bool json = false;
  bool act = false;           // --act: the virtual constructor
  std::string session;        // --session: a recorded session to answer questions about the past
  std::string lang = "auto";  // --lang: en, de, auto
  speech::VoiceDialogOptions speech;  // --speech-in, --speech-out, --voice, --speech-confidence
};

// The typed lines as observations stamped with the seconds since the dialog started (so that
// answers about the past say "12 seconds ago"). With --act (dialog/virtual_constructor.hpp)
// the event lines of each instruction carried out come first, shown as "  [act] …".
std::unique_ptr<pipeline::Source> typed_lines(std::unique_ptr<pipeline::Source> typed,
                                              std::deque<std::string>& acted, bool json) {
  auto shared = std::shared_ptr<pipeline::Source>(std::move(typed));
  const auto start = std::chrono::steady_clock::now();
  return std::make_unique<pipeline::GeneratorSource>(
      "stdin", pipeline::StreamType::observations,
      [shared, start, &acted, json]() -> std::optional<pipeline::Packet> {
        std::optional<pipeline::Packet> packet;
        if (acted.empty()) {
          packet = shared->next();
        } else {
          if (!json) std::cout << "  [act] " << acted.front() << "\n";
          packet = pipeline::Packet(*pipeline::dialog_line_observation(acted.front()));
          acted.pop_front();
        }
        if (packet && std::holds_alternative<reasoning::Observation>(*packet))
          std::get<reasoning::Observation>(*packet).t =
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        return packet;
      });
}

// --act: after each action event, what the hands hold (JSON: the event line).
void show_hands(pipeline::Workbench& workbench, bool json) {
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

// --session N|last: questions about the past are answered from that session's log.
Status recall_option(const std::string& session, db::Database& database, dialog::Dialog& dialog) {
  if (session.empty()) return ok_status();
  db::SessionId id = 0;
  if (session == "last") {
    auto sessions = database.list_sessions();
    if (!sessions) return sessions.error();
    if (sessions->empty()) return Status::failure("the database has no recorded session");
    id = sessions->back().id;
  } else {
    std::istringstream number(session);
    if (!(number >> id) || !number.eof())
      return Status::failure("--session must be a session number or 'last', got '" + session + "'");
  }
  auto recalled = dialog::recall_session(database, id);
  if (!recalled) return recalled.error();
  for (const auto& p : recalled->problems) std::cerr << "werkbank dialog: " << p << "\n";
  dialog.recall(std::move(recalled->memory));
  return ok_status();
}

int fail(const Error& error) {
  std::cerr << "werkbank dialog: " << error.message << "\n";
  return 1;
}

// `werkbank dialog` is a configuration of the Workbench: the scene file as its start, the
// database as the dialog's store of names, standard input (or speech) as a source of
// utterances and event lines; the dialog attached reads the Workbench's scene (the only one).
int run_dialog(const DialogOptions& o) {
  pipeline::WorkbenchOptions bench;
  bench.scene = o.scene;
  auto workbench = pipeline::Workbench::create(bench);
  if (!workbench) return fail(workbench.error());
  auto database = db::Database::open(o.database.empty() ? db::Database::default_path()
                                                        : std::filesystem::path(o.database));
  if (!database) return fail(database.error());
  db::DatabaseAssemblyStore store(database.value());
  dialog::Dialog dialog(&store);
  dialog.set_language(*dialog::language_choice(o.lang));
  if (auto recalled = recall_option(o.session, database.value(), dialog); !recalled)
    return fail(recalled.error());
  std::unique_ptr<speech::VoiceDialog> spoken;
  if (o.speech.active()) {
    auto created = speech::VoiceDialog::create(o.speech, store);
    if (!created) return fail(created.error());
    spoken = std::move(created).value();
  }
  std::deque<std::string> acted;  // --act: event lines still to apply
  auto& bench_ref = workbench.value();
  pipeline::attach_dialog(bench_ref, dialog, [&](const dialog::Reply& reply) {
    if (spoken)
      spoken->reply(reply, o.json, std::cout);
    else
      std::cout << (o.json ? dialog::to_json(reply) : reply.text) << "\n" << std::flush;
    if (o.act && reply.act == dialog::Act::instruction && reply.action)
      for (auto& line : dialog::enact(*reply.action, bench_ref.scene()))
        acted.push_back(std::move(line));
  });
  if (o.act) show_hands(bench_ref, o.json);
  if (spoken && spoken->listens()) {
    const auto deliver = [&](const std::string& utterance) {
      if (auto observation = pipeline::dialog_line_observation(utterance))
        if (auto pushed = bench_ref.push(*observation); !pushed) fail(pushed.error());
    };
    return spoken->listen(deliver, o.json, std::cout, std::cerr);
  }
  const bool terminal = isatty(STDIN_FILENO) == 1;
  auto typed = pipeline::dialog_line_source(std::cin, "stdin", [terminal] {
    if (terminal) std::cout << "> " << std::flush;
  });
  bench_ref.add_source(typed_lines(std::move(typed), acted, o.json));
  if (auto run = bench_ref.run(); !run) return fail(run.error());
  if (terminal) std::cout << "\n";
  return 0;
}

void setup(CLI::App& root, Invocation& invocation) {
  auto* cmd = root.add_subcommand(
      "dialog",
      "Talk to werkbank in text: instructions, questions about the hands and the table, names, "
      "guided building. Reads stdin line by line; a line starting with '{' is a JSON event "
      "(pick, place, put, screw, new) applied to the scene");
  auto o = std::make_shared<DialogOptions>();
  cmd->add_option("--db", o->database, database_help());
  cmd->add_option("--scene", o->scene,
                  "Scene file: {\"table\":[{\"id\":…,\"part\"|\"assembly\":…,\"x\":…,\"y\":…}],"
                  "\"hands\":{\"left\":…,\"right\":…}}");
  cmd->add_flag("--json", o->json,
                "One JSON line per reply: input, reply, act, referents, action (and candidates)");
  cmd->add_option("--session", o->session,
                  "Answer questions about the past ('what did I do last?', 'how did I build the "
                  "propeller?') from this recorded session of the database (a number, as "
                  "`werkbank db list` shows, or 'last'); default: the scene's own history");
  cmd->add_option("--lang", o->lang,
                  "Language of utterances and replies: en, de (German, data/dialog/"
                  "lexicon-de.json) or auto (each utterance's own; default)")
      ->check(CLI::IsMember({"en", "de", "auto"}));
  cmd->add_flag("--act", o->act,
                "Virtual constructor: carry out each instruction understood on the scene "
                "(as observed pick/put/screw/place events) and show the hands after each");
  cmd->add_option("--speech-in", o->speech.in,
                  "Speak instead of typing: a 16-bit PCM WAV file, a folder of them (in name "
                  "order), or 'mic' (PocketSphinx's audio input); the recognised words and their "
                  "confidence go into the JSON");
  cmd->add_option("--speech-out", o->speech.out,
                  "Speak every reply with eSpeak NG: a folder (reply-0001.wav, …) or 'speaker'");
  cmd->add_option("--voice", o->speech.voice,
                  "eSpeak NG voice for the replies, e.g. en-us, en-gb-x-rp, en-us+f3 (default from "
                  "data/speech/options.json)");
  cmd->add_option("--speech-confidence", o->speech.threshold,
                  "Below this confidence werkbank asks \"Did you say …?\" instead of acting "
                  "(default from data/speech/options.json)")
      ->check(CLI::Range(0.0, 1.0));
  on_run(cmd, invocation, [o] { return run_dialog(*o); });
}

// One "verify PLAN against NAME" line of the demo script: the verdict as `werkbank plan
// verify` gives it; false (after printing why) on an error.
bool verify(const std::string& line, const db::DatabaseAssemblyStore& store, std::ostream& out) {
  const auto against = line.find(" against ");
  const std::string file = line.substr(7, against - 7), name = line.substr(against + 9);
  const auto text = read_text(data_file(file).string());
  auto verification = dialog::verify_plan_against(text ? *text : "", file, name, store);
  if (!verification)
    return out << "  " << file << ": " << verification.error().message << "\n", false;
  out << "  werkbank plan verify data/" << file << " --against \"" << name << "\"  ->  "
      << verification->report() << "   (exit " << (verification->match ? 0 : 1) << ")\n";
  return true;
}

// Plays the script data/demo/dialog.txt (its first comment says how it reads); false (after
// printing why) when an event is refused, which a demo script must never have.
bool play(pipeline::Conversation& conversation, const db::DatabaseAssemblyStore& store,
          std::ostream& out) {
  const auto script = demo_script("dialog.txt", out);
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

// The demo: a short conversation over a small session with the demo's database, plan
// verification against the assembly just named, and a guided rebuild from its structure.
int demo_dialog(DemoContext& context) {
  auto& out = context.out;
  const auto path = context.database.empty() ? db::Database::default_path() : context.database;
  auto database = db::Database::open(path);
  if (!database) return out << "cannot open the database: " << database.error().message << "\n", 1;
  auto scene = reasoning::load_scene(data_file("dialog/demo_scene.json"));
  if (!scene) return out << scene.error().message << "\n", 1;
  db::DatabaseAssemblyStore store(database.value());
  pipeline::Conversation conversation(*scene, &store);
  out << "Scene " << data_file("dialog/demo_scene.json").string() << ", database " << path.string()
      << ".\n"
      << "Lines starting with '{' are actions the cameras observed.\n\n";
  return play(conversation, store, out) ? 0 : 1;
}

const CommandRegistration registration{50, &setup};
const DemoRegistration demo{50, "Talking to werkbank", &demo_dialog};

}  // namespace
}  // namespace werkbank::app
