#pragma once
// The demo section "Talking to werkbank": a short conversation over a small session
// (data/dialog/demo_scene.json) with the demo's database, plan verification against the
// assembly just named (as `werkbank plan verify` gives it), and a guided rebuild from its
// structure, played from the lines of the script data/demo/dialog.txt.

#include <filesystem>
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

namespace werkbank::pipeline {

// Plays the lines `script` reads after the introduction (without blank ones and comments;
// "== " headings, "verify PLAN against NAME", '{' event lines, utterances) on `out`; the exit
// code: 1 when the database or scene cannot be opened, an event is refused (a demo script
// must never have one) or the script is empty.
int dialog_demo(const std::filesystem::path& database,
                const std::function<std::vector<std::string>()>& script, std::ostream& out);

}  // namespace werkbank::pipeline
