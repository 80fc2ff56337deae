// The part catalogue: the shipped data/parts.json and the validation of broken files.
#include "werkbank/assembly/catalogue.hpp"

#include <gtest/gtest.h>

#include "werkbank/core/data_files.hpp"

namespace werkbank::assembly {
namespace {

TEST(Catalogue, ShippedFileHasEveryTypeOfEq615) {
  const auto& c = Catalogue::standard();
  ASSERT_EQ(c.types().size(), 10u);
  struct Expected {
    const char* name;
    PartFunction function;
    int holes;
    int threads;
  };
  for (const Expected& e :
       {Expected{"round-bolt", PartFunction::bolt, 0, 0},
        Expected{"hexagon-bolt", PartFunction::bolt, 0, 0},
        Expected{"bar3", PartFunction::misc, 3, 0}, Expected{"bar5", PartFunction::misc, 5, 0},
        Expected{"bar7", PartFunction::misc, 7, 0}, Expected{"felly", PartFunction::misc, 1, 0},
        Expected{"socket", PartFunction::misc, 1, 0}, Expected{"ring", PartFunction::misc, 1, 0},
        Expected{"cube", PartFunction::nut, 0, 4},
        Expected{"rhomb-nut", PartFunction::nut, 0, 1}}) {
    const PartType* t = c.find_type(e.name);
    ASSERT_NE(t, nullptr) << e.name;
    EXPECT_EQ(t->function, e.function) << e.name;
    EXPECT_EQ(t->holes, e.holes) << e.name;
    EXPECT_EQ(t->threads, e.threads) << e.name;
  }
  EXPECT_GT(c.find_type("round-bolt")->thread_length, 0);
  EXPECT_TRUE(c.find_type("cube")->consumes_thread);
  EXPECT_FALSE(c.find_type("rhomb-nut")->consumes_thread);
  EXPECT_TRUE(c.offers("wood", "bar3"));
  EXPECT_TRUE(c.offers("orange", "rhomb-nut"));
  EXPECT_FALSE(c.offers("wood", "cube"));
  EXPECT_TRUE(c.is_colour("red"));
  EXPECT_FALSE(c.is_colour("sprocket"));
}

struct BrokenCase {
  const char* json;
  const char* message;
};

class BrokenCatalogue : public testing::TestWithParam<BrokenCase> {};

TEST_P(BrokenCatalogue, NamesEntryAndField) {
  auto c = Catalogue::parse(GetParam().json, "parts.json");
  ASSERT_FALSE(c.ok());
  const std::string expected = GetParam().message;
  EXPECT_EQ(c.error().message.substr(0, expected.size()), expected) << c.error().message;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, BrokenCatalogue,
    testing::Values(
        BrokenCase{"{", "parts.json: not valid JSON"},
        BrokenCase{R"({"parts":[]})", "parts.json: expected an object with an array \"types\""},
        BrokenCase{R"({"types":[]})", "parts.json: \"types\" is empty"},
        BrokenCase{R"({"types":[{"function":"misc"}]})", "parts.json: types[0]: type is missing"},
        BrokenCase{
            R"({"types":[{"type":"bar3","function":"nail","holes":3,"threads":0,"thickness":2,"colours":["wood"]}]})",
            "parts.json: types[0] (bar3): function must be \"bolt\", \"misc\" or \"nut\", got "
            "\"nail\""},
        BrokenCase{
            R"({"types":[{"type":"bar3","function":"misc","holes":3,"threads":0,"thickness":-2,"colours":["wood"]}]})",
            "parts.json: types[0] (bar3): thickness must be a number >= 0, got -2"},
        BrokenCase{
            R"({"types":[{"type":"round-bolt","function":"bolt","holes":0,"threads":0,"thickness":0,"head":"round","colours":["red"]}]})",
            "parts.json: types[0] (round-bolt): thread_length is missing"},
        BrokenCase{
            R"({"types":[{"type":"bar3","function":"misc","holes":0,"threads":0,"thickness":2,"colours":["wood"]}]})",
            "parts.json: types[0] (bar3): holes must be > 0 for a misc part (a bolt must pass "
            "through it)"},
        BrokenCase{
            R"({"types":[{"type":"bar3","function":"misc","holes":3,"threads":0,"thickness":2,"colours":[]}]})",
            "parts.json: types[0] (bar3): colours must be a non-empty array of strings"},
        BrokenCase{
            R"({"types":[{"type":"bar3","function":"misc","holes":3,"threads":0,"thickness":2,"colours":["wood"]},)"
            R"({"type":"bar3","function":"misc","holes":3,"threads":0,"thickness":2,"colours":["wood"]}]})",
            "parts.json: types[1] (bar3): type \"bar3\" is listed twice"}));

TEST(Catalogue, MissingFileIsNamed) {
  auto c = Catalogue::load_file("/nonexistent/parts.json");
  ASSERT_FALSE(c.ok());
  EXPECT_EQ(c.error().message, "/nonexistent/parts.json: cannot open the part catalogue");
}

}  // namespace
}  // namespace werkbank::assembly
