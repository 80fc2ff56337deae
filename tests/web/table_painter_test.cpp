// The live session's table picture (LiveSessionOptions::table_painter): web/ paints nothing
// itself; with a painter the table view carries its image, the boxes of the parts inside it
// and each object's image position.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <thread>

#include "werkbank/web/live_session.hpp"

namespace werkbank::web {
namespace {

using nlohmann::json;
using namespace std::chrono_literals;

// One box per item, the first inside a 40 x 30 image, the others outside; u = x / 10.
class BoxPainter : public pipeline::TablePainter {
 public:
  pipeline::TablePicture paint(const std::vector<reasoning::TableItem>& table) const override {
    pipeline::TablePicture picture{cv::Mat(30, 40, CV_8UC3, cv::Scalar(0, 0, 0)), {}};
    for (std::size_t i = 0; i < table.size(); ++i)
      picture.parts.push_back(
          {table[i].id, table[i].notation, i == 0 ? cv::Rect(1, 2, 3, 4) : cv::Rect()});
    return picture;
  }
  std::array<double, 2> pixel(const reasoning::TablePosition& p) const override {
    return {p.x / 10, p.y / 10};
  }
};

json table_view(std::shared_ptr<const pipeline::TablePainter> painter) {
  LiveSessionOptions options;
  options.speed = 0;
  options.table_painter = std::move(painter);
  LiveSession live(
      [](int) -> Result<pipeline::Workbench> {
        pipeline::WorkbenchOptions o;
        o.memory = reasoning::PartMemoryOptions::unfiltered();
        auto bench = pipeline::Workbench::create(o);
        if (!bench) return bench.error();
        reasoning::Observation table;
        table.stream = reasoning::StreamKind::table;
        table.table.objects = {{"round-bolt", "red", "", {100, 200}, 1.0},
                               {"cube", "blue", "", {300, 50}, 1.0}};
        bench.value().add_source(pipeline::GeneratorSource::of(
            "scripted", pipeline::StreamType::observations, {pipeline::Packet(table)}));
        return std::move(bench).value();
      },
      nullptr, options);
  live.start();
  for (int i = 0; i < 500 && !json::parse(live.health_json())["done"].get<bool>(); ++i)
    std::this_thread::sleep_for(5ms);
  auto view = json::parse(live.table_json());
  EXPECT_EQ(live.table_jpeg().empty(), !view.contains("image"));
  live.stop();
  return view;
}

TEST(TablePainter, ThePaintedTableComesWithItsBoxesAndImagePositions) {
  const auto view = table_view(std::make_shared<BoxPainter>());
  ASSERT_TRUE(view["image"].is_object()) << view.dump();
  EXPECT_EQ(view["image"]["width"], 40);
  EXPECT_EQ(view["image"]["height"], 30);
  ASSERT_EQ(view["image"]["parts"].size(), 1u);  // the part outside the image has no box
  EXPECT_EQ(view["image"]["parts"][0]["id"], "p1");
  EXPECT_EQ(view["image"]["parts"][0]["box"], json::parse("[1,2,3,4]"));
  ASSERT_EQ(view["objects"].size(), 2u);
  EXPECT_EQ(view["objects"][0]["u"], 10.0);
  EXPECT_EQ(view["objects"][0]["v"], 20.0);
}

TEST(TablePainter, WithoutAPainterTheTableHasNoImage) {
  const auto view = table_view(nullptr);
  EXPECT_FALSE(view.contains("image"));
  ASSERT_EQ(view["objects"].size(), 2u);
  EXPECT_FALSE(view["objects"][0].contains("u"));
}

}  // namespace
}  // namespace werkbank::web
