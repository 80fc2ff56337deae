// The table-driven utterance set (data/dialog/utterances.json): each case runs on a fresh
// dialog over the same scene, after the turns in `before` (utterances, or '{' event lines),
// and checks the act, the referents, the action (verb, object, target) and, where given, a
// phrase of the reply.
#include <gtest/gtest.h>

#include <iostream>
#include <string>
#include <vector>

#include "werkbank/core/data_files.hpp"
#include "werkbank/dialog/utterance_table.hpp"
#include "werkbank/pipeline/dialog_attachment.hpp"

namespace werkbank::dialog {
namespace {

// The dialog on the Workbench's scene, line by line (the scene's one owner).
using pipeline::Conversation;

// The cases (data/dialog/utterances.json): the table, seen from the person (x to the right,
// y away); the left hand holds a green hexagon bolt; a1 is the stored "propeller" (stored with
// identities, found by structure).
const dialog::UtteranceTable& table() {
  static const dialog::UtteranceTable loaded = [] {
    auto t = dialog::UtteranceTable::load_file(data_file("dialog/utterances.json"));
    if (!t) {
      std::cerr << t.error().message << "\n";  // then HasAtLeast400Utterances fails
      return dialog::UtteranceTable{};
    }
    return std::move(t).value();
  }();
  return loaded;
}

class UtteranceTableCases : public testing::TestWithParam<std::size_t> {};

std::string describe(const std::vector<std::string>& ids) {
  std::string out;
  for (const auto& id : ids) out += (out.empty() ? "" : ",") + id;
  return "[" + out + "]";
}

TEST_P(UtteranceTableCases, ActReferentsAndAction) {
  ASSERT_LT(GetParam(), table().cases.size());
  const UtteranceCase& c = table().cases[GetParam()];
  auto names = table().store();
  ASSERT_TRUE(names) << names.error().message;
  Conversation dialog(table().scene, &names.value());
  for (const auto& line : c.before) {
    if (!line.empty() && line[0] == '{') {
      auto observed = dialog.observe(line);
      ASSERT_TRUE(observed) << line << ": " << observed.error().message;
    } else {
      dialog.respond(line);
    }
  }
  const Reply r = dialog.respond(c.utterance);
  SCOPED_TRACE("utterance: \"" + c.utterance + "\" -> " + to_json(r));
  EXPECT_EQ(to_string(r.act), c.act);
  EXPECT_EQ(describe(r.referents), describe(c.referents));
  if (c.verb.empty()) {
    EXPECT_FALSE(r.action.has_value());
  } else {
    ASSERT_TRUE(r.action.has_value());
    EXPECT_EQ(r.action->verb, c.verb);
    EXPECT_EQ(r.action->object, c.object);
    EXPECT_EQ(r.action->target, c.target);
  }
  if (!c.reply_contains.empty()) {
    EXPECT_NE(r.text.find(c.reply_contains), std::string::npos);
  }
  if (c.act == "clarify") {
    EXPECT_EQ(describe(r.candidates), describe(c.candidates));
  }
}

// As many instances as the file has cases (read at test registration).
INSTANTIATE_TEST_SUITE_P(Cases, UtteranceTableCases,
                         testing::Range<std::size_t>(0, table().cases.size()));

TEST(UtteranceTableSize, HasAtLeast400Utterances) { EXPECT_GE(table().cases.size(), 400u); }

}  // namespace
}  // namespace werkbank::dialog
