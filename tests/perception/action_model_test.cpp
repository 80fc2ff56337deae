// Action models with symbolic context (thesis Eq. 6.2, 6.6, Table 6.1), Algorithm 1, Eq. 6.9,
// and the Condensation engine's select/predict/update with a SymbolicContext.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>

#include "werkbank/core/data_files.hpp"
#include "werkbank/perception/actions/action_model.hpp"
#include "werkbank/perception/actions/action_recogniser.hpp"
#include "werkbank/perception/activities/condensation.hpp"

using namespace werkbank::perception;

namespace {

std::filesystem::path test_data(const std::string& name) {
  return std::filesystem::path(WERKBANK_TEST_DATA_DIR) / name;
}

}  // namespace

TEST(ActionModel, TakeCupIsTable61) {
  auto d = ActionDomain::load(test_data("actions/take_cup.json"));
  ASSERT_TRUE(d) << d.error().message;
  ASSERT_EQ(d->children.size(), 1u);
  const auto& m = d->children[0];
  // Table 6.1: t1, t2 irrelevant; t3-t5 necessary, absolute, cup; t6-t8 optional, absolute, cup.
  const ContextImportance expected[8] = {
      ContextImportance::irrelevant, ContextImportance::irrelevant, ContextImportance::necessary,
      ContextImportance::necessary,  ContextImportance::necessary,  ContextImportance::optional,
      ContextImportance::optional,   ContextImportance::optional};
  for (int t = 0; t < 8; ++t) {
    const ContextStep& c = m.context_at(t, 8);
    EXPECT_EQ(c.importance, expected[t]) << "t" << t + 1;
    if (t >= 2) {
      EXPECT_EQ(c.area.orientation, ContextOrientation::absolute) << "t" << t + 1;
      EXPECT_EQ(c.type.kind, ContextTypeKind::object_type);
      EXPECT_EQ(c.type.type, "cup");
    }
  }
  EXPECT_DOUBLE_EQ(m.context_at(3, 8).area.radius, 40.0);
  EXPECT_DOUBLE_EQ(m.context_at(6, 8).area.radius, 20.0);
  // A model trained to 16 steps keeps the proportions: steps 0-3 irrelevant, 4-9 necessary.
  EXPECT_EQ(m.context_at(3, 16).importance, ContextImportance::irrelevant);
  EXPECT_EQ(m.context_at(4, 16).importance, ContextImportance::necessary);
  EXPECT_EQ(m.context_at(9, 16).importance, ContextImportance::necessary);
  EXPECT_EQ(m.context_at(10, 16).importance, ContextImportance::optional);
  // The defaults of p. 111.
  EXPECT_DOUBLE_EQ(d->factors.necessary, 1.05);
  EXPECT_DOUBLE_EQ(d->factors.optional, 1.00);
  EXPECT_DOUBLE_EQ(d->factors.missing, 0.95);
  EXPECT_DOUBLE_EQ(d->factors.nocontext, 1.00);
}

TEST(ActionModel, ConstructionDomainIsPage110) {
  auto d = ActionDomain::load(werkbank::data_file("domains/construction/actions.json"));
  ASSERT_TRUE(d) << d.error().message;
  EXPECT_EQ(d->samples, 3000);  // p. 111
  ASSERT_EQ(d->children.size(), 6u);
  struct Row {
    const char* trajectory;
    HoldingState precondition;
    ActionEffect effect;
    bool context;
  };
  // M(1)..M(6) of p. 110.
  const Row rows[6] = {{"Hand down", HoldingState::empty, ActionEffect::holding, true},
                       {"Hand up", HoldingState::holding, ActionEffect::none, false},
                       {"Hand down", HoldingState::holding, ActionEffect::empty, false},
                       {"Hand up", HoldingState::empty, ActionEffect::none, false},
                       {"Approach", HoldingState::holding, ActionEffect::unknown, true},
                       {"Move away", HoldingState::unknown, ActionEffect::none, true}};
  for (int i = 0; i < 6; ++i) {
    const auto& m = d->children[i];
    EXPECT_EQ(m.trajectory, rows[i].trajectory) << "M(" << i + 1 << ")";
    EXPECT_EQ(m.precondition, rows[i].precondition) << "M(" << i + 1 << ")";
    EXPECT_EQ(m.effect, rows[i].effect) << "M(" << i + 1 << ")";
    EXPECT_EQ(m.has_context(), rows[i].context) << "M(" << i + 1 << ")";
    // Table 6.1's structure: the first step of every model is irrelevant.
    EXPECT_EQ(m.context_at(0, 20).importance, ContextImportance::irrelevant);
  }
  EXPECT_EQ(d->children[0].context_at(19, 20).type.kind, ContextTypeKind::any_object);
  EXPECT_EQ(d->children[4].context_at(10, 20).type.kind, ContextTypeKind::other_hand);
  ASSERT_EQ(d->parents.size(), 3u);
  EXPECT_EQ(d->parents[0].children, (std::vector<std::string>{"Pick down", "Pick up"}));
  EXPECT_EQ(d->parents[1].action, "place");
  EXPECT_EQ(d->parents[2].action, "connect");
}

TEST(ActionModel, BadFilesNameTheField) {
  auto r = ActionDomain::parse(
      R"({"name":"x","trajectories":"t.json","children":[{"name":"a","trajectory":"t",
          "context":[{"until":1,"importance":"sometimes"}]}],"parents":[]})",
      "x.json", ".");
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("x.json: children[0].context[0].importance must be one of "
                                   "irrelevant, necessary, optional, got 'sometimes'"),
            std::string::npos)
      << r.error().message;
  auto radius = ActionDomain::parse(
      R"({"name":"x","trajectories":"t.json","children":[{"name":"a","trajectory":"t",
          "context":[{"until":1,"importance":"necessary","type":"X"}]}],"parents":[]})",
      "x.json", ".");
  ASSERT_FALSE(radius);
  EXPECT_NE(radius.error().message.find("radius must be > 0"), std::string::npos);
  auto factor = ActionDomain::parse(
      R"({"name":"x","trajectories":"t.json","factors":{"missing":0},
          "children":[{"name":"a","trajectory":"t"}],"parents":[]})",
      "x.json", ".");
  ASSERT_FALSE(factor);
  EXPECT_NE(factor.error().message.find("factors.missing must be > 0"), std::string::npos);
  auto parent = ActionDomain::parse(
      R"({"name":"x","trajectories":"t.json","children":[{"name":"a","trajectory":"t"}],
          "parents":[{"name":"P","children":["b"]}]})",
      "x.json", ".");
  ASSERT_FALSE(parent);
  EXPECT_NE(parent.error().message.find("parents[0].children names 'b'"), std::string::npos);
}

TEST(ContextArea, AbsoluteAndRelativeSegments) {
  // Absolute: a quarter circle below-right of the hand (0°..90°, +y is towards the table).
  ContextArea a{ContextOrientation::absolute, 0, 90, 10};
  EXPECT_TRUE(a.contains({0, 0}, 0, {5, 5}));
  EXPECT_TRUE(a.contains({0, 0}, 0, {9, 0}));
  EXPECT_FALSE(a.contains({0, 0}, 0, {-5, 5}));  // 135°
  EXPECT_FALSE(a.contains({0, 0}, 0, {8, 8}));   // 11.3 px > r
  EXPECT_FALSE(a.contains({0, 0}, 0, {5, -5}));  // -45°
  // Relative: ±30° around the hand's direction; the hand moves down (90°).
  ContextArea r{ContextOrientation::relative, -30, 30, 20};
  EXPECT_TRUE(r.contains({0, 0}, 90, {0, 15}));
  EXPECT_TRUE(r.contains({0, 0}, 90, {5, 15}));    // 71.6°: 18.4° off the direction
  EXPECT_FALSE(r.contains({0, 0}, 90, {15, 5}));   // 18.4°: 71.6° off
  EXPECT_FALSE(r.contains({0, 0}, 0, {0, 15}));    // moving right: the object is at +90°
  EXPECT_TRUE(r.contains({0, 0}, 180, {-15, 1}));  // wraps around ±180°
  // Behind the hand (145°..215°) while it moves left: the other hand is to its right.
  ContextArea behind{ContextOrientation::relative, 145, 215, 90};
  EXPECT_TRUE(behind.contains({50, 60}, 180, {120, 62}));
  EXPECT_FALSE(behind.contains({50, 60}, 0, {120, 62}));
}

TEST(Algorithm1, BindingAndEachFactor) {
  const ContextFactors f;  // 1.05 / 1.00 / 0.95, F_nocontext 1.00
  std::mt19937_64 rng(3);
  const std::vector<int> area = {5, 7, 9};
  // Lines 1-3: irrelevant: F_nocontext, Ψ unchanged (an unbound sample stays unbound).
  int id = 0;
  EXPECT_DOUBLE_EQ(context_factor(ContextImportance::irrelevant, area, id, f, rng), 1.00);
  EXPECT_EQ(id, 0);
  // Lines 6-10, 13-15: first context step binds one object of the area, then F_necessary.
  EXPECT_DOUBLE_EQ(context_factor(ContextImportance::necessary, area, id, f, rng), 1.05);
  EXPECT_TRUE(id == 5 || id == 7 || id == 9);
  const int bound = id;
  // Lines 10-11: a bound sample keeps its object.
  EXPECT_DOUBLE_EQ(context_factor(ContextImportance::necessary, area, id, f, rng), 1.05);
  EXPECT_EQ(id, bound);
  // Lines 16-17: optional context, object present.
  EXPECT_DOUBLE_EQ(context_factor(ContextImportance::optional, area, id, f, rng), 1.00);
  // Lines 19-20: the bound object is missing from the area (another object is there).
  const std::vector<int> others = {bound == 5 ? 7 : 5};
  EXPECT_DOUBLE_EQ(context_factor(ContextImportance::necessary, others, id, f, rng), 0.95);
  EXPECT_DOUBLE_EQ(context_factor(ContextImportance::optional, others, id, f, rng), 0.95);
  EXPECT_EQ(id, bound);
  // No object of the right type in the area: nothing to bind, F_missing.
  int unbound = 0;
  EXPECT_DOUBLE_EQ(context_factor(ContextImportance::necessary, {}, unbound, f, rng), 0.95);
  EXPECT_EQ(unbound, 0);
  // Irrelevant keeps a binding.
  EXPECT_DOUBLE_EQ(context_factor(ContextImportance::irrelevant, {}, id, f, rng), 1.00);
  EXPECT_EQ(id, bound);
  // Other factors are taken as given.
  const ContextFactors strong{2.0, 1.0, 0.5, 1.0};
  EXPECT_DOUBLE_EQ(context_factor(ContextImportance::necessary, area, id, strong, rng), 2.0);
  EXPECT_DOUBLE_EQ(context_factor(ContextImportance::necessary, {}, id, strong, rng), 0.5);
}

TEST(Algorithm1, BindingIsUniformOverTheArea) {
  const ContextFactors f;
  std::mt19937_64 rng(11);
  const std::vector<int> area = {2, 3, 4, 5};
  std::map<int, int> counts;
  for (int i = 0; i < 4000; ++i) {
    int id = 0;
    context_factor(ContextImportance::necessary, area, id, f, rng);
    ++counts[id];
  }
  ASSERT_EQ(counts.size(), 4u);
  for (const auto& [id, n] : counts) EXPECT_NEAR(n, 1000, 100) << id;
}

TEST(Eq69, ObjectProbabilitiesOfAHandMadeSampleSet) {
  // Child 0 has φ_max = 10, so only φ > 9 counts; child 1 is another model.
  auto sample = [](int child, double phi, int object) {
    Sample s;
    s.child = child;
    s.phi = phi;
    s.psi.object = object;
    return s;
  };
  const std::vector<Sample> samples = {
      sample(0, 9.5, 3),   // counts for o3
      sample(0, 9.9, 3),   // counts for o3
      sample(0, 9.2, 4),   // counts for o4
      sample(0, 8.9, 4),   // φ too small
      sample(1, 9.8, 4),   // another child model
      sample(0, 10.0, 0),  // unbound
      sample(0, 9.6, 5),   // counts for o5
  };
  const std::vector<double> weights = {0.20, 0.15, 0.10, 0.30, 0.05, 0.12, 0.08};
  const auto p = object_probabilities(samples, weights, 0, 10.0);
  ASSERT_EQ(p.size(), 3u);
  EXPECT_EQ(p[0].object, 3);
  EXPECT_DOUBLE_EQ(p[0].probability, 0.35);
  EXPECT_EQ(p[1].object, 4);
  EXPECT_DOUBLE_EQ(p[1].probability, 0.10);
  EXPECT_EQ(p[2].object, 5);
  EXPECT_DOUBLE_EQ(p[2].probability, 0.08);
  // Child 1: only o4.
  const auto q = object_probabilities(samples, weights, 1, 10.0);
  ASSERT_EQ(q.size(), 1u);
  EXPECT_DOUBLE_EQ(q[0].probability, 0.05);
}

namespace {

// Two children: "a" (precondition: only when `allowed_a`), "b"; a finished "a" sets HC 1.
class StubContext : public SymbolicContext {
 public:
  bool allowed_a = false;
  int transitions = 0;
  double factor_a = 1.0;
  bool may_start(int child) const override { return child == 1 || allowed_a; }
  void initialise(Sample& s) const override {
    s.psi.contents = 7;
    s.psi.object = 0;
  }
  bool transition(Sample& s, int finished) const override {
    s.psi.contents = finished == 0 ? 1 : 2;
    return true;
  }
  double factor(Sample& s) override { return s.child == 0 ? factor_a : 1.0; }
};

GestureModelSet two_children() {
  GestureModelSet m;
  m.name = "stub";
  m.features = {"v"};
  m.parameters.samples = 400;
  m.parameters.window = 3;
  m.children.push_back({"a", {{0}, {0}, {0}, {0}}, {1.0}, 1});
  m.children.push_back({"b", {{0}, {0}, {0}, {0}}, {1.0}, 1});
  m.parents.push_back({"A", {0}, {{0}}});
  m.parents.push_back({"B", {1}, {{0}}});
  return m;
}

}  // namespace

TEST(CondensationWithContext, PreconditionDecidesWhereSamplesStart) {
  CondensationRecogniser filter(two_children());
  StubContext context;
  filter.set_context(&context);
  const double z[1] = {0.0};
  for (int f = 0; f < 5; ++f) filter.step(z, f / 25.0);
  // Select (p. 99): with the precondition of "a" false no sample is ever in "a".
  for (const auto& s : filter.samples()) EXPECT_EQ(s.child, 1);
  for (const auto& s : filter.samples()) EXPECT_EQ(s.psi.contents, 7);  // initialise()
  context.allowed_a = true;
  for (int f = 5; f < 8; ++f) filter.step(z, f / 25.0);
  const auto in_a = std::count_if(filter.samples().begin(), filter.samples().end(),
                                  [](const Sample& s) { return s.child == 0; });
  EXPECT_GT(in_a, 0);
}

TEST(CondensationWithContext, ContextFactorMultipliesTheWeights) {
  // Identical trajectories: without context the two models share the weight; p_symb = 2 for
  // "a" doubles its samples' weights (Eq. 6.4), so its share is 2/3 of the equal split.
  auto models = two_children();
  CondensationRecogniser plain(models), with(models);
  StubContext context;
  context.allowed_a = true;
  context.factor_a = 2.0;
  with.set_context(&context);
  const double z[1] = {0.0};
  plain.step(z, 0.0);
  with.step(z, 0.0);
  auto share_a = [](const CondensationRecogniser& r) {
    double a = 0;
    for (size_t i = 0; i < r.samples().size(); ++i)
      if (r.samples()[i].child == 0) a += r.weights()[i];
    return a;
  };
  auto count_a = [](const CondensationRecogniser& r) {
    return static_cast<double>(std::count_if(r.samples().begin(), r.samples().end(),
                                             [](const Sample& s) { return s.child == 0; }));
  };
  const double n = 400, na = count_a(with);
  EXPECT_NEAR(share_a(plain), count_a(plain) / n, 1e-9);
  // Σ_a π = 2 na / (2 na + (n - na)).
  EXPECT_NEAR(share_a(with), 2 * na / (2 * na + (n - na)), 1e-9);
}

// Issue 27: an assembly of the objects stream is an object of kind assembly: an "X" context
// takes it, and a pick of it tells the two-hand model its notation.
TEST(ActionModel, APickedAssemblyIsLabelledByItsNotation) {
  ContextType any;
  EXPECT_TRUE(any.matches_object("assembly"));
  const ContextType assembly{ContextTypeKind::object_type, "assembly"};
  EXPECT_TRUE(assembly.matches_object("assembly"));
  EXPECT_FALSE(assembly.matches_object("cube"));
  RecognisedAction pick;
  pick.action = "pick";
  pick.object = "o6";
  pick.type = "assembly";
  SceneObject placed;
  placed.id = "o6";
  placed.type = "assembly";
  placed.assembly = "(blue-round-bolt green-cube)";
  SceneObject cube{"o3", "cube", "red", {1, 2}};
  const std::vector<SceneObject> seen{cube, placed};
  const auto h = to_hand_action(pick, seen);
  ASSERT_TRUE(h);
  EXPECT_EQ(h->label, "(blue-round-bolt green-cube)");
  pick.object = "o3";
  pick.type = "cube";
  EXPECT_EQ(to_hand_action(pick, seen)->label, "red-cube");
}
