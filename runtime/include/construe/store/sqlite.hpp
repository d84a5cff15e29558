// A thin wrapper over SQLite's C API: an owned connection, owned prepared statements with
// typed binding and reading, and a transaction guard. Errors are values carrying
// sqlite3_errmsg(); nothing throws.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "construe/result.hpp"

struct sqlite3;
struct sqlite3_stmt;

namespace construe::sql {

class Statement {
 public:
  Statement() = default;
  // Binding is 1-based, like SQLite's; an empty optional binds NULL.
  Statement& bind(int i, std::int64_t v);
  Statement& bind(int i, double v);
  Statement& bind(int i, std::string_view v);
  Statement& bind(int i, const char* v) { return bind(i, std::string_view(v)); }
  Statement& bind(int i, const std::optional<std::int64_t>& v);
  Statement& bind(int i, const std::optional<double>& v);
  Statement& bind_null(int i);
  // One step: true when a row is ready, false when done; an error otherwise.
  Result<bool, Error> step();
  // Steps to the end (for statements that return nothing); resets for reuse.
  Result<void, Error> run();
  // Steps through every row, handing each to `row`; stops at the first error.
  Result<void, Error> each_row(const std::function<void(const Statement&)>& row);
  void reset();

  std::int64_t integer(int col) const;
  double real(int col) const;
  std::string text(int col) const;
  bool is_null(int col) const;

  explicit operator bool() const { return stmt_ != nullptr; }

 private:
  friend class Db;
  struct Finalize {
    void operator()(sqlite3_stmt* s) const;
  };
  Statement(sqlite3* db, sqlite3_stmt* s) : db_(db), stmt_(s) {}
  sqlite3* db_ = nullptr;
  std::unique_ptr<sqlite3_stmt, Finalize> stmt_;
};

class Db {
 public:
  // Opens (creating when missing) a database file; ":memory:" for a private one.
  static Result<Db, Error> open(const std::string& path);
  // Opens an existing database for reading only: nothing is created or changed, so a store
  // on a read-only file or folder can be read. `immutable`: the file is not locked either
  // (a store whose folder cannot hold SQLite's lock files; it must not be written meanwhile).
  static Result<Db, Error> open_read_only(const std::string& path, bool immutable);
  Result<void, Error> exec(const std::string& sql);
  Result<Statement, Error> prepare(std::string_view sql);
  std::int64_t last_insert_id() const;
  std::string error() const;

 private:
  struct Close {
    void operator()(sqlite3* d) const;
  };
  std::unique_ptr<sqlite3, Close> db_;
};

// BEGIN IMMEDIATE ... COMMIT; rolled back when destroyed uncommitted.
class Transaction {
 public:
  static Result<Transaction, Error> begin(Db& db);
  Result<void, Error> commit();
  ~Transaction();
  Transaction(Transaction&& o) noexcept : db_(o.db_) { o.db_ = nullptr; }
  Transaction& operator=(Transaction&&) = delete;

 private:
  explicit Transaction(Db& db) : db_(&db) {}
  Db* db_;
};

}  // namespace construe::sql
