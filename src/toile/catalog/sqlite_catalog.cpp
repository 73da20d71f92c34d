// The embedded catalog: SQLite 3 in WAL mode with foreign keys on, beside
// its file store. Several processes may share it: every write is one
// BEGIN IMMEDIATE transaction (so a writer waits for the lock up front
// instead of failing when a read turns into a write), the busy timeout
// waits for the lock, and a transaction still refused after that is run
// again a few times before the user hears of it.
//
// Over 600 lines for one reason: it is one class, SqliteCatalog, whose
// operations (add, list, search, find, remove, thumbnails) share its
// connection, its prepared statements and its file store; the SQLite layer
// (sqlite_connection.hpp), the schema (sqlite_schema.cpp) and check/repair
// (sqlite_check.cpp) are apart.

#include <cctype>
#include <chrono>
#include <map>
#include <set>
#include <thread>

#include "toile/catalog/catalog.hpp"
#include "toile/catalog/file_store.hpp"
#include "toile/catalog/ingest.hpp"
#include "toile/catalog/sqlite_check.hpp"
#include "toile/catalog/sqlite_connection.hpp"
#include "toile/catalog/sqlite_schema.hpp"
#include "toile/error.hpp"
#include "toile/image/image_io.hpp"
#include "toile/mapping/procedural_fabric.hpp"

namespace fs = std::filesystem;

namespace toile::catalog {
namespace {

using sqlite::Connection;
using sqlite::Query;

constexpr const char* kSelectItem =
    "SELECT id, kind, name, title, file_hash, file_ext, file_bytes, width, height, source, "
    "created FROM items WHERE id = ?1";

// An item about to be inserted, with what its kind adds.
struct NewItem {
  Kind kind = Kind::kPhoto;
  std::string name;
  bool name_given = false;
  std::string title;
  std::vector<std::string> tags;
  std::optional<StoredFile> file;
  int width = 0, height = 0;
  std::string source;
  const FabricData* fabric = nullptr;
  const StyleData* style = nullptr;
  const DocumentRefs* document = nullptr;
};

std::string join(const std::vector<std::string>& words, const char* sep) {
  std::string out;
  for (const std::string& w : words) out += (out.empty() ? "" : sep) + w;
  return out;
}

// Every word of `text` as a quoted prefix term, so that no input is FTS5
// syntax: "den" "blu" finds "blue denim".
std::string fts_query(std::string_view text) {
  std::string query, token;
  const auto flush = [&] {
    if (token.empty()) return;
    query += (query.empty() ? "\"" : " \"") + token + "\"*";
    token.clear();
  };
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (std::isalnum(u) || u >= 0x80) {
      token += c;
    } else {
      flush();
    }
  }
  flush();
  if (query.empty()) throw InputError("search: '" + std::string(text) + "' has no words");
  return query;
}

std::string humanized(std::string name) {
  for (char& c : name) {
    if (c == '_') c = ' ';
  }
  if (!name.empty()) name[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(name[0])));
  return name;
}

class SqliteCatalog final : public Catalog {
 public:
  explicit SqliteCatalog(fs::path dir) : dir_(std::move(dir)), store_(dir_), db_(prepare_dir()) {
    open_schema();
  }

  const fs::path& dir() const override { return dir_; }

  AddResult add_photo(const fs::path& file, const AddOptions& o) override {
    cv::Mat image;
    const FileBytes bytes = read_image_file(file, image);
    NewItem item = new_item(Kind::kPhoto, file, o);
    item.width = image.cols;
    item.height = image.rows;
    return add(std::move(item), &bytes, &image, o);
  }

  AddResult add_fabric(const fs::path& file, const AddOptions& o,
                       const FabricData& fabric) override {
    if (!fabric.procedural.empty()) {
      throw InputError(file.string() + ": a fabric from a file has no procedural spec");
    }
    validate_fabric_data(fabric, file.string());
    cv::Mat image;
    const FileBytes bytes = read_image_file(file, image);
    NewItem item = new_item(Kind::kFabric, file, o);
    item.width = image.cols;
    item.height = image.rows;
    item.fabric = &fabric;
    return add(std::move(item), &bytes, &image, o);
  }

  AddResult add_procedural_fabric(const AddOptions& o, const FabricData& fabric) override {
    const std::string what = "procedural:" + fabric.procedural;
    const cv::Mat image = make_procedural_fabric(fabric.procedural).bgr;
    validate_fabric_data(fabric, what);
    NewItem item =
        new_item(Kind::kFabric, fabric.procedural.substr(0, fabric.procedural.find(':')), o);
    item.source = what;
    item.fabric = &fabric;
    return add(std::move(item), nullptr, &image, o);
  }

  AddResult add_style(const fs::path& file, const AddOptions& o) override {
    StyleData style;
    const FileBytes bytes = read_style_file(file, style);
    NewItem item = new_item(Kind::kStyle, file, o);
    item.style = &style;
    return add(std::move(item), &bytes, nullptr, o);
  }

  AddResult add_document(const fs::path& file, const AddOptions& o) override {
    DocumentRefs refs;
    const FileBytes bytes = read_document_file(file, refs);
    NewItem item = new_item(Kind::kDocument, file, o);
    item.document = &refs;
    return add(std::move(item), &bytes, nullptr, o);
  }

  std::vector<Item> list(const ListFilter& filter) const override {
    return db_.read([&] {
      Query q(db_.statement(
          "SELECT id FROM items WHERE (?1 IS NULL OR kind = ?1) AND (?2 IS NULL OR id IN "
          "(SELECT item_id FROM tags WHERE tag = ?2)) ORDER BY id"));
      if (filter.kind) q.bind(1, to_string(*filter.kind));
      if (!filter.tag.empty()) q.bind(2, normalized_tags({filter.tag}).front());
      return items(q);
    });
  }

  std::vector<Item> search(std::string_view text, std::optional<Kind> kind) const override {
    const std::string query = fts_query(text);
    return db_.read([&] {
      Query q(db_.statement(
          "SELECT i.id FROM item_search s JOIN items i ON i.id = s.rowid "
          "WHERE item_search MATCH ?1 AND (?2 IS NULL OR i.kind = ?2) ORDER BY s.rank, i.id"));
      q.bind(1, query);
      if (kind) q.bind(2, to_string(*kind));
      return items(q);
    });
  }

  std::optional<Item> find(std::int64_t id) const override {
    return db_.read([&] { return item(id); });
  }

  std::optional<Item> find(Kind kind, std::string_view name) const override {
    return db_.read([&] { return item(id_of(kind, name)); });
  }

  void remove(std::int64_t id) override {
    db_.write([&] {
      const std::optional<Item> it = item(id);
      if (!it)
        throw InputError("no item #" + std::to_string(id) + " in the catalog " + dir_.string());
      if (!it->used_by.empty()) {
        std::vector<std::string> users;
        for (const ItemHandle& u : it->used_by) {
          users.push_back("'" + u.name + "' (#" + std::to_string(u.id) + ")");
        }
        throw InputError(describe(*it) + " is used by document " + join(users, ", ") +
                         "; remove the documents first");
      }
      Query(db_.statement("DELETE FROM item_search WHERE rowid = ?1")).bind(1, id).run();
      Query(db_.statement("DELETE FROM items WHERE id = ?1")).bind(1, id).run();
      // Under the write lock, so that no add can take up the file between
      // this count and the unlink.
      if (it->file) {
        Query q(db_.statement("SELECT count(*) FROM items WHERE file_hash = ?1 AND file_ext = ?2"));
        q.bind(1, it->file->hash).bind(2, it->file->ext).step();
        if (q.int64(0) == 0) store_.remove(*it->file);
      } else if (it->fabric && !it->fabric->procedural.empty()) {
        Query q(db_.statement("SELECT count(*) FROM fabrics WHERE procedural = ?1"));
        q.bind(1, it->fabric->procedural).step();
        std::error_code ec;
        if (q.int64(0) == 0) fs::remove(store_.thumbnail_path(thumbnail_key(*it)), ec);
      }
      return 0;
    });
  }

  fs::path file_path(const StoredFile& file) const override { return store_.path(file); }

  fs::path thumbnail(const Item& item) const override {
    const std::string key = thumbnail_key(item);
    if (key.empty()) return {};
    const fs::path path = store_.thumbnail_path(key);
    std::error_code ec;
    if (!fs::exists(path, ec)) {
      store_.write_thumbnail(item.file ? load_image(store_.path(*item.file))
                                       : make_procedural_fabric(item.fabric->procedural).bgr,
                             key);
    }
    return path;
  }

  CheckReport check(bool repair) override {
    const auto body = [&] {
      CheckReport report;
      check_database(db_, report, repair);
      std::vector<Item> all;
      {
        Query q(db_.statement("SELECT id FROM items ORDER BY id"));
        all = items(q);
      }
      check_store(
          store_, all, [this](const Item& it) { thumbnail(it); }, report, repair);
      report.repaired = repair;
      return report;
    };
    // Repair holds the write lock, so that no add is between its file and its row.
    return repair ? db_.write(body) : db_.read(body);
  }

 private:
  fs::path prepare_dir() const {
    std::error_code ec;
    fs::create_directories(dir_, ec);
    if (ec)
      throw OutputError("cannot create the catalog folder " + dir_.string() + ": " + ec.message());
    return dir_ / "catalog.db";
  }

  // Creates or upgrades the schema; refuses what this version cannot read.
  void open_schema() {
    const int version = db_.pragma("PRAGMA user_version");
    check_version(version);
    db_.exec("PRAGMA foreign_keys = ON");
    {
      Query q(db_.statement("PRAGMA journal_mode = WAL"));
      if (!q.step() || q.text(0) != "wal") {
        throw OutputError(db_.where() + ": cannot use write-ahead logging");
      }
    }
    db_.exec("PRAGMA synchronous = NORMAL");  // durable at each WAL checkpoint; never torn
    if (version == kSchemaVersion) return;
    db_.write([&] {
      // Another process may have migrated it meanwhile.
      const int now = db_.pragma("PRAGMA user_version");
      check_version(now);
      const auto migrations = sqlite_migrations();
      for (int v = now; v < kSchemaVersion; ++v) {
        for (const std::string_view script : migrations[static_cast<std::size_t>(v)].scripts) {
          db_.exec(script);
        }
      }
      if (now == 0) seed();
      db_.exec("PRAGMA application_id = " + std::to_string(kApplicationId));
      db_.exec("PRAGMA user_version = " + std::to_string(kSchemaVersion));
      return 0;
    });
  }

  void check_version(int version) {
    if (version > kSchemaVersion) {
      throw InputError(db_.where() + ": the catalog has schema version " + std::to_string(version) +
                       ", newer than this toile reads (" + std::to_string(kSchemaVersion) +
                       "); use a newer toile");
    }
    const int app = db_.pragma("PRAGMA application_id");
    const bool empty = db_.pragma("SELECT count(*) FROM sqlite_master") == 0;
    if (app != kApplicationId && !(version == 0 && empty)) {
      throw InputError(db_.where() + ": an SQLite database that is not a Toile catalog");
    }
  }

  // The built-in fabrics of a new catalog: the physical presets (no image)
  // and the procedural fabrics (images generated from their spec).
  void seed() {
    static const std::map<std::string, std::string> kComposition = {{"cotton_shirting", "cotton"},
                                                                    {"denim", "cotton"},
                                                                    {"silk_charmeuse", "silk"},
                                                                    {"jersey_knit", "cotton"},
                                                                    {"wool_suiting", "wool"}};
    for (const FabricProperties& preset : fabric_presets()) {
      FabricData data;
      data.physics = preset;
      const auto c = kComposition.find(preset.name);
      if (c != kComposition.end()) data.composition = c->second;
      insert(built_in(preset.name, {"built-in", "preset"}, &data));
    }
    for (const std::string& name : procedural_fabric_names()) {
      FabricData data;
      data.procedural = name;
      insert(built_in(name, {"built-in", "procedural"}, &data));
    }
  }

  // `data` must outlive the insert.
  static NewItem built_in(const std::string& name, std::vector<std::string> tags,
                          const FabricData* data) {
    NewItem item;
    item.kind = Kind::kFabric;
    item.name = name;
    item.name_given = true;
    item.title = humanized(name);
    item.tags = std::move(tags);
    item.source = "built-in";
    item.fabric = data;
    return item;
  }

  NewItem new_item(Kind kind, const fs::path& file, const AddOptions& o) const {
    NewItem item;
    item.kind = kind;
    item.name_given = !o.name.empty();
    item.name = item.name_given ? o.name : name_from_file(file, kind);
    validate_name(item.name);
    item.title = o.title.empty() ? file.stem().string() : o.title;
    if (item.title.size() > 1000) throw InputError("title: at most 1000 characters");
    item.tags = normalized_tags(o.tags);
    std::error_code ec;
    const fs::path absolute = fs::absolute(file, ec);
    item.source = (ec ? file : absolute).lexically_normal().string();
    return item;
  }

  // File first, row second: a process killed in between leaves an orphan
  // file (and thumbnail) for check --repair, never a row without its file.
  AddResult add(NewItem item, const FileBytes* bytes, const cv::Mat* image, const AddOptions& o) {
    if (bytes) item.file = FileStore::describe(bytes->bytes, bytes->ext);
    // Refusals before anything is written, so that they leave no file.
    if (auto existing = db_.read([&] { return preflight(item); })) {
      store_.ensure(*item.file, bytes->bytes);  // brings back a file that was lost
      return {*existing, false};
    }
    if (bytes) store_.ensure(*item.file, bytes->bytes);
    if (image) {
      const std::string key =
          item.file ? item.file->hash : procedural_thumbnail_key(item.fabric->procedural);
      std::error_code ec;
      if (!fs::exists(store_.thumbnail_path(key), ec)) store_.write_thumbnail(*image, key);
    }
    if (o.after_file_written) o.after_file_written();
    return db_.write([&] {
      if (auto existing = duplicate(item)) return AddResult{*existing, false};
      // A remove or a repair may have taken the file since it was written.
      if (bytes) store_.ensure(*item.file, bytes->bytes);
      return AddResult{*this->item(insert(item)), true};
    });
  }

  // The item of the same kind with the same bytes, which an add returns.
  std::optional<Item> duplicate(const NewItem& item) const {
    if (!item.file) return std::nullopt;
    Query q(
        db_.statement("SELECT id FROM items WHERE kind = ?1 AND file_hash = ?2 AND file_ext = ?3"));
    q.bind(1, to_string(item.kind)).bind(2, item.file->hash).bind(3, item.file->ext);
    return q.step() ? this->item(q.int64(0)) : std::nullopt;
  }

  // A duplicate to return, or nothing; throws for a taken name or a
  // missing reference.
  std::optional<Item> preflight(const NewItem& item) const {
    if (auto existing = duplicate(item)) return existing;
    free_name(item);
    document_inputs(item);
    return std::nullopt;
  }

  std::int64_t id_of(Kind kind, std::string_view name) const {
    Query q(db_.statement("SELECT id FROM items WHERE kind = ?1 AND name = ?2"));
    q.bind(1, to_string(kind)).bind(2, name);
    return q.step() ? q.int64(0) : 0;
  }

  std::string free_name(const NewItem& item) const {
    if (const std::int64_t taken = id_of(item.kind, item.name); taken != 0) {
      if (item.name_given) {
        throw InputError(std::string(to_string(item.kind)) + " name '" + item.name +
                         "' is taken (#" + std::to_string(taken) + "); choose another");
      }
      for (int n = 2;; ++n) {
        const std::string candidate = item.name + "-" + std::to_string(n);
        if (id_of(item.kind, candidate) == 0) return candidate;
      }
    }
    return item.name;
  }

  // A document's references as (role, item id); throws for a missing item.
  std::vector<std::pair<std::string, std::int64_t>> document_inputs(const NewItem& item) const {
    std::vector<std::pair<std::string, std::int64_t>> inputs;
    if (!item.document) return inputs;
    for (const auto& [role, ref] : item.document->refs) {
      const std::int64_t input = id_of(ref.kind, ref.name);
      if (input == 0) {
        throw InputError(item.source + ": " + std::string(to_string(ref.kind)) + ":" + ref.name +
                         " is not in the catalog " + dir_.string());
      }
      inputs.emplace_back(role, input);
    }
    return inputs;
  }

  // Inserts the rows of a new item; the caller holds a write transaction.
  std::int64_t insert(const NewItem& item) {
    const std::string name = free_name(item);
    const auto inputs = document_inputs(item);
    Query q(db_.statement(
        "INSERT INTO items (kind, name, title, file_hash, file_ext, file_bytes, width, height, "
        "source) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9)"));
    q.bind(1, to_string(item.kind)).bind(2, name).bind(3, item.title);
    if (item.file) {
      q.bind(4, item.file->hash).bind(5, item.file->ext).bind(6, item.file->bytes);
    }
    q.bind(7, std::int64_t{item.width}).bind(8, std::int64_t{item.height}).bind(9, item.source);
    q.run();
    const std::int64_t id = last_insert_id();
    for (const std::string& tag : item.tags) {
      Query(db_.statement("INSERT INTO tags (item_id, tag) VALUES (?1, ?2)"))
          .bind(1, id)
          .bind(2, tag)
          .run();
    }
    if (item.fabric) insert_fabric(id, *item.fabric);
    if (item.style) {
      Query(db_.statement("INSERT INTO styles (item_id, format) VALUES (?1, ?2)"))
          .bind(1, id)
          .bind(2, item.style->format)
          .run();
      std::int64_t ordinal = 0;
      for (const StylePiece& p : item.style->pieces) {
        Query(db_.statement("INSERT INTO style_pieces (item_id, ordinal, garment, piece, width_cm, "
                            "height_cm, area_cm2) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7)"))
            .bind(1, id)
            .bind(2, ordinal++)
            .bind(3, p.garment)
            .bind(4, p.piece)
            .bind(5, p.width_cm)
            .bind(6, p.height_cm)
            .bind(7, p.area_cm2)
            .run();
      }
    }
    if (item.document) {
      Query(db_.statement("INSERT INTO documents (item_id, type) VALUES (?1, ?2)"))
          .bind(1, id)
          .bind(2, item.document->type)
          .run();
      for (const auto& [role, input] : inputs) {
        Query(db_.statement("INSERT OR IGNORE INTO document_inputs (document_id, input_id, role) "
                            "VALUES (?1, ?2, ?3)"))
            .bind(1, id)
            .bind(2, input)
            .bind(3, role)
            .run();
      }
    }
    Query(db_.statement("INSERT INTO item_search (rowid, name, title, tags, composition) "
                        "VALUES (?1, ?2, ?3, ?4, ?5)"))
        .bind(1, id)
        .bind(2, name)
        .bind(3, item.title)
        .bind(4, join(item.tags, " "))
        .bind(5, item.fabric ? std::string_view(item.fabric->composition) : std::string_view())
        .run();
    return id;
  }

  void insert_fabric(std::int64_t id, const FabricData& f) {
    Query q(db_.statement(
        "INSERT INTO fabrics (item_id, procedural, ppcm, repeat_width_cm, repeat_height_cm, "
        "grain_deg, composition, areal_density, stretch_warp, stretch_weft, shear, bending, "
        "damping, friction, thickness) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, "
        "?12, ?13, ?14, ?15)"));
    q.bind(1, id).bind(2, f.procedural).bind(3, f.ppcm);
    if (f.repeat) q.bind(4, f.repeat->width_cm).bind(5, f.repeat->height_cm);
    const FabricProperties& p = f.physics;
    q.bind(6, f.grain_deg).bind(7, f.composition).bind(8, p.areal_density);
    q.bind(9, p.stretch_warp).bind(10, p.stretch_weft).bind(11, p.shear).bind(12, p.bending);
    q.bind(13, p.damping).bind(14, p.friction).bind(15, p.thickness);
    q.run();
  }

  std::int64_t last_insert_id() const {
    Query q(db_.statement("SELECT last_insert_rowid()"));
    q.step();
    return q.int64(0);
  }

  std::vector<Item> items(Query& ids) const {
    std::vector<std::int64_t> found;
    while (ids.step()) found.push_back(ids.int64(0));
    std::vector<Item> out;
    for (const std::int64_t id : found) out.push_back(*item(id));
    return out;
  }

  // The item with its details; the caller holds a transaction.
  std::optional<Item> item(std::int64_t id) const {
    Item it;
    {
      Query q(db_.statement(kSelectItem));
      q.bind(1, id);
      if (!q.step()) return std::nullopt;
      it.id = q.int64(0);
      it.kind = parse_kind(q.text(1));
      it.name = q.text(2);
      it.title = q.text(3);
      if (!q.null(4)) it.file = StoredFile{q.text(4), q.text(5), q.int64(6)};
      it.width = q.integer(7);
      it.height = q.integer(8);
      it.source = q.text(9);
      it.created = q.text(10);
    }
    {
      Query q(db_.statement("SELECT tag FROM tags WHERE item_id = ?1 ORDER BY tag"));
      q.bind(1, id);
      while (q.step()) it.tags.push_back(q.text(0));
    }
    if (it.kind == Kind::kFabric) it.fabric = fabric(id, it.name);
    if (it.kind == Kind::kStyle) it.style = style(id);
    if (it.kind == Kind::kDocument) it.document = document(id);
    Query q(
        db_.statement("SELECT DISTINCT i.id, i.kind, i.name FROM document_inputs d "
                      "JOIN items i ON i.id = d.document_id WHERE d.input_id = ?1 ORDER BY i.id"));
    q.bind(1, id);
    while (q.step()) it.used_by.push_back({q.int64(0), parse_kind(q.text(1)), q.text(2)});
    return it;
  }

  FabricData fabric(std::int64_t id, const std::string& name) const {
    Query q(db_.statement(
        "SELECT procedural, ppcm, repeat_width_cm, repeat_height_cm, grain_deg, composition, "
        "areal_density, stretch_warp, stretch_weft, shear, bending, damping, friction, "
        "thickness FROM fabrics WHERE item_id = ?1"));
    q.bind(1, id);
    FabricData f;
    if (!q.step()) return f;
    f.procedural = q.text(0);
    f.ppcm = q.optional_real(1);
    if (!q.null(2)) f.repeat = RepeatSize{q.real(2), q.real(3)};
    f.grain_deg = q.real(4);
    f.composition = q.text(5);
    f.physics = {.name = name,
                 .areal_density = q.real(6),
                 .stretch_warp = q.real(7),
                 .stretch_weft = q.real(8),
                 .shear = q.real(9),
                 .bending = q.real(10),
                 .damping = q.real(11),
                 .friction = q.real(12),
                 .thickness = q.real(13)};
    return f;
  }

  // The first column of the first row of `sql` for item `id`, or "".
  std::string first_text(const char* sql, std::int64_t id) const {
    Query q(db_.statement(sql));
    q.bind(1, id);
    return q.step() ? q.text(0) : std::string();
  }

  StyleData style(std::int64_t id) const {
    StyleData s;
    s.format = first_text("SELECT format FROM styles WHERE item_id = ?1", id);
    Query q(
        db_.statement("SELECT garment, piece, width_cm, height_cm, area_cm2 FROM style_pieces "
                      "WHERE item_id = ?1 ORDER BY ordinal"));
    q.bind(1, id);
    while (q.step()) s.pieces.push_back({q.text(0), q.text(1), q.real(2), q.real(3), q.real(4)});
    return s;
  }

  DocumentData document(std::int64_t id) const {
    DocumentData d;
    d.type = first_text("SELECT type FROM documents WHERE item_id = ?1", id);
    Query q(db_.statement(
        "SELECT d.role, i.id, i.kind, i.name FROM document_inputs d "
        "JOIN items i ON i.id = d.input_id WHERE d.document_id = ?1 ORDER BY d.role, i.id"));
    q.bind(1, id);
    while (q.step())
      d.inputs.push_back({q.text(0), {q.int64(1), parse_kind(q.text(2)), q.text(3)}});
    return d;
  }

  fs::path dir_;
  FileStore store_;
  mutable Connection db_;
};

}  // namespace

std::unique_ptr<Catalog> open_catalog(const fs::path& dir) {
  return std::make_unique<SqliteCatalog>(dir);
}

}  // namespace toile::catalog
