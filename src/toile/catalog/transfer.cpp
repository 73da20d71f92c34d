#include "toile/catalog/transfer.hpp"

#include <algorithm>
#include <system_error>

#include "toile/catalog/catalog_json.hpp"
#include "toile/catalog/ingest.hpp"
#include "toile/error.hpp"
#include "toile/file_io.hpp"

namespace fs = std::filesystem;

namespace toile::catalog {
namespace {

constexpr const char* kMetadataSuffix = ".catalog.json";

std::optional<ItemMetadata> read_metadata(const fs::path& image) {
  const fs::path path = image.parent_path() / (image.stem().string() + kMetadataSuffix);
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return std::nullopt;
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(read_file(path.string()));
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(path.string() + ": not JSON: " + e.what());
  }
  return metadata_from_json(j, path.string());
}

}  // namespace

std::vector<fs::path> export_item(const Catalog& catalog, const Item& item, const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw OutputError("cannot create " + dir.string() + ": " + ec.message());
  std::vector<fs::path> written;
  if (item.file) {
    const fs::path target = dir / (item.name + item.file->ext);
    std::string bytes;
    try {
      bytes = read_file(catalog.file_path(*item.file).string());
    } catch (const InputError& e) {
      throw InputError(std::string(to_string(item.kind)) + " '" + item.name +
                       "': its stored file is gone (toile catalog check): " + e.what());
    }
    write_file_atomically(target, bytes);
    written.push_back(target);
  }
  nlohmann::json j = item_to_json(item);
  j.erase("id");
  j.erase("used_by");
  const fs::path metadata = dir / (item.name + kMetadataSuffix);
  write_file_atomically(metadata, j.dump(2) + "\n");
  written.push_back(metadata);
  return written;
}

ImportReport import_folder(Catalog& catalog, const fs::path& dir, std::optional<Kind> kind) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw InputError(dir.string() + ": not a folder");
  if (kind && *kind != Kind::kPhoto && *kind != Kind::kFabric) {
    throw InputError("import: a folder of images becomes photos or fabrics, not " +
                     std::string(to_string(*kind)) + "s");
  }
  std::vector<fs::path> images;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
    if (e.is_regular_file(ec) && is_image_extension(stored_extension(e.path()))) {
      images.push_back(e.path());
    }
  }
  if (ec) throw InputError(dir.string() + ": cannot list the folder: " + ec.message());
  std::sort(images.begin(), images.end());

  ImportReport report;
  for (const fs::path& image : images) {
    try {
      ItemMetadata m = read_metadata(image).value_or(ItemMetadata{});
      const Kind k = kind.value_or(m.kind.value_or(Kind::kFabric));
      if (k != Kind::kPhoto && k != Kind::kFabric) {
        throw InputError(image.string() + ": its metadata says " + std::string(to_string(k)) +
                         "; import takes photos and fabrics");
      }
      report.added.push_back(k == Kind::kPhoto ? catalog.add_photo(image, m.options)
                                               : catalog.add_fabric(image, m.options, m.fabric));
    } catch (const InputError& e) {
      report.errors.push_back(e.what());
    }
  }
  return report;
}

}  // namespace toile::catalog
