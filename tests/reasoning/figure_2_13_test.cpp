// Fig. 2.13 of the thesis (p. 46): the temporal development of a table scene and the
// actions and hand states the symbolic action recognition infers from it.
#include <gtest/gtest.h>

#include "werkbank/reasoning/session.hpp"

namespace werkbank::reasoning {
namespace {

TableObject part(const std::string& colour, const std::string& type, double x, double y) {
  TableObject o;
  o.colour = colour;
  o.type = type;
  o.position = {x, y};
  return o;
}

TableObject recognised_assembly(const std::string& notation, double x, double y) {
  TableObject o;
  o.assembly = notation;
  o.position = {x, y};
  return o;
}

struct Row {
  std::vector<std::string> actions;  // describe()-like "Kind(subject[, object])"
  HandStates hands;
};

std::string short_form(const ActionEvent& e) {
  std::string name(to_string(e.kind));
  std::string s = name + "(" + e.subject + (e.object.empty() ? "" : ", " + e.object) + ")";
  return s;
}

// Runs the scene: 10 images per second, each phase 2 s long.
std::vector<Row> run_figure_2_13(SymbolicSession& session) {
  const auto bolt = part("yellow", "round-bolt", 100, 100);
  const auto bar = part("wood", "bar3", 300, 100);
  const auto assembly1 = recognised_assembly("(red-round-bolt green-cube)", 500, 100);
  const auto assembly2 = recognised_assembly(
      "(yellow-round-bolt wood-bar3 nut:(red-round-bolt green-cube))", 300, 250);
  const std::vector<std::vector<TableObject>> phases{
      {bolt, bar, assembly1},  // initial situation
      {bar, assembly1},        // round bolt disappeared
      {assembly1},             // 3-hole bar disappeared
      {},                      // assembly disappeared
      {assembly2},             // assembly new
  };
  std::vector<Row> rows;
  double t = 0;
  for (size_t phase = 0; phase < phases.size(); ++phase) {
    Row row;
    for (int i = 0; i < 20; ++i, t += 0.1)
      for (const auto& step : session.process(TableFrame{t, phases[phase]}))
        for (const auto& e : step.events)
          if (e.kind != ActionKind::new_part && e.kind != ActionKind::fusion)
            row.actions.push_back(short_form(e));
    row.hands = session.scene().hands;
    if (phase > 0) rows.push_back(row);
  }
  return rows;
}

HandContent content(HandKind kind, std::string id, std::string notation) {
  return {kind, std::move(id), std::move(notation)};
}

TEST(Figure2_13, GivesExactlyItsFourRowsWithTheHandStates) {
  SymbolicSession session;
  auto rows = run_figure_2_13(session);
  ASSERT_EQ(rows.size(), 4u);

  // Row 1: round bolt disappeared -> Pick(round bolt); hand 1: round bolt, hand 2: empty.
  EXPECT_EQ(rows[0].actions, std::vector<std::string>{"pick(yellow-round-bolt#1)"});
  EXPECT_EQ(rows[0].hands[0], content(HandKind::part, "p1", "yellow-round-bolt#1"));
  EXPECT_TRUE(rows[0].hands[1].empty());

  // Row 2: 3-hole bar disappeared -> Pick(3 hole bar); hand 2: 3 hole bar.
  EXPECT_EQ(rows[1].actions, std::vector<std::string>{"pick(wood-bar3#2)"});
  EXPECT_EQ(rows[1].hands[0], content(HandKind::part, "p1", "yellow-round-bolt#1"));
  EXPECT_EQ(rows[1].hands[1], content(HandKind::part, "p2", "wood-bar3#2"));

  // Row 3: assembly disappeared -> Put(round bolt, 3 hole bar), Pick(assembly1);
  // hand 1: round bolt, 3 hole bar; hand 2: assembly1.
  EXPECT_EQ(rows[2].actions, (std::vector<std::string>{"put(yellow-round-bolt#1, wood-bar3#2)",
                                                       "pick((red-round-bolt green-cube))"}));
  EXPECT_EQ(rows[2].hands[0],
            content(HandKind::partial_assembly, "a2", "[yellow-round-bolt#1 wood-bar3#2]"));
  EXPECT_EQ(rows[2].hands[1],
            content(HandKind::complete_assembly, "a1", "(red-round-bolt green-cube)"));

  // Row 4: assembly new -> Screw(round bolt, 3 hole bar, assembly1), Place(assembly2);
  // both hands empty.
  EXPECT_EQ(rows[3].actions,
            (std::vector<std::string>{
                "screw([yellow-round-bolt#1 wood-bar3#2], (red-round-bolt green-cube))",
                "place((yellow-round-bolt#1 wood-bar3#2 nut:(red-round-bolt green-cube)))"}));
  EXPECT_TRUE(rows[3].hands[0].empty());
  EXPECT_TRUE(rows[3].hands[1].empty());

  // The placed assembly2 lies on the table and was handed on for fusion.
  const auto& scene = session.scene();
  ASSERT_EQ(scene.table.size(), 1u);
  EXPECT_EQ(scene.table[0].id, "a2");
  EXPECT_TRUE(scene.table[0].is_assembly);
  ASSERT_EQ(session.detector().fusion_hand_offs().size(), 1u);
  EXPECT_DOUBLE_EQ(session.detector().fusion_hand_offs()[0].matched_fraction, 1.0);
  EXPECT_TRUE(session.detector().fusion_hand_offs()[0].visual.has_value());
}

TEST(Figure2_13, EveryEventSaysWhy) {
  SymbolicSession session;
  run_figure_2_13(session);
  for (const auto& e : session.scene().history) EXPECT_FALSE(e.reason.empty()) << describe(e);
  const auto& history = session.scene().history;
  auto put = std::find_if(history.begin(), history.end(),
                          [](const ActionEvent& e) { return e.kind == ActionKind::put; });
  ASSERT_NE(put, history.end());
  EXPECT_EQ(put->reason.rfind("Put inferred: both hands full and (red-round-bolt green-cube) "
                              "disappeared",
                              0),
            0u)
      << put->reason;
}

}  // namespace
}  // namespace werkbank::reasoning
