// Syntactic assembly recognition (§2.2.3) on clusters laid out from known assemblies.
#include "werkbank/assembly/recognition.hpp"

#include <gtest/gtest.h>

#include "werkbank/assembly/notation.hpp"

namespace werkbank::assembly {
namespace {

const char* kFig25a = "(bolt#2 misc:(bolt#1 bar3 cube#1) nut:(bolt#3 cube#2))";
const char* kFig73 = "(bolt#3 misc:(bolt:(bolt#1 rhomb-nut) bar5 nut:(bolt#2 cube#1)) cube#2)";

LiaisonGraph graph_of(const char* text) {
  return LiaisonGraph::from_assembly(*parse_assembly(text));
}

TEST(Recognition, RecoversFig25FromItsLayout) {
  auto cluster = lay_out(*parse_assembly(kFig25a));
  ASSERT_TRUE(cluster.ok()) << cluster.error().message;
  auto r = recognise(*cluster);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_TRUE(r->unexplained.empty());
  EXPECT_TRUE(isomorphic(r->graph, graph_of(kFig25a))) << r->graph.print("; ");
  ASSERT_TRUE(r->structure.has_value());
  EXPECT_TRUE(isomorphic(LiaisonGraph::from_assembly(*r->structure), graph_of(kFig25a)));
}

TEST(Recognition, OrderOnTheBoltComesFromGeometry) {
  auto cluster = lay_out(*parse_assembly(kFig73));
  ASSERT_TRUE(cluster.ok()) << cluster.error().message;
  auto r = recognise(*cluster);
  ASSERT_TRUE(r.ok());
  EXPECT_TRUE(isomorphic(r->graph, graph_of(kFig73))) << r->graph.print("; ");
}

TEST(Recognition, OccludedRhombNutIsMissingAndAPartAloneIsUnexplained) {
  auto cluster = lay_out(*parse_assembly(kFig73));
  ASSERT_TRUE(cluster.ok());
  Cluster seen = *cluster;
  for (std::size_t i = 0; i < seen.parts.size(); ++i) {
    if (seen.parts[i].part.type == "rhomb-nut") seen.parts.erase(seen.parts.begin() + i);
  }
  RecognisedPart stray;
  stray.part = Part{"purple", "ring", ""};
  stray.x = 40;
  stray.y = 40;
  seen.parts.push_back(stray);
  auto r = recognise(seen);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->graph.canonical_key(),
            graph_of("(bolt#3 misc:(bolt#1 bar5 nut:(bolt#2 cube#1)) cube#2)").canonical_key());
  ASSERT_EQ(r->unexplained.size(), 1u);
  EXPECT_EQ(r->unexplained[0], static_cast<int>(seen.parts.size()) - 1);
}

TEST(Recognition, ClusterJsonErrorsNameThePart) {
  EXPECT_EQ(parse_cluster("{\"parts\":[{\"type\":\"bar3\",\"x\":1}]}", "c.json").error().message,
            "c.json: parts[0]: y is missing or not a number");
  EXPECT_EQ(parse_cluster("[", "c.json").error().message.substr(0, 24), "c.json: not valid JSON (");
  EXPECT_EQ(parse_cluster("{\"parts\":[{\"type\":\"sprocket\",\"x\":1,\"y\":2}]}", "c.json")
                .error()
                .message.substr(0, 46),
            "c.json: parts[0]: unknown part type \"sprocket\"");
  auto ok = parse_cluster(
      "{\"parts\":[{\"type\":\"round-bolt\",\"colour\":\"red\",\"x\":0,\"y\":0,\"axis\":[2,0]},"
      "{\"type\":\"cube\",\"colour\":\"yellow\",\"x\":1,\"y\":0.1}]}");
  ASSERT_TRUE(ok.ok());
  auto r = recognise(*ok);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->graph.print(), "red-round-bolt - yellow-cube");
  EXPECT_EQ(r->structure->notation(), "(red-round-bolt yellow-cube)");
}

}  // namespace
}  // namespace werkbank::assembly
