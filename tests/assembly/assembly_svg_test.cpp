// The SVG pictures of assemblies (assembly/assembly_svg.hpp): one row per bolt, every part of a
// row drawn with its name as <title>, shared parts numbered and joined, errors of the notation.
#include "werkbank/assembly/assembly_svg.hpp"

#include <gtest/gtest.h>

#include "werkbank/assembly/notation.hpp"

namespace werkbank::assembly {
namespace {

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(AssemblySvg, ASinglePartIsOneShapeNamedByItsTitle) {
  const auto svg = assembly_svg("red-round-bolt#1");
  ASSERT_TRUE(svg.ok()) << svg.error().message;
  EXPECT_EQ(svg->rfind("<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"assembly\"", 0), 0u);
  EXPECT_EQ(count(*svg, "<g class=\"part\""), 1);
  EXPECT_NE(svg->find("<title>red-round-bolt#1</title>"), std::string::npos);
  EXPECT_NE(svg->find("fill=\"#d62728\""), std::string::npos);  // red
  EXPECT_NE(svg->find("height=\"86\""), std::string::npos);     // one row: 2 x 8 + 70
  EXPECT_EQ(svg->substr(svg->size() - 6), "</svg>");
}

TEST(AssemblySvg, OneRowPerBoltWithItsPartsInOrder) {
  // Fig. 2.5's assembly: three bolts; the bar3 is on two of them, cube#2 on two.
  const auto a = parse_assembly(
      "(blue-round-bolt#2 misc:(red-round-bolt#1 wood-bar3#4 yellow-cube#1) "
      "nut:(green-round-bolt#3 yellow-cube#2))");
  ASSERT_TRUE(a.ok()) << a.error().message;
  ASSERT_EQ(a->lines().size(), 3u);
  std::size_t occurrences = 0;
  for (const auto& line : a->lines()) occurrences += line.size();
  const std::string svg = assembly_svg(*a);
  EXPECT_EQ(count(svg, "<g class=\"part\""), static_cast<int>(occurrences));
  EXPECT_NE(svg.find("height=\"226\""), std::string::npos);  // three rows: 2 x 8 + 3 x 70
  EXPECT_EQ(count(svg, "class=\"shaft\""), 3);
  // Parts on two bolts: numbered 1 and 2, each pair joined by one dashed line.
  const int shared = occurrences > a->size() ? static_cast<int>(occurrences - a->size()) : 0;
  EXPECT_EQ(shared, 2);
  EXPECT_EQ(count(svg, "class=\"shared\""), shared);
  EXPECT_EQ(count(svg, "<title>wood-bar3#4</title>"), 2);
  // The whole notation is the drawing's title.
  EXPECT_NE(svg.find("<title>" + a->notation() + "</title>"), std::string::npos);
}

TEST(AssemblySvg, WithoutNumbersNoTextIsDrawn) {
  AssemblySvgOptions options;
  options.numbers = false;
  const auto svg = assembly_svg(
      "(blue-round-bolt#2 misc:(red-round-bolt#1 wood-bar3#4 yellow-cube#1) "
      "nut:(green-round-bolt#3 yellow-cube#2))",
      options);
  ASSERT_TRUE(svg.ok());
  EXPECT_EQ(count(*svg, "<text"), 0);
}

TEST(AssemblySvg, ABadNotationIsTheParsersError) {
  const auto svg = assembly_svg("(red-round-bolt wood-bar3");
  ASSERT_FALSE(svg.ok());
  EXPECT_NE(svg.error().message.find("column"), std::string::npos) << svg.error().message;
}

TEST(AssemblySvg, CatalogueColoursAndGreyForOthers) {
  EXPECT_EQ(colour_css("wood"), "#c8a165");
  EXPECT_EQ(colour_css("yellow"), "#f2c500");
  EXPECT_EQ(colour_css("magenta"), "#999999");
}

}  // namespace
}  // namespace werkbank::assembly
