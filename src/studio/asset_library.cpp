#include "studio/asset_library.hpp"

#include <cstdlib>
#include <map>

#include "studio/image_convert.hpp"
#include "studio/qt_types.hpp"
#include "toile/catalog/catalog.hpp"
#include "toile/catalog/references.hpp"
#include "toile/error.hpp"
#include "toile/file_io.hpp"
#include "toile/image/image_io.hpp"
#include "toile/mapping/sample_scene.hpp"

namespace fs = std::filesystem;

namespace toile::studio {
namespace {

// Colourways the studio adds to a catalog beside its built-in generators.
const std::pair<const char*, const char*> kColourways[] = {
    {"plaid-navy", "plaid:colors=1d3557/457b9d/f1faee/e63946"},
    {"stripes-sea", "stripes:colors=264653/2a9d8f/e9c46a/f4a261,period=3"},
    {"twill-olive", "twill:colors=3a4a28/c8b98a"},
    {"dots-navy", "dots:colors=1d3557/f1faee,period=2.5"},
};

class CatalogLibrary : public AssetLibrary {
 public:
  explicit CatalogLibrary(const fs::path& dir)
      : catalog_(catalog::open_catalog(dir)), documents_(catalog_->dir() / "studio") {
    std::error_code ec;
    fs::create_directories(documents_, ec);
    if (ec) throw OutputError(documents_.string() + ": cannot create folder: " + ec.message());
    // A marker, so that a sample the designer removed is not added again.
    const fs::path marker = documents_ / ".initialised";
    if (!fs::exists(marker)) {
      add_samples();
      write_file_atomically(marker, "");
    }
  }

  QString description() const override {
    return QString("catalog %1").arg(to_qstring(catalog_->dir()));
  }

  std::vector<PhotoAsset> photos() override {
    std::vector<PhotoAsset> out;
    for (const catalog::Item& item : catalog_->list({catalog::Kind::kPhoto, {}})) {
      if (!item.file) continue;
      out.push_back(
          {item.name, "photo:" + item.name, catalog_->file_path(*item.file), thumbnail_of(item)});
    }
    return out;
  }

  std::vector<FabricAsset> fabrics() override {
    std::vector<FabricAsset> out;
    for (const catalog::Item& item : catalog_->list({catalog::Kind::kFabric, {}})) {
      if (!item.fabric || (!item.file && item.fabric->procedural.empty())) continue;
      out.push_back(asset_of(item));
    }
    return out;
  }

  FabricAsset add_fabric(const fs::path& image) override {
    const catalog::AddResult added = catalog_->add_fabric(image, {}, catalog::FabricData{});
    return asset_of(added.item);
  }

  fs::path document_for(const PhotoAsset& photo) override {
    return documents_ / (photo.name + ".xml");
  }

  std::optional<fs::path> resolve_photo(const std::string& href) override {
    if (!catalog::parse_item_ref(href)) return std::nullopt;
    return catalog::referenced_file(*catalog_, href, catalog::Kind::kPhoto);
  }

  FabricRef resolve_fabric(const FabricRef& ref) override {
    return catalog::resolve_fabric_ref(*catalog_, ref);
  }

 private:
  void add_samples() {
    const SampleScene scene = make_sample_scene("plaid");
    const fs::path photo = documents_ / "sample-photo.png";
    save_image(photo, scene.photo);
    catalog::AddOptions options;
    options.name = "sample-photo";
    options.title = "Sample: sleeveless A-line dress";
    options.tags = {"sample"};
    const catalog::Item photo_item = catalog_->add_photo(photo, options).item;
    fs::remove(photo);
    // Its document names the photo in the catalog, as `toile map` reads it.
    MappingDocument doc = scene.document;
    doc.photo_href = "photo:" + photo_item.name;
    save_mapping_document(doc, documents_ / (photo_item.name + ".xml"));
    for (const auto& [name, spec] : kColourways) {
      if (catalog_->find(catalog::Kind::kFabric, name)) continue;
      catalog::AddOptions o;
      o.name = name;
      o.tags = {"colourway"};
      catalog::FabricData data;
      data.procedural = spec;
      catalog_->add_procedural_fabric(o, data);
    }
  }

  QImage thumbnail_of(const catalog::Item& item) {
    QImage& thumb = thumbnails_[item.id];
    if (thumb.isNull()) {
      try {
        thumb = thumbnail(load_image(catalog_->thumbnail(item)), kThumbnailSide);
      } catch (const std::exception&) {
        thumb = QImage(kThumbnailSide, kThumbnailSide, QImage::Format_RGB888);
        thumb.fill(Qt::darkGray);  // a missing file: check() tells which
      }
    }
    return thumb;
  }

  FabricAsset asset_of(const catalog::Item& it) {
    FabricRef ref;
    ref.id = it.name;
    ref.href = "fabric:" + it.name;  // the scale comes from the catalog too
    return {it.name, ref, thumbnail_of(it)};
  }

  std::unique_ptr<catalog::Catalog> catalog_;
  fs::path documents_;
  std::map<std::int64_t, QImage> thumbnails_;  // by item id
};

}  // namespace

std::unique_ptr<AssetLibrary> open_catalog_library(const fs::path& dir) {
  return std::make_unique<CatalogLibrary>(dir);
}

fs::path default_library_dir() {
  if (const char* env = std::getenv("TOILE_STUDIO_LIBRARY"); env && *env) return env;
  return catalog::default_catalog_dir();
}

}  // namespace toile::studio
