// The catalog's schema, migrations, adds, names, search, styles, documents,
// export and import.

#include <cstdlib>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "catalog/catalog_test_util.hpp"
#include "test_util.hpp"
#include "toile/catalog/catalog.hpp"
#include "toile/catalog/transfer.hpp"
#include "toile/error.hpp"
#include "toile/file_io.hpp"
#include "toile/mapping/document.hpp"
#include "toile/mapping/sample_scene.hpp"

namespace fs = std::filesystem;

namespace toile::catalog {
namespace {

using test::contains;
using test::count_files;
using test::opts;
using test::write_image;

std::vector<std::string> names(const std::vector<Item>& items) {
  std::vector<std::string> out;
  for (const Item& i : items) out.push_back(i.name);
  return out;
}

TEST(Catalog, NewCatalogHasTheSchemaAndTheBuiltInFabrics) {
  const toile::test::TempDir dir;
  {
    const auto catalog = open_catalog(dir.path());
    const std::vector<Item> fabrics = catalog->list({.kind = Kind::kFabric, .tag = ""});
    EXPECT_EQ(fabrics.size(), fabric_presets().size() + 4);  // plaid, stripes, twill, dots
    const std::optional<Item> denim = catalog->find(Kind::kFabric, "denim");
    ASSERT_TRUE(denim);
    EXPECT_FALSE(denim->file);
    EXPECT_EQ(denim->fabric->physics.areal_density, fabric_preset("denim").areal_density);
    EXPECT_EQ(denim->fabric->physics.stretch_weft, fabric_preset("denim").stretch_weft);
    EXPECT_EQ(denim->tags, (std::vector<std::string>{"built-in", "preset"}));
    const std::optional<Item> plaid = catalog->find(Kind::kFabric, "plaid");
    ASSERT_TRUE(plaid);
    EXPECT_EQ(plaid->fabric->procedural, "plaid");
    EXPECT_TRUE(catalog->list({.kind = Kind::kPhoto, .tag = ""}).empty());
    // A procedural fabric's thumbnail is made on demand.
    const fs::path thumb = catalog->thumbnail(*plaid);
    ASSERT_TRUE(fs::exists(thumb));
    const cv::Mat t = load_image(thumb);
    EXPECT_LE(std::max(t.cols, t.rows), kThumbnailSide);
    EXPECT_TRUE(catalog->thumbnail(*denim).empty());  // no image
    EXPECT_TRUE(catalog->check(false).clean());
  }
  const fs::path db = dir / "catalog.db";
  EXPECT_EQ(test::pragma(db, "user_version"), kSchemaVersion);
  EXPECT_EQ(test::pragma(db, "application_id"), 0x546f696c);
  // Opening again neither seeds again nor changes the version.
  const auto again = open_catalog(dir.path());
  EXPECT_EQ(again->list({}).size(), fabric_presets().size() + 4);
}

TEST(Catalog, Version1CatalogIsUpgradedInPlace) {
  const toile::test::TempDir dir;
  const std::string sql =
      read_file(std::string(TOILE_SOURCE_DIR) + "/tests/catalog/v1_fixture.sql");
  ASSERT_EQ(test::run_sql(dir / "catalog.db", sql), "");
  ASSERT_EQ(test::pragma(dir / "catalog.db", "user_version"), 1);

  const auto catalog = open_catalog(dir.path());
  EXPECT_EQ(test::pragma(dir / "catalog.db", "user_version"), kSchemaVersion);
  // The rows are kept, and no built-in fabric is seeded a second time.
  EXPECT_EQ(names(catalog->list({})), (std::vector<std::string>{"denim", "plaid", "summer-linen"}));
  const std::optional<Item> linen = catalog->find(Kind::kFabric, "summer-linen");
  ASSERT_TRUE(linen);
  EXPECT_EQ(linen->tags, (std::vector<std::string>{"light", "summer"}));
  EXPECT_EQ(linen->fabric->ppcm, 30.0);
  EXPECT_EQ(linen->fabric->grain_deg, 5.0);
  EXPECT_EQ(linen->created, "2026-02-01T09:30:00Z");
  // Version 2's full-text index holds the version-1 rows.
  EXPECT_EQ(names(catalog->search("linen", std::nullopt)),
            (std::vector<std::string>{"summer-linen"}));
  EXPECT_EQ(names(catalog->search("summer", std::nullopt)),
            (std::vector<std::string>{"summer-linen"}));
  EXPECT_EQ(names(catalog->search("cotton", std::nullopt)), (std::vector<std::string>{"denim"}));
  EXPECT_TRUE(catalog->check(false).clean());
}

TEST(Catalog, NewerOrForeignDatabasesAreRefused) {
  const toile::test::TempDir dir;
  ASSERT_EQ(test::run_sql(dir / "catalog.db",
                          "PRAGMA application_id = 1416587628; PRAGMA user_version = 3;"
                          "CREATE TABLE items (id INTEGER PRIMARY KEY);"),
            "");
  const std::string newer = toile::test::error_message([&] { open_catalog(dir.path()); });
  EXPECT_TRUE(contains(newer, "schema version 3")) << newer;
  EXPECT_TRUE(contains(newer, "newer than this toile reads (2)")) << newer;
  EXPECT_EQ(test::pragma(dir / "catalog.db", "user_version"), 3);  // left as it was

  const toile::test::TempDir other;
  ASSERT_EQ(test::run_sql(other / "catalog.db", "CREATE TABLE photos (x);"), "");
  const std::string foreign = toile::test::error_message([&] { open_catalog(other.path()); });
  EXPECT_TRUE(contains(foreign, "not a Toile catalog")) << foreign;

  const toile::test::TempDir text;
  std::ofstream(text / "catalog.db") << "this is not a database, just some words long enough\n";
  const std::string junk = toile::test::error_message([&] { open_catalog(text.path()); });
  EXPECT_TRUE(contains(junk, "catalog.db")) << junk;
  EXPECT_TRUE(contains(junk, "not a Toile catalog")) << junk;
}

TEST(Catalog, AddedImagesAreStoredOnceByContent) {
  const toile::test::TempDir dir;
  const auto catalog = open_catalog(dir / "cat");
  const fs::path a = write_image(dir / "Model A.png", 1, 300, 200);
  fs::copy_file(a, dir / "copy.png");

  const AddResult first = catalog->add_photo(a, opts("", "", {" Studio ", "front"}));
  EXPECT_TRUE(first.added);
  EXPECT_EQ(first.item.name, "Model-A");
  EXPECT_EQ(first.item.title, "Model A");
  EXPECT_EQ(first.item.tags, (std::vector<std::string>{"front", "studio"}));
  EXPECT_EQ(first.item.width, 300);
  EXPECT_EQ(first.item.height, 200);
  ASSERT_TRUE(first.item.file);
  EXPECT_EQ(first.item.file->ext, ".png");
  EXPECT_EQ(catalog->file_path(*first.item.file).filename().string(),
            first.item.file->hash + ".png");
  EXPECT_EQ(read_file(catalog->file_path(*first.item.file).string()), read_file(a.string()));
  // The thumbnail was made with the add: at most 256 px a side, same aspect.
  const cv::Mat thumb = load_image(catalog->thumbnail(first.item));
  EXPECT_EQ(thumb.cols, 256);
  EXPECT_EQ(thumb.rows, 171);

  const AddResult again = catalog->add_photo(dir / "copy.png", {});
  EXPECT_FALSE(again.added);
  EXPECT_EQ(again.item.id, first.item.id);
  EXPECT_EQ(catalog->list({.kind = Kind::kPhoto, .tag = ""}).size(), 1u);

  // The same bytes as a fabric: a second item, still one file.
  const AddResult fabric = catalog->add_fabric(a, opts("swatch"), {});
  EXPECT_TRUE(fabric.added);
  EXPECT_NE(fabric.item.id, first.item.id);
  EXPECT_EQ(count_files(dir / "cat" / "files"), 1);
  EXPECT_EQ(count_files(dir / "cat" / "thumbnails"), 1);

  // The file goes with the last item that uses it.
  catalog->remove(first.item.id);
  EXPECT_EQ(count_files(dir / "cat" / "files"), 1);
  catalog->remove(fabric.item.id);
  EXPECT_EQ(count_files(dir / "cat" / "files"), 0);
  EXPECT_EQ(count_files(dir / "cat" / "thumbnails"), 0);
  EXPECT_TRUE(catalog->check(false).clean());
}

TEST(Catalog, NamesAreUniqueWithinAKind) {
  const toile::test::TempDir dir;
  const auto catalog = open_catalog(dir / "cat");
  const AddResult one = catalog->add_photo(write_image(dir / "look.png", 1), {});
  fs::create_directories(dir / "b");
  const AddResult two = catalog->add_photo(write_image(dir / "b" / "look.png", 2), {});
  EXPECT_EQ(one.item.name, "look");
  EXPECT_EQ(two.item.name, "look-2");  // a name made from the file is made unique
  // A name given is kept or refused, and nothing is written then.
  const std::string taken = toile::test::error_message(
      [&] { catalog->add_photo(write_image(dir / "other.png", 3), opts("look")); });
  EXPECT_TRUE(contains(taken, "photo name 'look' is taken")) << taken;
  EXPECT_EQ(count_files(dir / "cat" / "files"), 2);
  EXPECT_TRUE(contains(
      toile::test::error_message([&] { catalog->add_photo(dir / "other.png", opts("12")); }),
      "not digits alone"));
  EXPECT_TRUE(contains(
      toile::test::error_message([&] { catalog->add_photo(dir / "other.png", opts("a b")); }),
      "name 'a b'"));

  // The same name may be used by another kind; a bare name is then ambiguous.
  catalog->add_fabric(dir / "other.png", opts("look"), {});
  EXPECT_EQ(resolve_item(*catalog, "photo:look").id, one.item.id);
  EXPECT_EQ(resolve_item(*catalog, std::to_string(two.item.id)).name, "look-2");
  EXPECT_EQ(resolve_item(*catalog, "look-2").id, two.item.id);
  const std::string ambiguous = toile::test::error_message([&] { resolve_item(*catalog, "look"); });
  EXPECT_TRUE(contains(ambiguous, "names 2 items: photo:look")) << ambiguous;
  EXPECT_TRUE(contains(toile::test::error_message([&] { resolve_item(*catalog, "nothing"); }),
                       "no item named 'nothing'"));
}

TEST(Catalog, BadImagesAreRefusedAndNothingIsStored) {
  const toile::test::TempDir dir;
  const auto catalog = open_catalog(dir / "cat");
  const std::size_t before = catalog->list({}).size();

  // A PNG cut in half.
  const std::string png = read_file(write_image(dir / "whole.png", 4, 64, 64).string());
  write_file_atomically(dir / "truncated.png", png.substr(0, png.size() / 2));
  // Text with an image's extension.
  write_file_atomically(dir / "notes.jpg", "these are notes, not a photo\n");
  // A valid PNG header claiming 30000 x 30000 pixels, and nothing after it.
  std::string huge("\x89PNG\r\n\x1a\n\0\0\0\x0dIHDR", 16);
  for (const unsigned v : {30000u, 30000u}) {
    for (int shift = 24; shift >= 0; shift -= 8) huge += static_cast<char>((v >> shift) & 0xff);
  }
  huge += std::string("\x08\x02\x00\x00\x00\0\0\0\0", 9);
  write_file_atomically(dir / "huge.png", huge);

  const struct {
    fs::path file;
    std::string reason;
  } cases[] = {
      {dir / "truncated.png", "truncated"},
      {dir / "notes.jpg", "not a readable image"},
      {dir / "huge.png", "declares 30000 x 30000 pixels"},
      {dir / "missing.png", "no such file"},
      {dir / "notes.txt", "not an image extension"},
  };
  std::ofstream(dir / "notes.txt") << "text";
  for (const auto& c : cases) {
    const std::string photo = toile::test::error_message([&] { catalog->add_photo(c.file, {}); });
    EXPECT_TRUE(contains(photo, c.file.string())) << photo;
    EXPECT_TRUE(contains(photo, c.reason)) << photo;
    const std::string fabric =
        toile::test::error_message([&] { catalog->add_fabric(c.file, {}, {}); });
    EXPECT_TRUE(contains(fabric, c.reason)) << fabric;
  }
  EXPECT_EQ(catalog->list({}).size(), before);
  EXPECT_EQ(count_files(dir / "cat" / "files"), 0);
  EXPECT_EQ(count_files(dir / "cat" / "thumbnails"), 0);
}

TEST(Catalog, FabricPropertiesAreCheckedAndKept) {
  const toile::test::TempDir dir;
  const auto catalog = open_catalog(dir / "cat");
  const fs::path swatch = write_image(dir / "swatch.png", 5, 40, 20);
  FabricData wool;
  wool.repeat = RepeatSize{4.0, 2.0};
  wool.grain_deg = 90;
  wool.composition = "80% wool, 20% polyamide";
  wool.physics = fabric_preset("wool_suiting");
  const Item item = catalog->add_fabric(swatch, opts("", "Grey flannel"), wool).item;
  ASSERT_TRUE(item.fabric);
  EXPECT_FALSE(item.fabric->ppcm);
  EXPECT_EQ(item.fabric->repeat->width_cm, 4.0);
  EXPECT_EQ(item.fabric->repeat->height_cm, 2.0);
  EXPECT_EQ(item.fabric->grain_deg, 90.0);
  EXPECT_EQ(item.fabric->composition, wool.composition);
  EXPECT_EQ(item.fabric->physics.bending, fabric_preset("wool_suiting").bending);
  EXPECT_EQ(item.fabric->physics.name, "swatch");  // the catalog's name for drape

  FabricData both = wool;
  both.ppcm = 40;
  EXPECT_TRUE(
      contains(toile::test::error_message([&] { catalog->add_fabric(swatch, opts("x"), both); }),
               "not both"));
  FabricData limp = wool;
  limp.physics.shear = -1;
  EXPECT_TRUE(
      contains(toile::test::error_message([&] { catalog->add_fabric(swatch, opts("y"), limp); }),
               "shear stiffness must be positive"));
  EXPECT_EQ(catalog->list({.kind = Kind::kFabric, .tag = ""}).size(), fabric_presets().size() + 5);
}

TEST(Catalog, ProceduralFabricsKeepTheirSpec) {
  const toile::test::TempDir dir;
  const auto catalog = open_catalog(dir / "cat");
  FabricData navy;
  navy.procedural = "stripes:colors=1d3557/f1faee";
  navy.physics = fabric_preset("jersey_knit");
  const Item item = catalog->add_procedural_fabric(opts("", "", {"navy"}), navy).item;
  EXPECT_EQ(item.name, "stripes-2");  // the built-in stripes has the name
  EXPECT_EQ(item.fabric->procedural, navy.procedural);
  EXPECT_EQ(item.fabric->physics.stretch_weft, fabric_preset("jersey_knit").stretch_weft);
  EXPECT_FALSE(item.file);
  EXPECT_EQ(count_files(dir / "cat" / "thumbnails"), 1);  // made with the add
  EXPECT_TRUE(fs::exists(catalog->thumbnail(item)));
  FabricData bad;
  bad.procedural = "paisley";
  EXPECT_TRUE(contains(toile::test::error_message([&] { catalog->add_procedural_fabric({}, bad); }),
                       "paisley"));
  catalog->remove(item.id);
  EXPECT_EQ(count_files(dir / "cat" / "thumbnails"), 0);
}

TEST(Catalog, FullTextSearchFindsTitlesTagsAndCompositions) {
  const toile::test::TempDir dir;
  const auto catalog = open_catalog(dir / "cat");
  FabricData linen;
  linen.composition = "100% linen";
  catalog->add_fabric(write_image(dir / "a.png", 1), opts("sand", "Summer sand"), linen);
  FabricData crepe;
  crepe.composition = "silk";
  catalog->add_fabric(write_image(dir / "b.png", 2), opts("crepe", "Crêpe de Chine", {"evening"}),
                      crepe);
  catalog->add_photo(write_image(dir / "c.png", 3), opts("gala", "Evening gown", {"studio"}));

  const auto find = [&](const std::string& text, std::optional<Kind> kind = std::nullopt) {
    return names(catalog->search(text, kind));
  };
  EXPECT_EQ(find("linen"), (std::vector<std::string>{"sand"}));          // composition
  EXPECT_EQ(find("summ"), (std::vector<std::string>{"sand"}));           // a title's prefix
  EXPECT_EQ(find("crepe"), (std::vector<std::string>{"crepe"}));         // without the accent
  EXPECT_EQ(find("studio"), (std::vector<std::string>{"gala"}));         // a tag
  EXPECT_EQ(find("evening silk"), (std::vector<std::string>{"crepe"}));  // every word
  EXPECT_EQ(find("evening", Kind::kPhoto), (std::vector<std::string>{"gala"}));
  EXPECT_EQ(find("evening").size(), 2u);
  EXPECT_EQ(find("wool"), (std::vector<std::string>{"wool_suiting"}));  // a built-in preset
  EXPECT_TRUE(find("velvet").empty());
  // Input is never FTS5 syntax.
  EXPECT_EQ(find("\"sand\" OR (NEAR*"), std::vector<std::string>{});
  EXPECT_TRUE(contains(toile::test::error_message([&] { catalog->search(" *() ", std::nullopt); }),
                       "no words"));
  // By kind and tag without full text.
  EXPECT_EQ(names(catalog->list({.kind = std::nullopt, .tag = "Evening"})),
            (std::vector<std::string>{"crepe"}));
  // A removed item leaves the index.
  catalog->remove(catalog->find(Kind::kFabric, "sand")->id);
  EXPECT_TRUE(find("linen").empty());
}

TEST(Catalog, StylesKeepTheirPiecesAndMeasurements) {
  const toile::test::TempDir dir;
  const auto catalog = open_catalog(dir / "cat");
  const fs::path source = fs::path(TOILE_SOURCE_DIR) / "data" / "garments";
  const Item skirt = catalog->add_style(source / "straight_skirt.json", {}).item;
  EXPECT_EQ(skirt.name, "straight_skirt");
  ASSERT_TRUE(skirt.style);
  EXPECT_EQ(skirt.style->format, "pattern-json");
  ASSERT_GE(skirt.style->pieces.size(), 2u);
  for (const StylePiece& p : skirt.style->pieces) {
    EXPECT_EQ(p.garment, "straight_skirt");
    EXPECT_GT(p.width_cm, 20.0) << p.piece;  // a quarter of a 96 cm hip at least
    EXPECT_GT(p.height_cm, 40.0) << p.piece;
    EXPECT_GT(p.area_cm2, 0.5 * p.width_cm * p.height_cm) << p.piece;
    EXPECT_LE(p.area_cm2, p.width_cm * p.height_cm + 1e-9) << p.piece;
  }
  const Item cloth = catalog->add_style(source / "tshirt.cloth", {}).item;
  EXPECT_EQ(cloth.style->format, "cloth");
  EXPECT_EQ(cloth.style->pieces.size(), 4u);  // front, back, two sleeves

  write_file_atomically(dir / "broken.json", "{\"garments\": 3}");
  EXPECT_TRUE(
      contains(toile::test::error_message([&] { catalog->add_style(dir / "broken.json", {}); }),
               "broken.json"));
  EXPECT_EQ(catalog->list({.kind = Kind::kStyle, .tag = ""}).size(), 2u);
}

TEST(Catalog, DocumentsFindTheirInputs) {
  const toile::test::TempDir dir;
  const auto catalog = open_catalog(dir / "cat");
  const Item model = catalog->add_photo(write_image(dir / "model.png", 1), {}).item;
  catalog->add_style(fs::path(TOILE_SOURCE_DIR) / "data" / "garments" / "tshirt.json", {});

  MappingDocument doc = make_sample_scene().document;
  doc.photo_href = "photo:model";
  doc.fabrics.front().procedural.clear();
  doc.fabrics.front().href = "fabric:plaid";
  write_file_atomically(dir / "look.xml", mapping_document_to_xml(doc));
  const Item look = catalog->add_document(dir / "look.xml", opts("", "Spring look")).item;
  ASSERT_TRUE(look.document);
  EXPECT_EQ(look.document->type, "mapping");
  ASSERT_EQ(look.document->inputs.size(), 2u);
  EXPECT_EQ(look.document->inputs[0].role, "fabric");
  EXPECT_EQ(look.document->inputs[0].item.name, "plaid");
  EXPECT_EQ(look.document->inputs[1].role, "photo");
  EXPECT_EQ(look.document->inputs[1].item.id, model.id);
  EXPECT_EQ(catalog->find(model.id)->used_by.size(), 1u);

  write_file_atomically(dir / "dress.json",
                        R"({"pattern": "style:tshirt", "fabric": "fabric:denim", "grid_cm": 2})");
  const Item setup = catalog->add_document(dir / "dress.json", {}).item;
  EXPECT_EQ(setup.document->type, "drape");
  ASSERT_EQ(setup.document->inputs.size(), 2u);
  EXPECT_EQ(setup.document->inputs[0].item.name, "denim");
  EXPECT_EQ(setup.document->inputs[1].item.name, "tshirt");

  // An input in use cannot be removed; the document goes first.
  const std::string in_use = toile::test::error_message([&] { catalog->remove(model.id); });
  EXPECT_TRUE(contains(in_use, "is used by document 'look'")) << in_use;
  catalog->remove(look.id);
  catalog->remove(model.id);
  EXPECT_FALSE(catalog->find(model.id));

  // A reference to a missing item is refused before anything is stored.
  const int files = count_files(dir / "cat" / "files");
  write_file_atomically(dir / "lost.json", R"({"fabric": "fabric:velvet"})");
  EXPECT_TRUE(
      contains(toile::test::error_message([&] { catalog->add_document(dir / "lost.json", {}); }),
               "fabric:velvet is not in the catalog"));
  write_file_atomically(dir / "typo.json", R"({"fabrik": "fabric:denim"})");
  EXPECT_TRUE(
      contains(toile::test::error_message([&] { catalog->add_document(dir / "typo.json", {}); }),
               "unknown key 'fabrik'"));
  EXPECT_EQ(count_files(dir / "cat" / "files"), files);
}

TEST(Catalog, ExportThenImportKeepsTheMetadata) {
  const toile::test::TempDir dir;
  const auto source = open_catalog(dir / "a");
  FabricData data;
  data.ppcm = 25;
  data.composition = "cotton";
  data.physics = fabric_preset("denim");
  const Item fabric =
      source->add_fabric(write_image(dir / "blue.png", 6), opts("", "Blue", {"indigo"}), data).item;
  const std::vector<fs::path> written = export_item(*source, fabric, dir / "out");
  ASSERT_EQ(written.size(), 2u);
  EXPECT_EQ(written[0], dir / "out" / "blue.png");
  EXPECT_EQ(written[1], dir / "out" / "blue.catalog.json");
  write_image(dir / "out" / "plain.jpg", 7);
  write_file_atomically(dir / "out" / "broken.png", "not a png");

  const auto target = open_catalog(dir / "b");
  const ImportReport report = import_folder(*target, dir / "out", std::nullopt);
  ASSERT_EQ(report.errors.size(), 1u);
  EXPECT_TRUE(contains(report.errors[0], "broken.png"));
  ASSERT_EQ(report.added.size(), 2u);
  const Item copy = report.added[0].item;
  EXPECT_EQ(copy.kind, Kind::kFabric);
  EXPECT_EQ(copy.name, "blue");
  EXPECT_EQ(copy.title, "Blue");
  EXPECT_EQ(copy.tags, fabric.tags);
  EXPECT_EQ(copy.file->hash, fabric.file->hash);
  EXPECT_EQ(copy.fabric->ppcm, 25.0);
  EXPECT_EQ(copy.fabric->composition, "cotton");
  EXPECT_EQ(copy.fabric->physics.stretch_warp, fabric_preset("denim").stretch_warp);
  EXPECT_EQ(report.added[1].item.name, "plain");
  EXPECT_EQ(report.added[1].item.kind, Kind::kFabric);  // no metadata: a fabric

  // As photos, when asked; the same images again are not added twice.
  const ImportReport photos = import_folder(*target, dir / "out", Kind::kPhoto);
  EXPECT_EQ(photos.added.size(), 2u);
  EXPECT_EQ(target->list({.kind = Kind::kPhoto, .tag = ""}).size(), 2u);
  EXPECT_FALSE(import_folder(*target, dir / "out", Kind::kPhoto).added[0].added);
  EXPECT_TRUE(contains(
      toile::test::error_message([&] { import_folder(*target, dir / "out", Kind::kStyle); }),
      "photos or fabrics"));
}

TEST(Catalog, DefaultFolderFollowsTheEnvironment) {
  const auto saved = [](const char* name) -> std::optional<std::string> {
    const char* v = std::getenv(name);
    return v ? std::optional<std::string>(v) : std::nullopt;
  };
  const auto catalog = saved("TOILE_CATALOG"), xdg = saved("XDG_DATA_HOME"), home = saved("HOME");
  setenv("TOILE_CATALOG", "/srv/shared-catalog", 1);
  EXPECT_EQ(default_catalog_dir(), "/srv/shared-catalog");
  unsetenv("TOILE_CATALOG");
  setenv("XDG_DATA_HOME", "/data/me", 1);
  EXPECT_EQ(default_catalog_dir(), "/data/me/toile");
  setenv("XDG_DATA_HOME", "relative", 1);  // invalid by the XDG spec: ignored
  setenv("HOME", "/home/me", 1);
  EXPECT_EQ(default_catalog_dir(), "/home/me/.local/share/toile");
  const auto restore = [](const char* name, const std::optional<std::string>& v) {
    v ? setenv(name, v->c_str(), 1) : unsetenv(name);
  };
  restore("TOILE_CATALOG", catalog);
  restore("XDG_DATA_HOME", xdg);
  restore("HOME", home);
}

TEST(Catalog, ItemReferencesNameAKind) {
  ASSERT_TRUE(parse_item_ref("fabric:denim"));
  EXPECT_EQ(parse_item_ref("fabric:denim")->kind, Kind::kFabric);
  EXPECT_EQ(parse_item_ref("style:a:b")->name, "a:b");
  EXPECT_FALSE(parse_item_ref("procedural:plaid"));
  EXPECT_FALSE(parse_item_ref("photo:"));
  EXPECT_FALSE(parse_item_ref("model.png"));
}

}  // namespace
}  // namespace toile::catalog
