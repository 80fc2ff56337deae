// Liaison lines: parsing errors (file, line, reason), the canonical form, the store.
#include "werkbank/assembly/liaison.hpp"

#include <gtest/gtest.h>

#include "werkbank/assembly/notation.hpp"
#include "werkbank/assembly/store.hpp"

namespace werkbank::assembly {
namespace {

struct LiaisonError {
  const char* text;
  const char* message;
};
class LiaisonErrors : public testing::TestWithParam<LiaisonError> {};

TEST_P(LiaisonErrors, NameLineAndReason) {
  auto g = LiaisonGraph::parse(GetParam().text, "visual.txt");
  ASSERT_FALSE(g.ok()) << GetParam().text;
  EXPECT_EQ(g.error().message, GetParam().message);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, LiaisonErrors,
    testing::Values(
        LiaisonError{"# nothing\n",
                     "visual.txt: no liaison lines (write one line per bolt: bolt - part - … - "
                     "nut)"},
        LiaisonError{"bolt - bar3 cube",
                     "visual.txt:1: expected ' - ' between \"bar3\" and \"cube\""},
        LiaisonError{"bolt - bar3 -", "visual.txt:1: a line cannot end with '-'"},
        LiaisonError{"bolt - cube\nbolt - - cube", "visual.txt:2: a part is missing before '-'"},
        LiaisonError{"bolt - sprocket",
                     "visual.txt:1: unknown part type \"sprocket\" (types: bolt, round-bolt, "
                     "hexagon-bolt, bar3, bar5, bar7, felly, socket, ring, cube, rhomb-nut)"},
        LiaisonError{"bar3 - cube",
                     "visual.txt:1: a line begins with its bolt; bar3 is a misc part"},
        LiaisonError{"bolt#1 - cube\nbolt#1 - bar3 - cube",
                     "visual.txt:2: bolt#1 begins two lines; a bolt has one line"},
        LiaisonError{"bolt - bolt#2 - cube",
                     "visual.txt:1: bolt#2 is a bolt; a bolt can only begin a line"},
        LiaisonError{"bolt - cube - bar3",
                     "visual.txt:1: cube takes all the thread of bolt; it must be the last part "
                     "on its line"},
        LiaisonError{"bolt - bar3#1 - bar3#1 - cube",
                     "visual.txt:1: bar3#1 occurs twice on the line of bolt"},
        LiaisonError{"bolt - bar3#1; bolt - bar3#1; bolt - bar3#1; bolt - bar3#1",
                     "visual.txt:4: bar3#1 is on 4 bolts but has 3 holes"},
        LiaisonError{"bolt - rhomb-nut#1\nbolt - rhomb-nut#1",
                     "visual.txt:2: rhomb-nut#1 is on 2 bolts but has 1 threads"},
        LiaisonError{"bolt - bar3 - bar3 - bar3 - ring",
                     "visual.txt:1: bolt carries 7 units of parts but its thread is 6 long"}));

TEST(Liaison, SemicolonSegmentsAreNumberedWhenTheTextIsOneLine) {
  auto g = LiaisonGraph::parse("bolt - cube; bolt - bar3 - cube - ring");
  ASSERT_FALSE(g.ok());
  EXPECT_EQ(g.error().message,
            "line 2: cube takes all the thread of bolt; it must be the last part on its line");
}

TEST(Liaison, NotationOrLinesForSame) {
  auto a = parse_structure("(bolt#1 bar3 cube#1)");
  auto b = parse_structure("bolt#9 - bar3 - cube");
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_TRUE(isomorphic(*a, *b));
  EXPECT_FALSE(isomorphic(*a, *parse_structure("bolt - bar5 - cube")));
  EXPECT_FALSE(parse_structure("(bolt").ok());
}

TEST(Store, FindsByNameAndKey) {
  InMemoryAssemblyStore store;
  store.add("ASSEMBLY 1", *parse_assembly("(bolt#3 cube#2)"));
  store.add("tower", *LiaisonGraph::parse("bolt - bar3 - cube"));
  EXPECT_EQ(store.graph_by_name("ASSEMBLY 1")->print(), "bolt#3 - cube#2");
  EXPECT_EQ(store.assembly_by_name("ASSEMBLY 1")->notation(), "(bolt#3 cube#2)");
  EXPECT_EQ(store.assembly_by_name("tower").error().message,
            "this store keeps no structural description for \"tower\"");
  EXPECT_EQ(store.graph_by_name("airplane").error().message,
            "no stored assembly is named \"airplane\"");
  auto names = store.names_by_key(LiaisonGraph::parse("bolt#5 - cube")->canonical_key());
  ASSERT_TRUE(names.ok());
  EXPECT_EQ(*names, std::vector<std::string>{"ASSEMBLY 1"});
}

}  // namespace
}  // namespace werkbank::assembly
