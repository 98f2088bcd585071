#include "stwo/service/store.hpp"

#include <sqlite3.h>

#include <stdexcept>

#include "stwo/model/scenario.hpp"

namespace stwo::service {

namespace {

// A prepared statement, finalised on every path out.
class Statement {
 public:
  Statement(sqlite3* db, const char* sql, const std::string& path) : db_(db), path_(path) {
    if (sqlite3_prepare_v2(db, sql, -1, &stmt_, nullptr) != SQLITE_OK) fail("prepare");
  }
  ~Statement() { sqlite3_finalize(stmt_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;
  Statement& bind(int i, const std::string& text) {
    if (sqlite3_bind_text(stmt_, i, text.data(), static_cast<int>(text.size()), SQLITE_TRANSIENT) != SQLITE_OK)
      fail("bind");
    return *this;
  }
  Statement& bind(int i, std::int64_t v) {
    if (sqlite3_bind_int64(stmt_, i, v) != SQLITE_OK) fail("bind");
    return *this;
  }
  // True while a row is available.
  bool step() {
    const int rc = sqlite3_step(stmt_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    fail("step");
  }
  std::string text(int col) const {
    const auto* p = reinterpret_cast<const char*>(sqlite3_column_text(stmt_, col));
    return p ? std::string(p, static_cast<std::size_t>(sqlite3_column_bytes(stmt_, col))) : std::string();
  }
  std::int64_t integer(int col) const { return sqlite3_column_int64(stmt_, col); }

 private:
  [[noreturn]] void fail(const char* what) const {
    throw std::runtime_error(path_ + ": SQLite " + what + " failed: " + sqlite3_errmsg(db_));
  }
  sqlite3* db_;
  const std::string& path_;
  sqlite3_stmt* stmt_ = nullptr;
};

}  // namespace

Store::Store(const std::string& path) : path_(path) {
  if (sqlite3_open_v2(path.c_str(), &db_, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_FULLMUTEX,
                      nullptr) != SQLITE_OK) {
    const std::string why = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    throw InputError("--db " + path + ": cannot open (" + why + ")");
  }
  try {
    // Exclusive: the lock is taken by the first transaction below and kept until
    // close (released by the kernel when the process dies), so two services
    // never share one load state.
    exec("PRAGMA locking_mode=EXCLUSIVE");
    {
      Statement wal(db_, "PRAGMA journal_mode=WAL", path_);
      if (!wal.step() || wal.text(0) != "wal") throw std::runtime_error("journal_mode WAL refused");
    }
    exec("PRAGMA synchronous=FULL");
    exec("PRAGMA foreign_keys=ON");
    if (sqlite3_exec(db_, "BEGIN EXCLUSIVE", nullptr, nullptr, nullptr) != SQLITE_OK) {
      if (sqlite3_errcode(db_) == SQLITE_BUSY || sqlite3_errcode(db_) == SQLITE_LOCKED)
        throw InputError("--db " + path + ": in use by another process (another stwo serve?)");
      throw std::runtime_error(sqlite3_errmsg(db_));
    }
    exec("CREATE TABLE IF NOT EXISTS meta (key TEXT PRIMARY KEY, value TEXT NOT NULL)");
    exec(
        "CREATE TABLE IF NOT EXISTS events (seq INTEGER PRIMARY KEY AUTOINCREMENT, "
        "kind TEXT NOT NULL CHECK (kind IN ('book', 'cancel')), flight_id TEXT NOT NULL, flight TEXT)");
    exec("CREATE UNIQUE INDEX IF NOT EXISTS one_booking ON events (flight_id) WHERE kind = 'book'");
    exec("CREATE UNIQUE INDEX IF NOT EXISTS one_cancel ON events (flight_id) WHERE kind = 'cancel'");
    exec(
        "CREATE TABLE IF NOT EXISTS idempotency (key TEXT PRIMARY KEY, body TEXT NOT NULL, "
        "status INTEGER NOT NULL, reply TEXT NOT NULL)");
    exec("COMMIT");
  } catch (const InputError&) {
    sqlite3_close(db_);
    db_ = nullptr;
    throw;
  } catch (const std::exception& e) {
    sqlite3_close(db_);
    db_ = nullptr;
    throw InputError("--db " + path + ": not a usable SQLite file (" + e.what() + ")");
  }
}

Store::~Store() {
  if (db_) sqlite3_close(db_);
}

void Store::exec(const char* sql) const {
  char* err = nullptr;
  if (sqlite3_exec(db_, sql, nullptr, nullptr, &err) != SQLITE_OK) {
    const std::string why = err ? err : sqlite3_errmsg(db_);
    sqlite3_free(err);
    throw std::runtime_error(path_ + ": SQLite: " + why);
  }
}

std::optional<Store::Meta> Store::meta() const {
  Statement q(db_, "SELECT key, value FROM meta", path_);
  Meta m;
  int found = 0;
  while (q.step()) {
    if (q.text(0) == "scenario") m.scenario_json = q.text(1), ++found;
    if (q.text(0) == "method") m.method = q.text(1), ++found;
  }
  if (found == 0) return std::nullopt;
  if (found != 2) throw InputError("--db " + path_ + ": the file lacks its scenario or method");
  return m;
}

void Store::init(const Meta& meta) {
  exec("BEGIN IMMEDIATE");
  try {
    Statement(db_, "INSERT INTO meta (key, value) VALUES ('schema', 'stwo.service/1')", path_).step();
    Statement(db_, "INSERT INTO meta (key, value) VALUES ('scenario', ?1)", path_).bind(1, meta.scenario_json).step();
    Statement(db_, "INSERT INTO meta (key, value) VALUES ('method', ?1)", path_).bind(1, meta.method).step();
    exec("COMMIT");
  } catch (...) {
    sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
}

std::vector<Store::Event> Store::events() const {
  Statement q(db_, "SELECT seq, kind, flight_id, flight FROM events ORDER BY seq", path_);
  std::vector<Event> out;
  while (q.step()) out.push_back({q.integer(0), q.text(1) == "book", q.text(2), q.text(3)});
  return out;
}

std::optional<Store::Idempotent> Store::idempotent(const std::string& key) const {
  Statement q(db_, "SELECT body, status, reply FROM idempotency WHERE key = ?1", path_);
  q.bind(1, key);
  if (!q.step()) return std::nullopt;
  return Idempotent{q.text(0), static_cast<int>(q.integer(1)), q.text(2)};
}

void Store::book(const std::vector<Booking>& bookings) {
  exec("BEGIN IMMEDIATE");
  try {
    for (const Booking& b : bookings) {
      Statement(db_, "INSERT INTO events (kind, flight_id, flight) VALUES ('book', ?1, ?2)", path_)
          .bind(1, b.flight_id)
          .bind(2, b.flight_json)
          .step();
      if (!b.key.empty())
        Statement(db_, "INSERT INTO idempotency (key, body, status, reply) VALUES (?1, ?2, ?3, ?4)", path_)
            .bind(1, b.key)
            .bind(2, b.reply.body)
            .bind(3, static_cast<std::int64_t>(b.reply.status))
            .bind(4, b.reply.reply)
            .step();
    }
    exec("COMMIT");
  } catch (...) {
    sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
}

void Store::cancel(const std::string& flight_id) {
  exec("BEGIN IMMEDIATE");
  try {
    Statement(db_, "INSERT INTO events (kind, flight_id) VALUES ('cancel', ?1)", path_).bind(1, flight_id).step();
    exec("COMMIT");
  } catch (...) {
    sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
}

}  // namespace stwo::service
