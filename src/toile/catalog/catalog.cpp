#include "toile/catalog/catalog.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdlib>

#include "toile/error.hpp"

namespace toile::catalog {
namespace {

constexpr std::array<Kind, 4> kKinds = {Kind::kPhoto, Kind::kFabric, Kind::kStyle, Kind::kDocument};

}  // namespace

std::string describe(const Item& item) {
  return std::string(to_string(item.kind)) + " '" + item.name + "' (#" + std::to_string(item.id) +
         ")";
}

std::string_view to_string(Kind kind) {
  switch (kind) {
    case Kind::kPhoto:
      return "photo";
    case Kind::kFabric:
      return "fabric";
    case Kind::kStyle:
      return "style";
    case Kind::kDocument:
      return "document";
  }
  return "photo";
}

Kind parse_kind(std::string_view text) {
  for (const Kind k : kKinds) {
    if (to_string(k) == text) return k;
  }
  throw InputError("unknown kind '" + std::string(text) +
                   "' (expected photo, fabric, style or document)");
}

std::optional<ItemRef> parse_item_ref(std::string_view text) {
  const auto colon = text.find(':');
  if (colon == std::string_view::npos || colon + 1 == text.size()) return {};
  const std::string_view prefix = text.substr(0, colon);
  for (const Kind k : kKinds) {
    if (to_string(k) == prefix) return ItemRef{k, std::string(text.substr(colon + 1))};
  }
  return {};
}

bool CheckReport::clean() const {
  // A missing thumbnail is not damage: thumbnails are made on demand.
  const bool orphans = !orphan_files.empty() || !temp_files.empty() || !orphan_thumbnails.empty() ||
                       search_index_stale;
  return database_errors.empty() && missing_files.empty() && (repaired || !orphans);
}

Item resolve_item(const Catalog& catalog, std::string_view text) {
  const std::string where = " in the catalog " + catalog.dir().string();
  if (!text.empty() &&
      std::all_of(text.begin(), text.end(), [](unsigned char c) { return std::isdigit(c); })) {
    const std::int64_t id = std::strtoll(std::string(text).c_str(), nullptr, 10);
    if (auto item = catalog.find(id)) return *item;
    throw InputError("no item #" + std::string(text) + where);
  }
  if (auto ref = parse_item_ref(text)) {
    if (auto item = catalog.find(ref->kind, ref->name)) return *item;
    throw InputError("no " + std::string(to_string(ref->kind)) + " named '" + ref->name + "'" +
                     where);
  }
  std::vector<Item> found;
  for (const Kind k : kKinds) {
    if (auto item = catalog.find(k, text)) found.push_back(*item);
  }
  if (found.size() == 1) return found.front();
  if (found.empty()) throw InputError("no item named '" + std::string(text) + "'" + where);
  std::string which;
  for (const Item& item : found) {
    which += (which.empty() ? "" : ", ") + std::string(to_string(item.kind)) + ":" + item.name +
             " (#" + std::to_string(item.id) + ")";
  }
  throw InputError("'" + std::string(text) + "' names " + std::to_string(found.size()) +
                   " items: " + which + "; say which with KIND:NAME or the id");
}

std::filesystem::path default_catalog_dir() {
  const auto env = [](const char* name) {
    const char* v = std::getenv(name);
    return std::string(v ? v : "");
  };
  if (const std::string dir = env("TOILE_CATALOG"); !dir.empty()) return dir;
  // XDG Base Directory: a relative XDG_DATA_HOME is invalid and ignored.
  if (const std::string data = env("XDG_DATA_HOME"); !data.empty() && data.front() == '/') {
    return std::filesystem::path(data) / "toile";
  }
  if (const std::string home = env("HOME"); !home.empty()) {
    return std::filesystem::path(home) / ".local" / "share" / "toile";
  }
  throw InputError(
      "no catalog folder: set TOILE_CATALOG, XDG_DATA_HOME or HOME, or give --catalog");
}

}  // namespace toile::catalog
