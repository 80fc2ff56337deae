// Unified context areas (thesis 6.7, perception/unified_areas.hpp) and a third, made-up domain
// loaded from tests/data/domains/kitchen/ (one engine, any domain as data).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>

#include "werkbank/perception/actions/action_recogniser.hpp"
#include "werkbank/perception/actions/unified_areas.hpp"

using namespace werkbank::perception;

namespace {

std::string kitchen() {
  return (std::filesystem::path(WERKBANK_TEST_DATA_DIR) / "domains" / "kitchen").string();
}

SceneObject object(const char* id, const char* type, double x, double y) {
  SceneObject o;
  o.id = id;
  o.type = type;
  o.position = {x, y};
  return o;
}

// The kitchen's right hand: 12 still frames at (40, 40), a reach of 15 frames at (3, 2) px per
// frame to the kettle, a lift (0, -3), a pause, a set down (0, 3), a withdrawal (-3, -2).
struct Kitchen {
  std::vector<std::array<double, 2>> hand;
  std::vector<std::vector<SceneObject>> objects;
};
Kitchen kitchen_sequence() {
  Kitchen k;
  std::mt19937_64 rng(3);
  std::normal_distribution<double> jitter(0, 0.3);
  std::array<double, 2> at{40, 40};
  auto go = [&](int n, double vx, double vy) {
    for (int i = 0; i < n; ++i) {
      at = {at[0] + vx, at[1] + vy};
      k.hand.push_back({at[0] + jitter(rng), at[1] + jitter(rng)});
    }
  };
  go(12, 0, 0);
  go(15, 3, 2);  // ends at (85, 70): the kettle
  go(15, 0, -3);
  go(8, 0, 0);
  go(15, 0, 3);
  go(15, -3, -2);
  go(12, 0, 0);
  for (size_t f = 0; f < k.hand.size(); ++f) {
    std::vector<SceneObject> o{object("m1", "mug", 150, 30)};
    if (f < 28 || f > 80) o.push_back(object("k1", "kettle", 85, 71));  // held: hidden
    k.objects.push_back(std::move(o));
  }
  return k;
}

}  // namespace

TEST(UnifiedAreas, PieceGeometry) {
  AreaPiece p;
  p.centre = {50, 50};
  p.alpha = 0;
  p.beta = 90;
  p.radius = 20;
  EXPECT_TRUE(p.contains({60, 60}));
  EXPECT_FALSE(p.contains({40, 60}));  // 135°
  EXPECT_FALSE(p.contains({66, 66}));  // 22.6 px
  const auto poly = p.polygon(6);
  ASSERT_EQ(poly.size(), 8u);  // the centre and 7 arc points
  EXPECT_DOUBLE_EQ(poly[1][0], 70.0);
  EXPECT_NEAR(poly.back()[1], 70.0, 1e-9);
  UnifiedArea a;
  a.pieces = {p};
  a.pieces[0].weight = 0.25;
  const auto mask = rasterise(a, 100, 100);
  EXPECT_FLOAT_EQ(mask[60 * 100 + 60], 0.25f);
  EXPECT_FLOAT_EQ(mask[60 * 100 + 40], 0.0f);
  // A quarter of a circle of r = 20: about 314 of 10 000 pixels.
  EXPECT_NEAR(image_share(std::span<const UnifiedArea>(&a, 1), 100, 100), 0.0314, 0.002);
}

TEST(UnifiedAreas, ContradictionsGoToTheTypeTheAreasWeighMost) {
  AreaPiece cup;
  cup.centre = {50, 50};
  cup.radius = 30;
  cup.weight = 0.6;
  cup.type = "cup";
  AreaPiece keyboard = cup;
  keyboard.type = "keyboard";
  keyboard.weight = 0.2;
  UnifiedAreas areas;
  areas.objects = {{"cup", {"cup"}, {cup}, 0.6}, {"keyboard", {"keyboard"}, {keyboard}, 0.2}};
  const std::vector<AreaClassifier> classifiers{{"devices", {"keyboard", "mouse"}},
                                                {"desk", {"cup", "book"}}};
  auto r = resolve_detections({{"devices", "keyboard", {55, 52}, ""},
                               {"desk", "cup", {57, 50}, ""},
                               {"desk", "book", {10, 10}, ""}},
                              areas, classifiers);
  ASSERT_EQ(r.size(), 3u);
  EXPECT_EQ(r[0].dropped, "contradicts desk's cup, which the unified areas weigh more here");
  EXPECT_EQ(r[1].dropped, "");
  EXPECT_EQ(r[2].dropped, "");  // elsewhere: no contradiction
  // Equal weights: the classifier listed first.
  areas.objects[1].pieces[0].weight = 0.6;
  r = resolve_detections({{"desk", "cup", {57, 50}, ""}, {"devices", "keyboard", {55, 52}, ""}},
                         areas, classifiers);
  EXPECT_EQ(r[0].dropped,
            "contradicts devices's keyboard, whose classifier the domain lists first");
  EXPECT_EQ(r[1].dropped, "");
}

TEST(ThirdDomain, KitchenFromTestDataIsRecognisedByTheSameEngine) {
  auto domain = load_action_domain(kitchen());
  ASSERT_TRUE(domain) << domain.error().message;
  auto models = GestureModelSet::load_file(domain->trajectories_file);
  ASSERT_TRUE(models) << models.error().message;
  auto created = ActionRecogniser::create(*domain, *models);
  ASSERT_TRUE(created) << created.error().message;
  ActionRecogniser& r = created.value();
  const auto k = kitchen_sequence();
  std::vector<RecognisedAction> events;
  bool equal_masks = true;
  double most = 0;
  for (size_t f = 0; f < k.hand.size(); ++f) {
    for (auto& e : r.step(k.hand[f], k.hand[f], k.objects[f], f / 25.0))
      events.push_back(std::move(e));
    // The unified area of the kettle: the same mask as every sample's area painted one by one.
    const std::vector<const HandActionRecogniser*> hands{&r.hand(Hand::right)};
    const auto areas = unify_context_areas(hands, domain->classifiers, 0.0);
    for (const auto& a : areas.objects) {
      const auto fast = rasterise(a, 192, 144);
      const auto naive = naive_unified_mask(r.hand(Hand::right), a.name, 192, 144, 0.0);
      for (size_t i = 0; i < fast.size(); ++i)
        if (std::abs(fast[i] - naive[i]) > 1e-4f) equal_masks = false;
      if (a.name == "kettle") most = std::max(most, a.weight);
    }
    ASSERT_EQ(areas.classifiers.size(), 1u);
    EXPECT_EQ(areas.classifiers[0].name, "kitchenware");
  }
  EXPECT_TRUE(equal_masks);
  EXPECT_GT(most, 0.3);  // during the reach most of the weight expects the kettle
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].name, "take kettle");
  EXPECT_EQ(events[0].action, "pick");
  EXPECT_EQ(events[0].object, "k1");
  EXPECT_EQ(events[0].type, "kettle");
  EXPECT_EQ(events[1].name, "put kettle down");
  EXPECT_EQ(events[1].object, "k1");
  EXPECT_EQ(r.contents(Hand::right).state, HoldingState::empty);
}
