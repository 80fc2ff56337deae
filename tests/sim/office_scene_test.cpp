// The generated office of thesis Ch. 6.6 (sim/office_scene.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "werkbank/sim/office_scene.hpp"

using namespace werkbank::sim;

TEST(OfficeScene, EveryActionTenTimesWithItsChildrenAndObject) {
  const auto office = generate_office_sequence(SimPerson::random(101, 2), 200);
  const auto& m = office.motion;
  ASSERT_EQ(m.activities.size(), 70u);  // 7 actions x 10
  ASSERT_EQ(office.scene.truth.size(), 70u);
  std::map<std::string, int> count;
  std::map<std::string, std::string> object_of;  // the id of each type
  for (const auto& p : office.scene.parts) object_of[p.type] = p.id;
  ASSERT_EQ(object_of.size(), 5u);  // cup, phone, keyboard, mouse, book (Eq. 6.20)
  for (size_t a = 0; a < m.activities.size(); ++a) {
    const auto& act = m.activities[a];
    ++count[act.parent];
    const auto children = office_children(act.parent);
    ASSERT_EQ(act.segments.size(), children.size()) << act.parent;
    for (size_t k = 0; k < children.size(); ++k)
      EXPECT_EQ(m.segments[static_cast<size_t>(act.segments[k])].child, children[k]);
    const auto& t = office.scene.truth[a];
    EXPECT_EQ(t.hand, werkbank::reasoning::Hand::right);
    const char* type =
        act.parent.find("phone") != std::string::npos                                  ? "phone"
        : act.parent.find("keyboard") != std::string::npos                             ? "keyboard"
        : act.parent.find("book") != std::string::npos || act.parent == "stop reading" ? "book"
                                                                                       : "cup";
    EXPECT_EQ(t.type, type) << act.parent;
    EXPECT_EQ(t.object, object_of[type]) << act.parent;
  }
  for (const char* a : {"take cup", "stop drinking", "pick up phone", "hang up phone", "pick book",
                        "stop reading", "type on keyboard"})
    EXPECT_EQ(count[a], 10) << a;
  EXPECT_EQ(m.right.size(), office.scene.frames.size());
}

TEST(OfficeScene, TheHandReachesTheObjectOfEachPick) {
  OfficeOptions o;
  o.repetitions = 2;
  const auto office = generate_office_sequence(SimPerson::random(3, 1), 5, o);
  const auto& m = office.motion;
  std::map<std::string, std::array<double, 2>> at;
  at["phone"] = office.desk.phone;
  at["cup"] = office.desk.cup;
  at["book"] = office.desk.book;
  at["keyboard"] = office.desk.keyboard;
  for (size_t a = 0; a < m.activities.size(); ++a) {
    const auto& t = office.scene.truth[a];
    if (t.action != "pick" && t.action != "touch") continue;
    const auto& reach = m.segments[static_cast<size_t>(m.activities[a].segments.front())];
    const auto hand = m.right[static_cast<size_t>(reach.end - 1)];
    // Jitter (< 1 px), the keyboard's key offset (4 px): the hand is at its object.
    EXPECT_LT(std::hypot(hand[0] - at[t.type][0], hand[1] - at[t.type][1]), 9.0) << t.type;
  }
  // The noise: about 10 % of the lying objects missed per frame.
  size_t reported = 0;
  for (const auto& f : office.scene.frames) reported += f.size();
  const double per_frame = static_cast<double>(reported) / office.scene.frames.size();
  EXPECT_GT(per_frame, 4.0);
  EXPECT_LT(per_frame, 4.8);
}
