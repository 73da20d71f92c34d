// Catalog references resolved as the command line and the studio both read
// them: items of a kind, their stored files, a mapping document's fabrics.

#include <string>

#include <gtest/gtest.h>

#include "catalog/catalog_test_util.hpp"
#include "test_util.hpp"
#include "toile/catalog/references.hpp"

namespace fs = std::filesystem;

namespace toile::catalog {
namespace {

using test::contains;
using test::opts;
using test::write_image;

FabricRef fabric_ref(std::string href) {
  FabricRef f;
  f.id = "f";
  f.href = std::move(href);
  return f;
}

TEST(CatalogReferences, AnItemOfTheWrongKindOrMissingIsRefused) {
  const toile::test::TempDir dir;
  const auto catalog = open_catalog(dir / "cat");
  const Item photo = catalog->add_photo(write_image(dir / "model.png", 1), opts("model")).item;
  EXPECT_EQ(referenced_item(*catalog, "photo:model", Kind::kPhoto).id, photo.id);
  const fs::path file = referenced_file(*catalog, "photo:model", Kind::kPhoto);
  EXPECT_TRUE(file.is_absolute());
  EXPECT_TRUE(fs::equivalent(file, catalog->file_path(*photo.file)));
  EXPECT_TRUE(contains(
      toile::test::error_message([&] { referenced_item(*catalog, "photo:model", Kind::kFabric); }),
      "photo:model: names a photo, expected a fabric"));
  EXPECT_TRUE(contains(
      toile::test::error_message([&] { referenced_item(*catalog, "photo:gone", Kind::kPhoto); }),
      "no photo named 'gone'"));
  EXPECT_TRUE(contains(
      toile::test::error_message([&] { referenced_file(*catalog, "fabric:denim", Kind::kFabric); }),
      "fabric:denim: has no file"));
  EXPECT_TRUE(contains(
      toile::test::error_message([&] { referenced_item(*catalog, "model.png", Kind::kPhoto); }),
      "not a catalog reference"));
}

TEST(CatalogReferences, AnImageFabricGetsItsFileAndTheCatalogsScaleUnlessTheDocumentGivesOne) {
  const toile::test::TempDir dir;
  const auto catalog = open_catalog(dir / "cat");
  FabricData data;
  data.repeat = RepeatSize{4.0, 2.0};
  const Item swatch =
      catalog->add_fabric(write_image(dir / "swatch.png", 2, 40, 20), opts("swatch"), data).item;

  const FabricRef resolved = resolve_fabric_ref(*catalog, fabric_ref("fabric:swatch"));
  EXPECT_EQ(resolved.id, "f");
  EXPECT_TRUE(fs::path(resolved.href).is_absolute());
  EXPECT_TRUE(fs::equivalent(resolved.href, catalog->file_path(*swatch.file)));
  EXPECT_TRUE(resolved.procedural.empty());
  EXPECT_FALSE(resolved.ppcm);
  EXPECT_EQ(resolved.repeat_cm, std::optional<cv::Point2d>(cv::Point2d(4.0, 2.0)));

  FabricRef own = fabric_ref("fabric:swatch");
  own.ppcm = 25.0;  // the document's scale wins over the catalog's
  const FabricRef kept = resolve_fabric_ref(*catalog, own);
  EXPECT_EQ(kept.ppcm, std::optional<double>(25.0));
  EXPECT_FALSE(kept.repeat_cm);

  const FabricRef file = fabric_ref("fabrics/linen.png");  // no reference: as it is
  EXPECT_EQ(resolve_fabric_ref(*catalog, file), file);
}

TEST(CatalogReferences, AProceduralFabricGetsItsSpecAndRefusesAScale) {
  const toile::test::TempDir dir;
  const auto catalog = open_catalog(dir / "cat");
  const FabricRef stripes = resolve_fabric_ref(*catalog, fabric_ref("fabric:stripes"));
  EXPECT_TRUE(stripes.href.empty());
  EXPECT_EQ(stripes.procedural, "stripes");

  FabricRef scaled = fabric_ref("fabric:stripes");
  scaled.ppcm = 10.0;
  EXPECT_TRUE(
      contains(toile::test::error_message([&] { resolve_fabric_ref(*catalog, scaled); }),
               "fabric:stripes: a procedural fabric (stripes) gives its scale in its spec"));
  // A physical preset has nothing to show.
  EXPECT_TRUE(contains(
      toile::test::error_message([&] { resolve_fabric_ref(*catalog, fabric_ref("fabric:denim")); }),
      "fabric:denim: has no image (a physical preset)"));
  EXPECT_TRUE(contains(
      toile::test::error_message([&] { resolve_fabric_ref(*catalog, fabric_ref("photo:x")); }),
      "names a photo, expected a fabric"));
}

}  // namespace
}  // namespace toile::catalog
