// The office domain of thesis Ch. 6.6 (data/domains/office/actions.json): the 14 child models
// M(1)..M(14) of p. 114 with their preconditions, context types and effects on the global
// hand state (Eq. 6.21), the 7 parents with their branching transitions, the right hand only.
#include <gtest/gtest.h>

#include "werkbank/core/data_files.hpp"
#include "werkbank/perception/actions/action_model.hpp"
#include "werkbank/perception/actions/action_recogniser.hpp"
#include "werkbank/perception/actions/unified_areas.hpp"

using namespace werkbank::perception;

namespace {

ActionDomain office() {
  auto d = load_action_domain("office");
  EXPECT_TRUE(d) << d.error().message;
  return d ? std::move(d).value() : ActionDomain{};
}

// Trajectory models of 10 flat steps for every office child: enough to build the recognisers
// (the test checks the symbolic side, not the trajectories).
GestureModelSet flat_trajectories(const ActionDomain& d) {
  auto spec = GestureModelSet::load_file(d.trajectories_file);
  EXPECT_TRUE(spec) << spec.error().message;
  GestureModelSet set = std::move(spec).value();
  for (auto& c : set.children) {
    c.mean.assign(10, std::vector<double>(2, 0.0));
    c.sigma = {1.0, 1.0};
    c.examples = 1;
  }
  return set;
}

struct ChildRow {
  const char* name;
  HoldingState precondition;
  const char* holds;  // the type the hand must hold ("" none)
  ActionEffect effect;
  const char* context;  // the expected object type ("" none)
};

// p. 114, M(1)..M(14).
const ChildRow kRows[14] = {
    {"reach left", HoldingState::empty, "", ActionEffect::holding, "phone"},
    {"lift left", HoldingState::holding, "phone", ActionEffect::none, ""},
    {"place down left", HoldingState::holding, "phone", ActionEffect::empty, ""},
    {"back from left", HoldingState::empty, "", ActionEffect::none, ""},
    {"reach middle", HoldingState::empty, "", ActionEffect::holding, "cup"},
    {"lift middle", HoldingState::holding, "cup", ActionEffect::none, ""},
    {"place down middle", HoldingState::holding, "cup", ActionEffect::empty, ""},
    {"back from middle", HoldingState::empty, "", ActionEffect::none, ""},
    {"reach right", HoldingState::empty, "", ActionEffect::holding, "book"},
    {"pick right", HoldingState::holding, "book", ActionEffect::none, ""},
    {"place right", HoldingState::holding, "book", ActionEffect::empty, ""},
    {"back from right", HoldingState::empty, "", ActionEffect::none, ""},
    {"reach front", HoldingState::empty, "", ActionEffect::none, "keyboard"},
    {"back from front", HoldingState::empty, "", ActionEffect::none, "keyboard"},
};

}  // namespace

TEST(OfficeDomain, ChildModelsArePage114) {
  const ActionDomain d = office();
  ASSERT_EQ(d.children.size(), 14u);
  EXPECT_EQ(d.samples, 3000);  // p. 129
  EXPECT_FALSE(d.hands[0]);    // the right hand only (p. 113)
  EXPECT_TRUE(d.hands[1]);
  EXPECT_EQ(d.generator, "office");
  for (int i = 0; i < 14; ++i) {
    const auto& m = d.children[static_cast<size_t>(i)];
    const auto& r = kRows[i];
    EXPECT_EQ(m.name, r.name) << "M(" << i + 1 << ")";
    EXPECT_EQ(m.precondition, r.precondition) << r.name;
    EXPECT_EQ(m.holds, r.holds) << r.name;
    EXPECT_EQ(m.effect, r.effect) << r.name;
    EXPECT_EQ(m.context_object_type(), r.context) << r.name;
    EXPECT_EQ(m.context_at(0, 20).importance, ContextImportance::irrelevant) << r.name;
  }
}

TEST(OfficeDomain, ParentsBranchAsPage114) {
  const ActionDomain d = office();
  ASSERT_EQ(d.parents.size(), 7u);
  const auto& phone = d.parents[0];
  EXPECT_EQ(phone.name, "pick up phone");
  EXPECT_EQ(phone.children, (std::vector<std::string>{"reach left", "lift left", "lift middle"}));
  // a_12 = 0.5 (printed), a_13 = 0.5 (lost, chosen); the two lifts end the parent.
  ASSERT_EQ(phone.transitions.size(), 3u);
  EXPECT_DOUBLE_EQ(phone.transitions[0][1], 0.5);
  EXPECT_DOUBLE_EQ(phone.transitions[0][2], 0.5);
  EXPECT_DOUBLE_EQ(phone.transitions[1][0] + phone.transitions[1][1] + phone.transitions[1][2], 0);
  EXPECT_EQ(d.parents[2].children,
            (std::vector<std::string>{"reach middle", "lift middle", "lift left"}));
  EXPECT_EQ(d.parents[4].name, "pick book");
  EXPECT_DOUBLE_EQ(d.parents[4].transitions[0][1], 1.0);
  const char* actions[7] = {"pick", "place", "pick", "place", "pick", "place", "touch"};
  for (int v = 0; v < 7; ++v) EXPECT_EQ(d.parents[static_cast<size_t>(v)].action, actions[v]);
  // The engine's parents take these a_ij.
  auto set = hand_model_set(d, flat_trajectories(d), "R");
  ASSERT_TRUE(set) << set.error().message;
  EXPECT_DOUBLE_EQ(set->parents[0].transitions[0][2], 0.5);
  EXPECT_EQ(set->parents[3].children, (std::vector<int>{6, 7, 3}));
}

// Each child model's precondition against the global hand state (the select step) and its
// effect on a sample's hand state at the child's end (Eq. 6.16/6.21).
TEST(OfficeDomain, EachChildsPreconditionAndEffect) {
  const ActionDomain d = office();
  auto models = hand_model_set(d, flat_trajectories(d), "R");
  ASSERT_TRUE(models) << models.error().message;
  HandActionRecogniser hand(d, std::move(models).value(), Hand::right);
  const HandContents empty{};
  const HandContents phone{HoldingState::holding, "o2", "phone"};
  const HandContents cup{HoldingState::holding, "o1", "cup"};
  const HandContents book{HoldingState::holding, "o5", "book"};
  for (int i = 0; i < 14; ++i) {
    const auto& r = kRows[i];
    for (const HandContents* ghs : {&empty, &phone, &cup, &book}) {
      hand.set_contents(*ghs);
      const bool expected = r.precondition == HoldingState::empty
                                ? ghs->state == HoldingState::empty
                                : ghs->type == r.holds;
      EXPECT_EQ(hand.may_start(i), expected)
          << r.name << " with GHS = " << (ghs->type.empty() ? "empty" : ghs->type);
    }
  }
  // Effects: a sample bound to the phone (id 7) that ends "reach left" holds the phone, and
  // lift left (in pick up phone) or lift middle (its branch) may follow; one that ends
  // "place down left" is empty; "reach front" leaves the hand empty.
  const auto& set = hand.filter().models();
  Sample s;
  s.parent = 0;
  s.stage = 1;
  s.child = set.parents[0].children[1];  // lift left
  s.psi = {7, static_cast<int>(HoldingState::empty), 0};
  EXPECT_TRUE(hand.transition(s, 0));
  EXPECT_EQ(s.psi.contents, static_cast<int>(HoldingState::holding));
  EXPECT_EQ(s.psi.held, 7);
  s.child = set.parents[0].children[2];  // lift middle: the branch, hand state only
  s.psi = {7, static_cast<int>(HoldingState::empty), 0};
  EXPECT_TRUE(hand.transition(s, 0));
  // place down left -> back from left: empty.
  s.child = 3;
  s.psi = {7, static_cast<int>(HoldingState::holding), 7};
  EXPECT_TRUE(hand.transition(s, 2));
  EXPECT_EQ(s.psi.contents, static_cast<int>(HoldingState::empty));
  EXPECT_EQ(s.psi.held, 0);
  // place down left -> lift left would need a held phone: refused.
  s.child = 1;
  s.psi = {7, static_cast<int>(HoldingState::holding), 7};
  EXPECT_FALSE(hand.transition(s, 2));
  // reach front -> back from front: no effect, still empty.
  s.child = 13;
  s.psi = {3, static_cast<int>(HoldingState::empty), 0};
  EXPECT_TRUE(hand.transition(s, 12));
  EXPECT_EQ(s.psi.contents, static_cast<int>(HoldingState::empty));
}

TEST(OfficeDomain, TheRightHandOnly) {
  const ActionDomain d = office();
  auto created = ActionRecogniser::create(d, flat_trajectories(d));
  ASSERT_TRUE(created) << created.error().message;
  auto r = &created.value();
  EXPECT_FALSE(r->has_hand(Hand::left));
  EXPECT_TRUE(r->has_hand(Hand::right));
  std::vector<SceneObject> none;
  for (int f = 0; f < 5; ++f) r->step({10, 10}, {100, 100}, none, f / 25.0);
  EXPECT_EQ(r->contents(Hand::left).state, HoldingState::empty);
  EXPECT_TRUE(r->last_recognitions(Hand::left).empty());
}

TEST(OfficeDomain, BadTransitionsNameTheField) {
  auto r = ActionDomain::parse(
      R"({"name":"x","trajectories":"t.json","children":[{"name":"a","trajectory":"t"},
          {"name":"b","trajectory":"t"}],
          "parents":[{"name":"P","children":["a","b"],
                      "transitions":[{"from":"a","to":"c","p":0.5}]}]})",
      "x.json", ".");
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find(
                "x.json: parents[0].transitions[0]: from and to must name children of this parent"),
            std::string::npos)
      << r.error().message;
  auto holds = ActionDomain::parse(
      R"({"name":"x","trajectories":"t.json","children":[{"name":"a","trajectory":"t",
          "holds":"cup"}],"parents":[]})",
      "x.json", ".");
  ASSERT_FALSE(holds);
  EXPECT_NE(holds.error().message.find("children[0].holds needs precondition holding"),
            std::string::npos)
      << holds.error().message;
  auto hands = ActionDomain::parse(
      R"({"name":"x","trajectories":"t.json","hands":["middle"],
          "children":[{"name":"a","trajectory":"t"}],"parents":[]})",
      "x.json", ".");
  ASSERT_FALSE(hands);
  EXPECT_NE(hands.error().message.find("hands must list"), std::string::npos);
}

// "relative_areas_at_rest": false (the office): a resting hand has no direction of motion, so
// its relative context areas (reach middle's necessary segment: ±40° around the direction)
// hold no object and open no unified area; the absolute ones still do. Found on validation
// persons 201-206, where the direction kept from the last motion (or turned by the jitter of a
// resting hand) let reach samples bind an object lying elsewhere (docs/results.md, office).
TEST(OfficeDomain, ARestingHandsRelativeAreasHoldNoObject) {
  ActionDomain d = office();
  EXPECT_FALSE(d.relative_areas_at_rest);
  const int middle = d.child_index("reach middle");
  ASSERT_GE(middle, 0);
  const auto& segment = d.children[static_cast<size_t>(middle)].context[1];
  ASSERT_EQ(segment.area.orientation, ContextOrientation::relative);
  SceneObject cup;
  cup.id = "o1";
  cup.type = "cup";
  cup.position = {96, 70};  // 30 px up from the hand
  const std::vector<SceneObject> scene{cup};
  for (bool at_rest : {false, true}) {
    d.relative_areas_at_rest = at_rest;
    HandActionRecogniser hand(d, hand_model_set(d, flat_trajectories(d), "R").value(), Hand::right);
    // Moving up (towards the cup) for 4 frames: the direction is -90°, the cup in the area.
    for (int f = 0; f < 4; ++f) hand.step({96, 110.0 - 3 * f}, {0, 0}, scene, f / 25.0);
    EXPECT_TRUE(hand.relative_areas_open());
    // Then resting: the direction is kept, but only where the domain says so.
    for (int f = 4; f < 10; ++f) hand.step({96, 101}, {0, 0}, scene, f / 25.0);
    EXPECT_EQ(hand.relative_areas_open(), at_rest);
    EXPECT_DOUBLE_EQ(hand.direction(), -90.0);
    // The unified areas follow: reach middle's relative piece only while it is open.
    const std::vector<const HandActionRecogniser*> hands{&hand};
    int relative_pieces = 0;
    for (const auto& a : unify_context_areas(hands, d.classifiers, 0.0).objects)
      for (const auto& p : a.pieces)
        if (p.child == middle && p.segment == 1) ++relative_pieces;
    EXPECT_EQ(relative_pieces, at_rest ? 1 : 0) << at_rest;
  }
  auto bad = ActionDomain::parse(
      R"({"name":"x","trajectories":"t.json","relative_areas_at_rest":"no",
          "children":[{"name":"a","trajectory":"t"}],"parents":[]})",
      "x.json", ".");
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().message.find("x.json: relative_areas_at_rest must be true or false"),
            std::string::npos)
      << bad.error().message;
}
