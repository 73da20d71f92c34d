#include "studio/asset_library.hpp"

#include <algorithm>
#include <cstdlib>
#include <map>

#include <QStandardPaths>
#include <opencv2/imgproc.hpp>

#include "studio/image_convert.hpp"
#include "toile/error.hpp"
#include "toile/image/image_io.hpp"
#include "toile/mapping/procedural_fabric.hpp"
#include "toile/mapping/sample_scene.hpp"

namespace fs = std::filesystem;

namespace toile::studio {
namespace {

// The built-in fabrics: each generator in its own colours, and colourways.
const std::pair<const char*, const char*> kBuiltInFabrics[] = {
    {"plaid", "plaid"},     {"plaid-navy", "plaid:colors=1d3557/457b9d/f1faee/e63946"},
    {"stripes", "stripes"}, {"stripes-sea", "stripes:colors=264653/2a9d8f/e9c46a/f4a261,period=3"},
    {"twill", "twill"},     {"twill-olive", "twill:colors=3a4a28/c8b98a"},
    {"dots", "dots"},       {"dots-navy", "dots:colors=1d3557/f1faee,period=2.5"},
};

bool is_image(const fs::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".tif" || ext == ".tiff" ||
         ext == ".bmp" || ext == ".webp";
}

std::vector<fs::path> images_in(const fs::path& dir) {
  std::vector<fs::path> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    if (e.is_regular_file() && is_image(e.path())) out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

class FolderLibrary : public AssetLibrary {
 public:
  explicit FolderLibrary(fs::path dir) : dir_(std::move(dir)) {
    std::error_code ec;
    for (const char* sub : {"photos", "fabrics", "documents"}) {
      fs::create_directories(dir_ / sub, ec);
      if (ec) throw OutputError((dir_ / sub).string() + ": cannot create folder: " + ec.message());
    }
    if (images_in(dir_ / "photos").empty()) add_sample();
  }

  QString description() const override {
    return QString("folder %1").arg(QString::fromStdString(dir_.string()));
  }

  std::vector<PhotoAsset> photos() override {
    std::vector<PhotoAsset> out;
    for (const fs::path& p : images_in(dir_ / "photos")) {
      QImage& thumb = thumbnails_[p.string()];
      if (thumb.isNull()) {
        try {
          thumb = thumbnail(load_image(p), kThumbnailSide);
        } catch (const InputError&) {
          continue;  // not an image after all: the bar leaves it out
        }
      }
      out.push_back({p.stem().string(), p, thumb});
    }
    return out;
  }

  std::vector<FabricAsset> fabrics() override {
    std::vector<FabricAsset> out;
    for (const auto& [name, spec] : kBuiltInFabrics) {
      FabricRef ref;
      ref.id = name;
      ref.procedural = spec;
      QImage& thumb = thumbnails_[std::string("procedural:") + spec];
      if (thumb.isNull()) thumb = fabric_thumbnail(make_procedural_fabric(spec), kThumbnailSide);
      out.push_back({name, ref, thumb});
    }
    for (const fs::path& p : images_in(dir_ / "fabrics")) {
      QImage& thumb = thumbnails_[p.string()];
      if (thumb.isNull()) {
        try {
          thumb = fabric_thumbnail(FabricImage{load_image(p)}, kThumbnailSide);
        } catch (const InputError&) {
          continue;
        }
      }
      FabricRef ref;
      ref.id = p.stem().string();
      ref.href = fs::absolute(p).generic_string();
      out.push_back({p.stem().string(), ref, thumb});
    }
    return out;
  }

  FabricAsset add_fabric(const fs::path& image) override {
    const cv::Mat bgr = load_image(image);  // refuses what is not an image
    std::string ext = image.extension().string();
    fs::path target = dir_ / "fabrics" / image.filename();
    for (int n = 2; fs::exists(target); ++n) {
      target = dir_ / "fabrics" / (image.stem().string() + "-" + std::to_string(n) + ext);
    }
    std::error_code ec;
    fs::copy_file(image, target, ec);
    if (ec) throw OutputError(target.string() + ": cannot copy the fabric: " + ec.message());
    FabricRef ref;
    ref.id = target.stem().string();
    ref.href = fs::absolute(target).generic_string();
    const QImage thumb = fabric_thumbnail(FabricImage{bgr}, kThumbnailSide);
    thumbnails_[target.string()] = thumb;
    return {ref.id, ref, thumb};
  }

  fs::path document_for(const PhotoAsset& photo) override {
    return dir_ / "documents" / (photo.file.stem().string() + ".xml");
  }

 private:
  void add_sample() {
    const SampleScene scene = make_sample_scene("plaid");
    save_image(dir_ / "photos" / "sample-photo.png", scene.photo);
    MappingDocument doc = scene.document;
    doc.photo_href = "../photos/sample-photo.png";
    save_mapping_document(doc, dir_ / "documents" / "sample-photo.xml");
  }

  fs::path dir_;
  std::map<std::string, QImage> thumbnails_;  // by file or spec
};

}  // namespace

std::unique_ptr<AssetLibrary> open_folder_library(const fs::path& dir) {
  return std::make_unique<FolderLibrary>(dir);
}

fs::path default_library_dir() {
  if (const char* env = std::getenv("TOILE_STUDIO_LIBRARY"); env && *env) return env;
  return fs::path(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation).toStdString()) /
         "library";
}

QImage fabric_thumbnail(const FabricImage& fabric, int side) {
  // Two repeats across, so that the swatch shows how the fabric tiles.
  cv::Mat tiled;
  cv::repeat(fabric.bgr, 2, 2, tiled);
  const int s = std::min(tiled.cols, tiled.rows);
  cv::Mat square = tiled(cv::Rect(0, 0, s, s)), out;
  cv::resize(square, out, cv::Size(side, side), 0, 0, s > side ? cv::INTER_AREA : cv::INTER_CUBIC);
  return to_qimage(out);
}

}  // namespace toile::studio
