#pragma once
// The catalog: model photos, fabrics (image and physical properties), styles
// (pattern files) and documents (mapping documents, drape set-ups), so both
// halves of Toile pick their inputs by name. Specified in
// docs/formats/catalog.md.
//
// The interface knows nothing of the database behind it: open_catalog()
// returns the embedded SQLite catalog, and a shared backend (PostgreSQL) can
// implement the same class. Files live in a content-addressed store beside
// the database (file_store.hpp); an add writes the file first and inserts
// the row after, so a process killed in between leaves only an orphan file,
// which check(repair = true) removes.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "toile/sim/fabric_properties.hpp"

namespace toile::catalog {

enum class Kind { kPhoto, kFabric, kStyle, kDocument };

/// "photo", "fabric", "style", "document".
std::string_view to_string(Kind kind);
/// The kind named `text`; throws InputError listing the kinds.
Kind parse_kind(std::string_view text);

/// A reference to an item in place of a file: `photo:NAME`, `fabric:NAME`,
/// `style:NAME` or `document:NAME`. Returns nothing for anything else (a
/// file name, `procedural:…`, `color:…`).
struct ItemRef {
  Kind kind;
  std::string name;
};
std::optional<ItemRef> parse_item_ref(std::string_view text);

/// The physical size of one repeat of a fabric image.
struct RepeatSize {
  double width_cm = 0.0, height_cm = 0.0;
};

/// A fabric serves both halves: its image and scale for mapping, its
/// physical properties for draping.
struct FabricData {
  std::optional<double> ppcm;        ///< texels per cm of the image
  std::optional<RepeatSize> repeat;  ///< or the image's physical size (not both)
  double grain_deg = 0.0;   ///< warp direction in the image, degrees counter-clockwise from its +y
  std::string composition;  ///< fibre content, e.g. "98% cotton, 2% elastane"
  std::string procedural;   ///< a procedural spec (make_procedural_fabric) instead of an image
  FabricProperties physics = fabric_preset("cotton_shirting");  ///< `name` is not stored
};

/// A piece of a style's garment with its measurements.
struct StylePiece {
  std::string garment, piece;
  double width_cm = 0.0, height_cm = 0.0;  ///< of the outline's bounding box
  double area_cm2 = 0.0;
};

struct StyleData {
  std::string format;  ///< "cloth", "pattern-json" or "garmentcode"
  std::vector<StylePiece> pieces;
};

/// A short handle on another item.
struct ItemHandle {
  std::int64_t id = 0;
  Kind kind = Kind::kPhoto;
  std::string name;
};

/// An item a document uses, and what for ("photo", "fabric", "style").
struct DocumentInput {
  std::string role;
  ItemHandle item;
};

struct DocumentData {
  std::string type;  ///< "mapping" (a mapping document) or "drape" (a drape set-up)
  std::vector<DocumentInput> inputs;
};

/// A file in the store: named by the SHA-256 of its bytes.
struct StoredFile {
  std::string hash;  ///< 64 hexadecimal digits
  std::string ext;   ///< ".png", ".jpg", ".json", ".cloth", ".xml", …
  std::int64_t bytes = 0;
};

struct Item {
  std::int64_t id = 0;
  Kind kind = Kind::kPhoto;
  std::string name;  ///< unique among the items of its kind; [A-Za-z0-9._-], not all digits
  std::string title;
  std::vector<std::string> tags;         ///< sorted
  std::optional<StoredFile> file;        ///< none for built-in fabrics (presets, procedural)
  int width = 0, height = 0;             ///< pixels, for images; 0 otherwise
  std::string source;                    ///< the file it was added from, or "built-in"
  std::string created;                   ///< UTC, ISO 8601
  std::optional<FabricData> fabric;      ///< fabrics
  std::optional<StyleData> style;        ///< styles
  std::optional<DocumentData> document;  ///< documents
  std::vector<ItemHandle> used_by;       ///< the documents that use it
};

/// "fabric 'denim' (#12)": an item as messages name it.
std::string describe(const Item& item);

/// What an add records besides the file.
struct AddOptions {
  std::string name;   ///< empty: made from the file name (with -2, -3… when taken)
  std::string title;  ///< empty: the file name without its extension
  std::vector<std::string> tags;
  /// Called after the file is in the store and before its row is inserted:
  /// tests kill the process here to show that nothing is lost.
  std::function<void()> after_file_written;
};

struct AddResult {
  Item item;
  bool added = true;  ///< false: the same bytes were already there as this kind (nothing changed)
};

/// Which items list() returns; empty fields do not filter.
struct ListFilter {
  std::optional<Kind> kind;
  std::string tag;
};

/// What check() found, and what it repaired.
struct CheckReport {
  std::vector<std::string> database_errors;         ///< integrity and foreign-key problems
  std::vector<std::string> missing_files;           ///< items whose stored file is gone
  std::vector<std::filesystem::path> orphan_files;  ///< store files no item names
  std::vector<std::filesystem::path> temp_files;    ///< left by a write that was cut short
  std::vector<std::filesystem::path> orphan_thumbnails;
  std::vector<std::string> missing_thumbnails;  ///< items with an image but no thumbnail
  bool search_index_stale = false;              ///< the full-text index disagrees with the items
  bool repaired = false;  ///< the orphans were removed and the thumbnails made
  /// Nothing wrong (after repair: nothing that repair could not fix).
  bool clean() const;
};

/// Largest side of a thumbnail (pixels).
inline constexpr int kThumbnailSide = 256;

class Catalog {
 public:
  virtual ~Catalog() = default;

  /// The folder the catalog lives in.
  virtual const std::filesystem::path& dir() const = 0;

  /// Adds a model photo (any image toile reads). Throws InputError naming
  /// the file for a missing, truncated, oversized or undecodable image;
  /// nothing is stored then.
  virtual AddResult add_photo(const std::filesystem::path& file, const AddOptions& options) = 0;
  /// Adds a fabric image with its scale and physical properties; `fabric`'s
  /// `procedural` must be empty. Throws InputError as add_photo, and for
  /// properties out of range (validate_fabric) or both ppcm and a repeat.
  virtual AddResult add_fabric(const std::filesystem::path& file, const AddOptions& options,
                               const FabricData& fabric) = 0;
  /// Adds a procedural fabric (no file; the image is generated from the spec).
  virtual AddResult add_procedural_fabric(const AddOptions& options, const FabricData& fabric) = 0;
  /// Adds a pattern file (.cloth or pattern JSON, GarmentCode too) with its
  /// garments' pieces and measurements. Throws InputError for a bad pattern.
  virtual AddResult add_style(const std::filesystem::path& file, const AddOptions& options) = 0;
  /// Adds a mapping document (.xml) or a drape set-up (.json), linked to the
  /// catalog items it names (`photo:NAME`, `fabric:NAME`, `style:NAME`).
  /// Throws InputError for a bad document or a reference to a missing item.
  virtual AddResult add_document(const std::filesystem::path& file, const AddOptions& options) = 0;

  /// Items in id order.
  virtual std::vector<Item> list(const ListFilter& filter) const = 0;
  /// Full-text search (every word, as a prefix) over names, titles, tags and
  /// compositions, best match first. Throws InputError for text without words.
  virtual std::vector<Item> search(std::string_view text, std::optional<Kind> kind) const = 0;
  /// The item with that id, or nothing.
  virtual std::optional<Item> find(std::int64_t id) const = 0;
  /// The item of that kind and name, or nothing.
  virtual std::optional<Item> find(Kind kind, std::string_view name) const = 0;
  /// Removes an item (its tags, its links, and its file when no other item
  /// uses it). Throws InputError when a document still uses it.
  virtual void remove(std::int64_t id) = 0;

  /// The stored file of an item (it may be missing; check() says).
  virtual std::filesystem::path file_path(const StoredFile& file) const = 0;
  /// The item's thumbnail (JPEG, at most kThumbnailSide a side), made now if
  /// it is missing; empty for items without an image.
  virtual std::filesystem::path thumbnail(const Item& item) const = 0;

  /// Checks the database and the store; with `repair`, removes orphan
  /// files, stale temporary files and orphan thumbnails, rebuilds a stale
  /// search index and makes missing thumbnails.
  virtual CheckReport check(bool repair) = 0;
};

/// Opens the catalog in `dir`, creating the folder, the database (its
/// schema, and the built-in fabric presets and procedural fabrics) when
/// absent, and upgrading a catalog of an older schema in one transaction.
/// Throws InputError for a catalog of a newer schema or a file that is not a
/// catalog, OutputError when the folder cannot be written.
std::unique_ptr<Catalog> open_catalog(const std::filesystem::path& dir);

/// The item that `text` names: an id ("12"), `kind:NAME`, or a NAME that
/// one item alone has. Throws InputError saying which items match otherwise.
Item resolve_item(const Catalog& catalog, std::string_view text);

/// The catalog folder when none is given: $TOILE_CATALOG, else
/// $XDG_DATA_HOME/toile, else ~/.local/share/toile.
std::filesystem::path default_catalog_dir();

/// The current schema version (PRAGMA user_version of the database).
inline constexpr int kSchemaVersion = 2;

}  // namespace toile::catalog
