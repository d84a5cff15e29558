#include "construe/store/sqlite.hpp"

#include <sqlite3.h>

#include <cstdio>

namespace construe::sql {

void Statement::Finalize::operator()(sqlite3_stmt* s) const {
  sqlite3_finalize(s);
}
void Db::Close::operator()(sqlite3* d) const {
  sqlite3_close(d);
}

Statement& Statement::bind(int i, std::int64_t v) {
  sqlite3_bind_int64(stmt_.get(), i, v);
  return *this;
}

Statement& Statement::bind(int i, double v) {
  sqlite3_bind_double(stmt_.get(), i, v);
  return *this;
}

Statement& Statement::bind(int i, std::string_view v) {
  sqlite3_bind_text(stmt_.get(), i, v.data(), static_cast<int>(v.size()), SQLITE_TRANSIENT);
  return *this;
}

Statement& Statement::bind(int i, const std::optional<std::int64_t>& v) {
  return v ? bind(i, *v) : bind_null(i);
}

Statement& Statement::bind(int i, const std::optional<double>& v) {
  return v ? bind(i, *v) : bind_null(i);
}

Statement& Statement::bind_null(int i) {
  sqlite3_bind_null(stmt_.get(), i);
  return *this;
}

Result<bool, Error> Statement::step() {
  int rc = sqlite3_step(stmt_.get());
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  return Error{std::string("sqlite: ") + sqlite3_errmsg(db_)};
}

Result<void, Error> Statement::run() {
  for (;;) {
    auto r = step();
    if (!r) {
      reset();
      return r.error();
    }
    if (!r.value()) break;
  }
  reset();
  return boost::outcome_v2::success();
}

Result<void, Error> Statement::each_row(const std::function<void(const Statement&)>& row) {
  for (;;) {
    auto r = step();
    if (!r) return r.error();
    if (!r.value()) return boost::outcome_v2::success();
    row(*this);
  }
}

void Statement::reset() {
  sqlite3_reset(stmt_.get());
  sqlite3_clear_bindings(stmt_.get());
}

std::int64_t Statement::integer(int col) const {
  return sqlite3_column_int64(stmt_.get(), col);
}
double Statement::real(int col) const {
  return sqlite3_column_double(stmt_.get(), col);
}
bool Statement::is_null(int col) const {
  return sqlite3_column_type(stmt_.get(), col) == SQLITE_NULL;
}

std::string Statement::text(int col) const {
  const unsigned char* p = sqlite3_column_text(stmt_.get(), col);
  if (!p) return {};
  return std::string(reinterpret_cast<const char*>(p),
                     static_cast<std::size_t>(sqlite3_column_bytes(stmt_.get(), col)));
}

Result<Db, Error> Db::open(const std::string& path) {
  sqlite3* raw = nullptr;
  int rc = sqlite3_open_v2(path.c_str(), &raw, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr);
  Db db;
  db.db_.reset(raw);  // closed even when opening failed
  if (rc != SQLITE_OK) return Error{"cannot open the database " + path + ": " + db.error()};
  // Another process (a second `ecg eval`, `ecg compare`) may hold the lock briefly.
  sqlite3_busy_timeout(raw, 10000);
  return db;
}

Result<Db, Error> Db::open_read_only(const std::string& path, bool immutable) {
  // A URI, so that the immutable parameter can be given; the path's own characters are
  // percent-escaped where the URI syntax would read them.
  std::string uri = "file:";
  for (const char c : path) {
    if (c == '%' || c == '?' || c == '#') {
      char hex[4];
      std::snprintf(hex, sizeof hex, "%%%02X",
                    static_cast<unsigned>(static_cast<unsigned char>(c)));
      uri += hex;
    } else {
      uri += c;
    }
  }
  uri += "?mode=ro";
  if (immutable) uri += "&immutable=1";
  sqlite3* raw = nullptr;
  int rc = sqlite3_open_v2(uri.c_str(), &raw, SQLITE_OPEN_READONLY | SQLITE_OPEN_URI, nullptr);
  Db db;
  db.db_.reset(raw);
  if (rc != SQLITE_OK) return Error{"cannot open the database " + path + ": " + db.error()};
  sqlite3_busy_timeout(raw, 10000);
  return db;
}

Result<void, Error> Db::exec(const std::string& sql) {
  char* message = nullptr;
  if (sqlite3_exec(db_.get(), sql.c_str(), nullptr, nullptr, &message) != SQLITE_OK) {
    std::string why = message ? message : error();
    sqlite3_free(message);
    return Error{"sqlite: " + why};
  }
  return boost::outcome_v2::success();
}

Result<Statement, Error> Db::prepare(std::string_view sql) {
  sqlite3_stmt* s = nullptr;
  if (sqlite3_prepare_v2(db_.get(), sql.data(), static_cast<int>(sql.size()), &s, nullptr) !=
      SQLITE_OK) {
    return Error{"sqlite: " + error() + " in: " + std::string(sql)};
  }
  return Statement(db_.get(), s);
}

std::int64_t Db::last_insert_id() const {
  return sqlite3_last_insert_rowid(db_.get());
}
std::string Db::error() const {
  return db_ ? sqlite3_errmsg(db_.get()) : "out of memory";
}

Result<Transaction, Error> Transaction::begin(Db& db) {
  auto r = db.exec("BEGIN IMMEDIATE");
  if (!r) return r.error();
  return Transaction(db);
}

Result<void, Error> Transaction::commit() {
  Db* db = db_;
  db_ = nullptr;
  return db->exec("COMMIT");
}

Transaction::~Transaction() {
  if (db_) (void)db_->exec("ROLLBACK");
}

}  // namespace construe::sql
