#include "toile/mapping/document.hpp"

#include <gtest/gtest.h>

#include "test_util.hpp"
#include "toile/error.hpp"
#include "toile/mapping/sample_scene.hpp"

namespace toile {
namespace {

std::string error_of(std::string_view xml) {
  return test::error_message([&] { parse_mapping_document(xml, "doc.xml"); });
}

TEST(MappingDocument, RoundTripsExactlyThroughXml) {
  MappingDocument doc = make_sample_scene().document;
  // Exercise every optional part: a file fabric, a colour region with a hole,
  // odd floats that need all their digits.
  doc.fabrics.push_back({"denim", "fabrics/denim swatch.png", "", 38.5, {}});
  doc.fabrics.push_back({"repeat", "r.png", "", {}, cv::Point2d(12.5, 7.25)});
  RegionSpec belt = doc.regions[0];
  belt.name = "belt & buckle";
  belt.fabric_id.clear();
  belt.color = cv::Vec3b(1, 2, 250);
  belt.shape.holes.push_back({{300.1f, 420.7f}, {310.3f, 420.7f}, {305.0f, 430.123457f}});
  belt.placement = {7.0 / 3.0, -12.5, {0.1, 1e-7}};
  belt.shading = {ShadingMode::kLuminosity, 0.333333343f, 0.1f, 0.95f};
  belt.method = WarpMethod::kInverseBilinear;
  belt.interpolation = Interpolation::kLinear;
  belt.dest_mesh.points[5].x += 1.0f / 3.0f;
  doc.regions.push_back(belt);

  const std::string xml = mapping_document_to_xml(doc);
  const MappingDocument back = parse_mapping_document(xml, "doc.xml");
  EXPECT_EQ(back, doc);
  EXPECT_EQ(mapping_document_to_xml(back), xml);
}

TEST(MappingDocument, SavesAtomicallyAndLoadsBack) {
  const test::TempDir dir;
  const MappingDocument doc = make_sample_scene().document;
  const auto path = dir.path() / "look.xml";
  save_mapping_document(doc, path);
  EXPECT_EQ(load_mapping_document(path), doc);
  EXPECT_THROW(load_mapping_document(dir.path() / "absent.xml"), InputError);
  EXPECT_THROW(save_mapping_document(doc, dir.path() / "no" / "such" / "dir.xml"), OutputError);
}

TEST(MappingDocument, MalformedDocumentsNameTheLineAndWhatWasExpected) {
  EXPECT_NE(error_of("<toile-mapping version=\"1\">\n<photo href=\"a.png\">\n").find("doc.xml:"),
            std::string::npos);
  EXPECT_NE(error_of("<other/>").find("expected a <toile-mapping> root"), std::string::npos);
  EXPECT_NE(error_of("<toile-mapping version=\"7\"><photo href=\"p\"/></toile-mapping>")
                .find("unsupported mapping document version 7"),
            std::string::npos);
  const std::string missing_mesh =
      "<toile-mapping version=\"1\">\n"
      "  <photo href=\"p.png\"/>\n"
      "  <region name=\"r\" color=\"#ff0000\">\n"
      "    <outline points=\"0,0 10,0 10,10\"/>\n"
      "  </region>\n"
      "</toile-mapping>\n";
  EXPECT_NE(error_of(missing_mesh).find("doc.xml:3: <region> needs a <mesh> element"),
            std::string::npos)
      << error_of(missing_mesh);
  const std::string bad_point =
      "<toile-mapping version=\"1\">\n"
      "  <photo href=\"p.png\"/>\n"
      "  <region name=\"r\" color=\"#ff0000\">\n"
      "    <outline points=\"0,0 10;0 10,10\"/>\n"
      "  </region>\n"
      "</toile-mapping>\n";
  EXPECT_NE(error_of(bad_point).find("doc.xml:4: point 2 of <outline>: expected x,y"),
            std::string::npos)
      << error_of(bad_point);
  const std::string unknown_fabric =
      "<toile-mapping version=\"1\"><photo href=\"p.png\"/>\n"
      "<region name=\"r\" fabric=\"silk\"><outline points=\"0,0 10,0 10,10\"/>"
      "<mesh rows=\"2\" cols=\"2\"><source points=\"0,0 1,0 0,1 1,1\"/>"
      "<destination points=\"0,0 1,0 0,1 1,1\"/></mesh></region></toile-mapping>";
  EXPECT_NE(error_of(unknown_fabric).find("uses fabric 'silk', which no <fabric> defines"),
            std::string::npos);
  const std::string nan_value =
      "<toile-mapping version=\"1\"><photo href=\"p.png\"/>\n"
      "<region name=\"r\" color=\"#00ff00\" feather=\"nan\"/></toile-mapping>";
  EXPECT_NE(error_of(nan_value).find("expected a finite number"), std::string::npos)
      << error_of(nan_value);
}

TEST(MappingDocument, ValidationReportsAFoldedMeshWithItsCell) {
  MappingDocument doc = make_sample_scene().document;
  RegionSpec& r = doc.regions[0];
  r.dest_mesh.at(2, 3).x = r.dest_mesh.at(2, 2).x - 1;
  try {
    validate_mapping_document(doc, "look.xml");
    FAIL() << "fold-over accepted";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("look.xml: region 1 'dress': destination mesh folds over along a row"),
              std::string::npos)
        << msg;
    EXPECT_NE(msg.find("row 2, column 2"), std::string::npos) << msg;
  }
}

TEST(MappingDocument, ColoursFormatAndParse) {
  EXPECT_EQ(format_color({0x33, 0x22, 0x11}), "#112233");
  EXPECT_EQ(parse_color("#112233"), cv::Vec3b(0x33, 0x22, 0x11));
  EXPECT_THROW(parse_color("#12345"), InputError);
  EXPECT_THROW(parse_color("red"), InputError);
}

}  // namespace
}  // namespace toile
