#include "swimbench/bench/trial/trial_store.hpp"

#include <sqlite3.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>

namespace swimbench::bench {
namespace {

using Statement = std::unique_ptr<sqlite3_stmt, int (*)(sqlite3_stmt*)>;

Statement prepare(sqlite3* db, const char* sql, const std::string& path) {
  sqlite3_stmt* s = nullptr;
  if (sqlite3_prepare_v2(db, sql, -1, &s, nullptr) != SQLITE_OK)
    throw TrialStoreError(path + ": " + sqlite3_errmsg(db));
  return Statement(s, sqlite3_finalize);
}

// SQLite stores NaN as NULL; read it back as NaN, not as zero.
double column_double(sqlite3_stmt* s, int i) {
  return sqlite3_column_type(s, i) == SQLITE_NULL ? std::nan("") : sqlite3_column_double(s, i);
}

std::string column_text(sqlite3_stmt* s, int i) {
  const unsigned char* t = sqlite3_column_text(s, i);
  return t ? reinterpret_cast<const char*>(t) : "";
}

}  // namespace

TrialStore::TrialStore(const std::string& path) : path_(path) {
  if (sqlite3_open_v2(path.c_str(), &db_, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr) !=
      SQLITE_OK) {
    const std::string why = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    throw TrialStoreError(path + ": cannot open the trial store (" + why + ")");
  }
  sqlite3_busy_timeout(db_, 2000);
  try {
    exec("PRAGMA journal_mode=WAL");
    exec("PRAGMA synchronous=FULL");
    exec(
        "CREATE TABLE IF NOT EXISTS meta (key TEXT PRIMARY KEY, value TEXT NOT NULL);"
        "CREATE TABLE IF NOT EXISTS trials ("
        " trial INTEGER PRIMARY KEY, kind TEXT NOT NULL, parameters TEXT NOT NULL,"
        " started REAL, finished REAL, valid INTEGER NOT NULL, reason TEXT NOT NULL,"
        " displacement REAL, cost REAL, efficiency REAL, truth_displacement REAL,"
        " predicted REAL, details TEXT NOT NULL DEFAULT '{}')");
  } catch (...) {
    sqlite3_close(db_);
    throw;
  }
}

bool TrialStore::exists(const std::string& path) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  // Absent, as std::filesystem::exists has it; any other failure (a name too long, no
  // permission) is the operator's to see, not a store quietly missing.
  if (ec == std::errc::no_such_file_or_directory || ec == std::errc::not_a_directory) return false;
  if (ec) throw std::filesystem::filesystem_error("trial store", path, ec);
  return size > 0;
}

TrialStore TrialStore::read_only(const std::string& path) {
  return TrialStore(path, ReadOnly{});
}

namespace {
// A file: URI for SQLite, with the characters a URI path cannot carry escaped.
std::string sqlite_uri(const std::string& path, const char* query) {
  static const char* hex = "0123456789ABCDEF";
  std::string uri = "file:";
  for (const unsigned char c : path) {
    if (c == '%' || c == '?' || c == '#' || c < 0x21 || c > 0x7e) {
      uri += '%';
      uri += hex[c >> 4];
      uri += hex[c & 15];
    } else {
      uri += static_cast<char>(c);
    }
  }
  return uri + query;
}
}  // namespace

// Read-only first as SQLite usually does it (it sees a live writer's latest commit); a store in
// WAL mode inside a directory nobody may write needs `immutable`, which a finished experiment is.
TrialStore::TrialStore(const std::string& path, ReadOnly) : path_(path) {
  for (const char* query : {"?mode=ro", "?immutable=1"}) {
    const int flags = SQLITE_OPEN_READONLY | SQLITE_OPEN_URI;
    if (sqlite3_open_v2(sqlite_uri(path, query).c_str(), &db_, flags, nullptr) == SQLITE_OK &&
        sqlite3_exec(db_, "SELECT count(*) FROM trials", nullptr, nullptr, nullptr) == SQLITE_OK) {
      sqlite3_busy_timeout(db_, 2000);
      return;
    }
    const std::string why = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    if (std::string(query) == "?immutable=1")
      throw TrialStoreError(path + ": cannot open the trial store for reading (" + why + ")");
  }
}

TrialStore::~TrialStore() {
  sqlite3_close(db_);
}

void TrialStore::exec(const char* sql) {
  char* err = nullptr;
  if (sqlite3_exec(db_, sql, nullptr, nullptr, &err) != SQLITE_OK) {
    const std::string why = err ? err : sqlite3_errmsg(db_);
    sqlite3_free(err);
    throw TrialStoreError(path_ + ": " + why);
  }
}

void TrialStore::set_meta(const std::string& key, const std::string& value) {
  auto s = prepare(db_, "INSERT OR REPLACE INTO meta (key, value) VALUES (?, ?)", path_);
  sqlite3_bind_text(s.get(), 1, key.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_text(s.get(), 2, value.c_str(), -1, SQLITE_TRANSIENT);
  if (sqlite3_step(s.get()) != SQLITE_DONE)
    throw TrialStoreError(path_ + ": " + sqlite3_errmsg(db_));
}

std::optional<std::string> TrialStore::meta(const std::string& key) const {
  auto s = prepare(db_, "SELECT value FROM meta WHERE key = ?", path_);
  sqlite3_bind_text(s.get(), 1, key.c_str(), -1, SQLITE_TRANSIENT);
  if (sqlite3_step(s.get()) != SQLITE_ROW) return std::nullopt;
  return column_text(s.get(), 0);
}

int TrialStore::next_index() const {
  auto s = prepare(db_, "SELECT COALESCE(MAX(trial) + 1, 0) FROM trials", path_);
  sqlite3_step(s.get());
  return sqlite3_column_int(s.get(), 0);
}

void TrialStore::record(const StoredTrial& t) {
  for (double v : t.parameters)
    if (!std::isfinite(v)) throw TrialStoreError(path_ + ": trial parameters must be finite");
  if (t.index != next_index())
    throw TrialStoreError(path_ + ": trial " + std::to_string(t.index) + " out of order (next is " +
                          std::to_string(next_index()) + ")");
  auto s = prepare(db_,
                   "INSERT INTO trials (trial, kind, parameters, started, finished, valid, reason,"
                   " displacement, cost, efficiency, truth_displacement, predicted, details)"
                   " VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)",
                   path_);
  const std::string params = nlohmann::json(t.parameters).dump();
  sqlite3_bind_int(s.get(), 1, t.index);
  sqlite3_bind_text(s.get(), 2, describe(t.kind), -1, SQLITE_TRANSIENT);
  sqlite3_bind_text(s.get(), 3, params.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_double(s.get(), 4, t.started_s);
  sqlite3_bind_double(s.get(), 5, t.finished_s);
  sqlite3_bind_int(s.get(), 6, t.valid ? 1 : 0);
  sqlite3_bind_text(s.get(), 7, t.reason.c_str(), -1, SQLITE_TRANSIENT);
  const double values[] = {t.displacement, t.cost, t.efficiency, t.truth_displacement,
                           t.predicted_efficiency};
  for (int i = 0; i < 5; ++i) {
    if (std::isfinite(values[i]))
      sqlite3_bind_double(s.get(), 8 + i, values[i]);
    else
      sqlite3_bind_null(s.get(), 8 + i);
  }
  if (nlohmann::json::parse(t.details, nullptr, false).is_discarded())
    throw TrialStoreError(path_ + ": trial " + std::to_string(t.index) + ": details are not JSON");
  sqlite3_bind_text(s.get(), 13, t.details.c_str(), -1, SQLITE_TRANSIENT);
  if (sqlite3_step(s.get()) != SQLITE_DONE)
    throw TrialStoreError(path_ + ": " + sqlite3_errmsg(db_));
}

std::vector<StoredTrial> TrialStore::trials() const {
  auto s = prepare(
      db_,
      "SELECT trial, kind, parameters, started, finished, valid, reason, displacement,"
      " cost, efficiency, truth_displacement, predicted, details FROM trials ORDER BY trial",
      path_);
  std::vector<StoredTrial> out;
  while (sqlite3_step(s.get()) == SQLITE_ROW) {
    StoredTrial t;
    t.index = sqlite3_column_int(s.get(), 0);
    t.kind = trial_kind(column_text(s.get(), 1));
    const auto params = nlohmann::json::parse(column_text(s.get(), 2), nullptr, false);
    if (!params.is_array())
      throw TrialStoreError(path_ + ": trial " + std::to_string(t.index) +
                            ": parameters are not a list of numbers");
    for (const auto& v : params) {
      if (!v.is_number())
        throw TrialStoreError(path_ + ": trial " + std::to_string(t.index) +
                              ": parameters are not a list of numbers");
      t.parameters.push_back(v.get<double>());
    }
    t.started_s = sqlite3_column_double(s.get(), 3);
    t.finished_s = sqlite3_column_double(s.get(), 4);
    t.valid = sqlite3_column_int(s.get(), 5) != 0;
    t.reason = column_text(s.get(), 6);
    t.displacement = column_double(s.get(), 7);
    t.cost = column_double(s.get(), 8);
    t.efficiency = column_double(s.get(), 9);
    t.truth_displacement = column_double(s.get(), 10);
    t.predicted_efficiency = column_double(s.get(), 11);
    t.details = column_text(s.get(), 12);
    out.push_back(std::move(t));
  }
  return out;
}

}  // namespace swimbench::bench
