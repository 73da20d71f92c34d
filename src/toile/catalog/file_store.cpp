#include "toile/catalog/file_store.hpp"

#include <algorithm>
#include <system_error>

#include <opencv2/imgproc.hpp>

#include "toile/catalog/sha256.hpp"
#include "toile/error.hpp"
#include "toile/file_io.hpp"
#include "toile/image/image_io.hpp"

namespace fs = std::filesystem;

namespace toile::catalog {
namespace {

fs::path sharded(const fs::path& dir, std::string_view name, std::string_view ext) {
  return dir / std::string(name.substr(0, 2)) / (std::string(name) + std::string(ext));
}

void create_dirs(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw OutputError("cannot create " + dir.string() + ": " + ec.message());
}

}  // namespace

std::string thumbnail_key(const Item& item) {
  if (item.kind != Kind::kPhoto && item.kind != Kind::kFabric) return {};
  if (item.file) return item.file->hash;
  if (item.fabric && !item.fabric->procedural.empty()) {
    return procedural_thumbnail_key(item.fabric->procedural);
  }
  return {};
}

std::string procedural_thumbnail_key(std::string_view spec) {
  return sha256_hex("procedural:" + std::string(spec));
}

FileStore::FileStore(fs::path root) : root_(std::move(root)) {}

fs::path FileStore::path(const StoredFile& file) const {
  return sharded(root_ / "files", file.hash, file.ext);
}

fs::path FileStore::thumbnail_path(std::string_view key) const {
  return sharded(root_ / "thumbnails", key, ".jpg");
}

StoredFile FileStore::describe(std::string_view bytes, const std::string& ext) {
  return {sha256_hex(bytes), ext, static_cast<std::int64_t>(bytes.size())};
}

void FileStore::ensure(const StoredFile& file, std::string_view bytes) const {
  if (has(file)) return;
  const fs::path p = path(file);
  create_dirs(p.parent_path());
  write_file_atomically(p, bytes);
}

bool FileStore::has(const StoredFile& file) const {
  std::error_code ec;
  return fs::is_regular_file(path(file), ec);
}

void FileStore::remove(const StoredFile& file) const {
  std::error_code ec;
  fs::remove(path(file), ec);
  fs::remove(thumbnail_path(file.hash), ec);
}

void FileStore::write_thumbnail(const cv::Mat& bgr, std::string_view key) const {
  cv::Mat small = bgr;
  const int side = std::max(bgr.cols, bgr.rows);
  if (side > kThumbnailSide) {
    const double scale = static_cast<double>(kThumbnailSide) / side;
    cv::resize(bgr, small,
               cv::Size(std::max(1, static_cast<int>(bgr.cols * scale + 0.5)),
                        std::max(1, static_cast<int>(bgr.rows * scale + 0.5))),
               0, 0, cv::INTER_AREA);
  }
  const fs::path p = thumbnail_path(key);
  create_dirs(p.parent_path());
  save_image(p, small, 85);
}

FileStore::Listing FileStore::scan() const {
  Listing out;
  for (const auto& [sub, list] :
       {std::pair{"files", &out.files}, {"thumbnails", &out.thumbnails}}) {
    const fs::path dir = root_ / sub;
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) continue;
    for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::end(it);
         it.increment(ec)) {
      if (!it->is_regular_file(ec)) continue;
      (is_save_temp_name(it->path().filename().string()) ? out.temp_files : *list)
          .push_back(it->path());
    }
  }
  for (auto* list : {&out.files, &out.temp_files, &out.thumbnails}) {
    std::sort(list->begin(), list->end());
  }
  return out;
}

std::string FileStore::key_of(const fs::path& path) {
  return path.stem().string();
}

}  // namespace toile::catalog
