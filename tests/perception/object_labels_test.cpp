// Pascal VOC and YOLO labels of table images (object_labels.hpp).
#include <gtest/gtest.h>

#include "werkbank/perception/objects/object_labels.hpp"

using namespace werkbank::perception;

TEST(ObjectLabels, ClassesAreTypeColourOrColourType) {
  auto a = parse_object_class("2x4 red");
  ASSERT_TRUE(a);
  EXPECT_EQ(a->type, "2x4");
  EXPECT_EQ(a->colour, "red");
  auto b = parse_object_class("red-round-bolt", {"red", "wood"});
  ASSERT_TRUE(b);
  EXPECT_EQ(b->type, "round-bolt");
  EXPECT_EQ(b->colour, "red");
  EXPECT_FALSE(parse_object_class("round-bolt", {"red"}));  // "round" is no colour
  EXPECT_FALSE(parse_object_class("cube"));
}

TEST(ObjectLabels, VocObjectsWithBoxesAndDifficult) {
  const std::string xml = R"(<annotation><size><width>320</width><height>240</height></size>
    <object><name>2x4 red</name><difficult>0</difficult>
      <bndbox><xmin>112</xmin><ymin>17</ymin><xmax>186</xmax><ymax>120</ymax></bndbox></object>
    <object><name>cube blue</name><difficult>1</difficult>
      <bndbox><xmin>1</xmin><ymin>2</ymin><xmax>3</xmax><ymax>4</ymax></bndbox></object>
    </annotation>)";
  auto objects = parse_voc_xml(xml, "a.xml");
  ASSERT_TRUE(objects) << objects.error().message;
  ASSERT_EQ(objects->size(), 2u);
  EXPECT_EQ((*objects)[0].type, "2x4");
  EXPECT_EQ((*objects)[0].box, cv::Rect(112, 17, 75, 104));  // xmax, ymax inclusive
  EXPECT_FALSE((*objects)[0].difficult);
  EXPECT_TRUE((*objects)[1].difficult);
}

TEST(ObjectLabels, BrokenVocNamesTheObjectAndWhatIsWrong) {
  auto no_box =
      parse_voc_xml("<annotation><object><name>2x4 red</name></object></annotation>", "b.xml");
  ASSERT_FALSE(no_box);
  EXPECT_EQ(no_box.error().message, "b.xml: object 1 has no <bndbox>");
  auto bad = parse_voc_xml(
      "<annotation><object><name>2x4 red</name><bndbox><xmin>a</xmin><ymin>1</ymin>"
      "<xmax>2</xmax><ymax>3</ymax></bndbox></object></annotation>",
      "c.xml");
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().message, "c.xml: object 1: <bndbox> needs numeric xmin, ymin, xmax, ymax");
  EXPECT_FALSE(parse_voc_xml("<html/>", "d.xml"));
}

TEST(ObjectLabels, YoloLinesAreNormalisedCentreAndSize) {
  auto objects = parse_yolo_txt("1 0.5 0.5 0.25 0.5\n\n", "a.txt", {"cube blue", "bar3 wood"},
                                cv::Size(640, 480));
  ASSERT_TRUE(objects) << objects.error().message;
  ASSERT_EQ(objects->size(), 1u);
  EXPECT_EQ((*objects)[0].type, "bar3");
  EXPECT_EQ((*objects)[0].colour, "wood");
  EXPECT_EQ((*objects)[0].box, cv::Rect(240, 120, 160, 240));
  auto bad = parse_yolo_txt("0 0.5 0.5\n", "b.txt", {"cube blue"}, cv::Size(640, 480));
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().message, "b.txt:1: expected 'CLASS CX CY W H', got '0 0.5 0.5'");
  auto unknown = parse_yolo_txt("3 0.5 0.5 0.1 0.1\n", "c.txt", {"cube blue"}, cv::Size(64, 48));
  ASSERT_FALSE(unknown);
  EXPECT_EQ(unknown.error().message, "c.txt:1: class 3 is not in the class list (1 names)");
}

// Seen while writing fuzz_labels (tests/fuzz/regressions/labels/): a negative YOLO size made a box
// of negative width, and values outside the image (1e300, a VOC xmax of INT_MAX) overflowed the
// box's integers.
TEST(ObjectLabels, CoordinatesOutsideTheImageAreErrors) {
  auto negative = parse_yolo_txt("0 0.5 0.5\n0 0.5 0.5 -0.25 0.125\n", "n.txt", {"cube blue"},
                                 cv::Size(640, 480));
  ASSERT_FALSE(negative);
  EXPECT_EQ(negative.error().message, "n.txt:1: expected 'CLASS CX CY W H', got '0 0.5 0.5'");
  auto negative_only =
      parse_yolo_txt("\n0 0.5 0.5 -0.25 0.125\n", "n.txt", {"cube blue"}, cv::Size(640, 480));
  ASSERT_FALSE(negative_only);
  EXPECT_EQ(negative_only.error().message,
            "n.txt:2: CX CY W H must be fractions of the image in [0, 1], got '0 0.5 0.5 -0.25 "
            "0.125'");
  auto huge = parse_voc_xml(
      "<annotation><object><name>2x4 red</name><bndbox><xmin>0</xmin><ymin>0</ymin>"
      "<xmax>2147483647</xmax><ymax>5</ymax></bndbox></object></annotation>",
      "h.xml");
  ASSERT_FALSE(huge);
  EXPECT_EQ(huge.error().message,
            "h.xml: object 1: <bndbox> coordinate 2147483647.000000 is not a pixel position "
            "(|value| <= 1000000)");
}
