#pragma once
// A thin C++ layer over SQLite 3 for the catalog: a connection with its
// prepared statements kept for its life, one-use queries that reset their
// statement (so that none holds a lock), and transactions that are run again
// while another process holds the database. Errors become Toile's: a busy
// database after every attempt and a failed write are OutputErrors, a file
// that is no catalog or a damaged one an InputError.

#include <sqlite3.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <thread>

#include "toile/error.hpp"

namespace toile::catalog::sqlite {

constexpr int kBusyTimeoutMs = 5000;
// Attempts of a transaction refused for a busy database, after the busy
// timeout each: about half a minute in all.
constexpr int kBusyAttempts = 6;
// The database was locked for longer than the busy timeout.
struct Busy : std::runtime_error {
  using std::runtime_error::runtime_error;
};

[[noreturn]] inline void raise(sqlite3* db, int rc, const std::string& where) {
  const std::string message = where + ": " + sqlite3_errmsg(db);
  switch (rc & 0xff) {
    case SQLITE_BUSY:
    case SQLITE_LOCKED:
      throw Busy(message);
    case SQLITE_NOTADB:
    case SQLITE_CORRUPT:
      throw InputError(where + ": not a Toile catalog, or a damaged one (" + sqlite3_errmsg(db) +
                       ")");
    default:
      throw OutputError(message);
  }
}

// A prepared statement, kept for the connection's life.
class Statement {
 public:
  Statement(sqlite3* db, const char* sql, const std::string& where) : db_(db), where_(where) {
    const int rc = sqlite3_prepare_v3(db, sql, -1, SQLITE_PREPARE_PERSISTENT, &stmt_, nullptr);
    if (rc != SQLITE_OK) raise(db, rc, where);
  }
  ~Statement() { sqlite3_finalize(stmt_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  sqlite3* db() const { return db_; }
  sqlite3_stmt* get() const { return stmt_; }
  const std::string& where() const { return where_; }

 private:
  sqlite3* db_;
  sqlite3_stmt* stmt_ = nullptr;
  const std::string& where_;
};

// One use of a statement: bind, step, read columns; reset on destruction so
// that it holds no lock.
class Query {
 public:
  explicit Query(Statement& s) : s_(s) {}
  ~Query() {
    sqlite3_reset(s_.get());
    sqlite3_clear_bindings(s_.get());
  }
  Query(const Query&) = delete;
  Query& operator=(const Query&) = delete;

  Query& bind(int i, std::int64_t v) { return check(sqlite3_bind_int64(s_.get(), i, v)); }
  Query& bind(int i, double v) { return check(sqlite3_bind_double(s_.get(), i, v)); }
  Query& bind(int i, std::string_view v) {
    return check(
        sqlite3_bind_text(s_.get(), i, v.data(), static_cast<int>(v.size()), SQLITE_TRANSIENT));
  }
  Query& bind(int i, std::optional<double> v) {
    return v ? bind(i, *v) : check(sqlite3_bind_null(s_.get(), i));
  }
  Query& bind_null(int i) { return check(sqlite3_bind_null(s_.get(), i)); }

  /// True while there is a row.
  bool step() {
    const int rc = sqlite3_step(s_.get());
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    raise(s_.db(), rc, s_.where());
  }
  void run() {
    while (step()) {
    }
  }

  bool null(int col) const { return sqlite3_column_type(s_.get(), col) == SQLITE_NULL; }
  std::int64_t int64(int col) const { return sqlite3_column_int64(s_.get(), col); }
  int integer(int col) const { return sqlite3_column_int(s_.get(), col); }
  double real(int col) const { return sqlite3_column_double(s_.get(), col); }
  std::optional<double> optional_real(int col) const {
    return null(col) ? std::nullopt : std::optional<double>(real(col));
  }
  std::string text(int col) const {
    const auto* p = sqlite3_column_text(s_.get(), col);
    return p ? std::string(reinterpret_cast<const char*>(p),
                           static_cast<std::size_t>(sqlite3_column_bytes(s_.get(), col)))
             : std::string();
  }

 private:
  Query& check(int rc) {
    if (rc != SQLITE_OK) raise(s_.db(), rc, s_.where());
    return *this;
  }
  Statement& s_;
};

class Connection {
 public:
  explicit Connection(const std::filesystem::path& file) : where_(file.string()) {
    const int rc =
        sqlite3_open_v2(file.c_str(), &db_, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr);
    if (rc != SQLITE_OK) {
      const std::string message = db_ ? sqlite3_errmsg(db_) : "out of memory";
      sqlite3_close(db_);
      throw OutputError("cannot open " + where_ + ": " + message);
    }
    sqlite3_extended_result_codes(db_, 1);
    sqlite3_busy_timeout(db_, kBusyTimeoutMs);
  }
  ~Connection() {
    statements_.clear();
    sqlite3_close(db_);
  }
  Connection(const Connection&) = delete;
  Connection& operator=(const Connection&) = delete;

  const std::string& where() const { return where_; }

  void exec(std::string_view sql) {
    const std::string text(sql);
    char* error = nullptr;
    const int rc = sqlite3_exec(db_, text.c_str(), nullptr, nullptr, &error);
    sqlite3_free(error);
    if (rc != SQLITE_OK) raise(db_, rc, where_);
  }

  /// The statement for `sql` (a string literal: its address is the key).
  Statement& statement(const char* sql) {
    auto& s = statements_[sql];
    if (!s) s = std::make_unique<Statement>(db_, sql, where_);
    return *s;
  }

  int pragma(const char* sql) {
    Query q(statement(sql));
    return q.step() ? q.integer(0) : 0;
  }

  /// Runs `f` in a write transaction, again when the database stays busy.
  template <class F>
  auto write(F&& f) {
    return transaction("BEGIN IMMEDIATE", f);
  }
  /// Runs `f` in a read transaction (one snapshot for all its queries).
  template <class F>
  auto read(F&& f) {
    return transaction("BEGIN", f);
  }

 private:
  template <class F>
  auto transaction(const char* begin, F& f) {
    for (int attempt = 1;; ++attempt) {
      try {
        exec(begin);
        try {
          auto result = f();
          exec("COMMIT");
          return result;
        } catch (...) {
          sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
          throw;
        }
      } catch (const Busy&) {
        if (attempt == kBusyAttempts) {
          throw OutputError(where_ + ": the catalog stayed locked by another process for " +
                            std::to_string(kBusyAttempts * kBusyTimeoutMs / 1000) +
                            " s; try again");
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(50 * attempt));
      }
    }
  }

  std::string where_;
  sqlite3* db_ = nullptr;
  std::map<const char*, std::unique_ptr<Statement>> statements_;
};

}  // namespace toile::catalog::sqlite
