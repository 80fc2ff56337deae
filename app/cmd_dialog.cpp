// `werkbank dialog`: talk to werkbank in text (or speech, speech/voice_dialog.hpp) about the
// table, the hands and the named assemblies (thesis p. 42, 133-136); and the demo's scripted
// conversation (data/demo/dialog-*.txt).
#include <unistd.h>

#include <deque>
#include <iostream>
#include <memory>

#include "registry.hpp"
#include "werkbank/db/assembly_store.hpp"
#include "werkbank/dialog/virtual_constructor.hpp"
#include "werkbank/pipeline/dialog_attachment.hpp"
#include "werkbank/pipeline/dialog_demo.hpp"
#include "werkbank/pipeline/dialog_run.hpp"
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
  if (auto recalled = pipeline::recall_session(o.session, database.value(), dialog, std::cerr);
      !recalled)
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
  if (o.act) pipeline::show_hands(bench_ref, o.json, std::cout);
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
  bench_ref.add_source(pipeline::typed_lines(std::move(typed), acted, o.json, std::cout));
  if (auto run = bench_ref.run(); !run) return fail(run.error());
  if (terminal) std::cout << "\n";
  return 0;
}

void setup(CLI::App& root, Invocation& invocation) {
  auto* cmd = root.add_subcommand(
      "dialog",
      "Talk to werkbank in text: instructions, questions about the hands and the table, names, "
      "guided building. Reads stdin line by line; a line starting with '{' is a JSON event "
      "(pick, place, put, screw, unscrew, new) applied to the scene");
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

int demo_dialog(DemoContext& context) {
  const auto script = [&context] { return demo_script("dialog.txt", context.out); };
  return pipeline::dialog_demo(context.database, script, context.out);
}

const CommandRegistration registration{50, &setup};
const DemoRegistration demo{50, "Talking to werkbank", &demo_dialog};

}  // namespace
}  // namespace werkbank::app
