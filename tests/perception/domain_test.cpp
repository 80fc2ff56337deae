// The construction domain as data (perception/domain.hpp): loading, checking, errors.
#include <gtest/gtest.h>

#include <filesystem>

#include "werkbank/core/data_files.hpp"
#include "werkbank/perception/actions/action_model.hpp"
#include "werkbank/perception/actions/domain.hpp"

namespace werkbank::perception {
namespace {

const std::filesystem::path kDomains = data_file("domains/construction");

Result<Domain> parse(const std::string& text) {
  return Domain::parse(text, "domain.json", kDomains);
}

TEST(Domain, TheConstructionDomainNamesModelsHandsActionsAndPutScrew) {
  auto d = load_domain("construction");
  ASSERT_TRUE(d) << d.error().message;
  EXPECT_EQ(d->name, "construction");
  EXPECT_EQ(d->models_file.filename(), "construction.json");
  EXPECT_TRUE(std::filesystem::exists(d->models_file));
  EXPECT_EQ(d->catalogue_file.filename(), "parts.json");
  ASSERT_EQ(d->activities.size(), 3u);
  const auto* left = d->activity("Pick/Place L");
  ASSERT_NE(left, nullptr);
  EXPECT_EQ(left->hand, reasoning::Hand::left);
  EXPECT_EQ(left->action, "pick_or_place");
  EXPECT_EQ(d->activity("Pick/Place R")->hand, reasoning::Hand::right);
  const auto* connect = d->activity("Connect");
  ASSERT_NE(connect, nullptr);
  EXPECT_FALSE(connect->hand.has_value());
  EXPECT_TRUE(connect->both_hands);
  EXPECT_EQ(connect->action, "connect");
  EXPECT_EQ(d->put_screw_parent(), "Connect");
  ASSERT_TRUE(d->put_screw.has_value());
  EXPECT_EQ(d->put_screw->start_child, "Approach");
  EXPECT_EQ(d->put_screw->end_child, "Move away");
  EXPECT_DOUBLE_EQ(d->put_screw->reject_factor, 3.0);
  EXPECT_EQ(d->activity("Wave"), nullptr);
  auto models = GestureModelSet::load_file(d->models_file);
  ASSERT_TRUE(models) << models.error().message;
  EXPECT_TRUE(d->check(*models)) << d->check(*models).error().message;
  // By folder and by file the same domain.
  EXPECT_TRUE(load_domain(kDomains.string()));
  EXPECT_TRUE(load_domain((kDomains / "domain.json").string()));
}

TEST(Domain, ErrorsNameTheFileAndTheField) {
  const std::string head =
      R"({"name":"x","models":"../../gestures/construction.json","activities":[)";
  struct Case {
    std::string text, message;
  };
  const Case cases[] = {
      {R"({"models":"../../gestures/construction.json","activities":[]})",
       "domain.json: name is missing"},
      {R"({"name":"x","models":"nowhere.json","activities":[]})",
       "domain.json: models names " + (kDomains / "nowhere.json").lexically_normal().string() +
           ", which does not exist"},
      {head + R"({"parent":"Pick/Place L","hand":"middle"}]})",
       "domain.json: activities[0].hand must be left, right, both or none, got 'middle'"},
      {head + R"({"hand":"left"}]})", "domain.json: activities[0].parent is missing"},
      {head + R"({"parent":"Connect","post_processor":"put_screw"}]})",
       "domain.json: activities[0].post_processor names put_screw, but post_processors has "
       "none"},
      {head + R"({"parent":"A"},{"parent":"A"}]})",
       "domain.json: activities[1].parent 'A' is named twice"},
      {R"({"name":"x","models":"../../gestures/construction.json","post_processors":)"
       R"({"fft":{}},"activities":[]})",
       "domain.json: post_processors.fft is unknown (known: put_screw)"},
      {R"({"name":"x","models":"../../gestures/construction.json","post_processors":)"
       R"({"put_screw":{"reject_factor":0}},"activities":[]})",
       "domain.json: post_processors.put_screw.reject_factor must be a number > 0"},
      {"[1]", "domain.json: a domain file is one JSON object"},
  };
  for (const auto& c : cases) {
    auto d = parse(c.text);
    ASSERT_FALSE(d) << c.text;
    EXPECT_EQ(d.error().message, c.message) << c.text;
  }
  EXPECT_NE(parse("{").error().message.find("domain.json: not valid JSON"), std::string::npos);
  EXPECT_FALSE(load_domain("no-such-domain"));
}

// Issue 27: `--domain office` is the shipped office domain in every command, even beside a
// folder "office" of the user's recordings; a path (with '/' or ending .json) is a file or
// folder.
TEST(Domain, ANameIsAShippedDomainAndAPathIsAFileOrFolder) {
  const auto here = std::filesystem::current_path();
  const auto dir = std::filesystem::path(::testing::TempDir()) / "werkbank_domain_names";
  std::filesystem::create_directories(dir / "office");
  std::filesystem::copy_file(data_file("domains/office/actions.json"), dir / "kitchen.json",
                             std::filesystem::copy_options::overwrite_existing);
  std::filesystem::current_path(dir);
  const auto office = load_action_domain("office");
  const auto folder = load_action_domain("./office");
  const auto file = load_action_domain("kitchen.json");
  const auto missing = load_action_domain("kitchen");
  std::filesystem::current_path(here);
  ASSERT_TRUE(office) << office.error().message;
  EXPECT_EQ(office->file, data_file("domains/office/actions.json"));
  ASSERT_FALSE(folder);
  EXPECT_EQ(folder.error().message,
            "no action domain in the folder ./office: it holds no actions.json");
  ASSERT_TRUE(file) << file.error().message;
  EXPECT_EQ(file->name, "office");
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().message.find("give it with a '/', ./kitchen, or ending .json"),
            std::string::npos)
      << missing.error().message;
}

TEST(Domain, CheckNamesAParentTheModelsLack) {
  auto d = parse(R"({"name":"x","models":"../../gestures/construction.json","activities":[)"
                 R"({"parent":"Pick/Place L"},{"parent":"Wave"}]})");
  ASSERT_TRUE(d) << d.error().message;
  auto models = GestureModelSet::load_file(d->models_file);
  ASSERT_TRUE(models);
  const auto s = d->check(*models);
  ASSERT_FALSE(s);
  EXPECT_EQ(s.error().message,
            "x: activities[1].parent 'Wave' is not a parent model of construction");
}

}  // namespace
}  // namespace werkbank::perception
