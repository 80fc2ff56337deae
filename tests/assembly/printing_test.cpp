// The texts of `werkbank assembly …` and `werkbank catalogue` (assembly/printing.hpp).
#include "werkbank/assembly/printing.hpp"

#include <gtest/gtest.h>

#include "werkbank/assembly/notation.hpp"

namespace werkbank::assembly {
namespace {

TEST(AssemblyPrinting, DescribeTextTakesNotationOrLiaisonLines) {
  auto from_lines = describe_text("bolt#1 - bar3#1 - cube#1");
  ASSERT_TRUE(from_lines) << from_lines.error().message;
  ASSERT_EQ(from_lines->size(), 1u);
  EXPECT_EQ(from_lines->front().notation(), "(bolt#1 bar3#1 cube#1)");
  auto fig25 = describe_text("(bolt#2 misc:(bolt#1 bar3 cube#1) nut:(bolt#3 cube#2))");
  ASSERT_TRUE(fig25);
  EXPECT_EQ(fig25->size(), 5u);  // the three of Fig. 2.5 and two more
}

TEST(AssemblyPrinting, AClusterLaidOutReadsBackAndIsRecognised) {
  auto a = parse_assembly("(red-round-bolt wood-bar3 yellow-cube)");
  ASSERT_TRUE(a);
  auto laid = lay_out(*a);
  ASSERT_TRUE(laid) << laid.error().message;
  auto cluster = parse_cluster(cluster_json(*laid));
  ASSERT_TRUE(cluster) << cluster.error().message;
  auto r = recognise(*cluster);
  ASSERT_TRUE(r);
  const auto report = recognition_report(*cluster, *r);
  EXPECT_EQ(report.substr(0, report.find('\n')),
            "structure: (red-round-bolt wood-bar3 yellow-cube)");
  EXPECT_NE(report.find("unexplained: none\n"), std::string::npos) << report;
}

TEST(AssemblyPrinting, ProcessLinesAndTheCatalogue) {
  auto process = parse_process("airplane: bolt#1 - wing\nwing: bolt#2 - bar3\n");
  ASSERT_TRUE(process) << process.error().message;
  EXPECT_EQ(process_text(*process, "  "), "airplane: bolt#1 - wing\n  wing: bolt#2 - bar3\n");
  const auto table = catalogue_table(Catalogue::standard());
  EXPECT_EQ(table.substr(0, table.find('\n')),
            "type          role  holes  threads  thick  thread  colours");
  const auto json = catalogue_json_lines(Catalogue::standard());
  EXPECT_EQ(std::count(json.begin(), json.end(), '\n'),
            static_cast<long>(Catalogue::standard().types().size()));
}

}  // namespace
}  // namespace werkbank::assembly
