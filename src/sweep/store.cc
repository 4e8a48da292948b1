// The sweep store: one SQLite file of runs, written by one writer, read by
// many.
#include "sweep/store.h"

#include <fcntl.h>
#include <sqlite3.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <sstream>

#include "io/json_check.h"
#include "io/report.h"
#include "sim/stop.h"
#include "sweep/sqlite_statement.h"

namespace rfpt {
namespace {

std::string Quoted(const std::string& identifier) {
  std::string out = "\"";
  for (const char c : identifier) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::string AxisColumn(const std::string& key) { return "axis:" + key; }

// `path` for an SQLite URI: absolute, with '%', '?' and '#' escaped.
std::string UriPath(const std::filesystem::path& path) {
  std::string out;
  for (const char c : std::filesystem::absolute(path).string()) {
    if (c == '%' || c == '?' || c == '#') {
      char hex[4];
      std::snprintf(hex, sizeof(hex), "%%%02X", static_cast<unsigned char>(c));
      out += hex;
    } else {
      out += c;
    }
  }
  return out;
}

std::string UtcNow() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof(buf), "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

bool SameDouble(double a, double b) {
  return (std::isnan(a) && std::isnan(b)) || a == b;
}

}  // namespace

bool StoreRun::SameResult(const StoreRun& o) const {
  if (run_id != o.run_id || run_index != o.run_index || cell != o.cell ||
      controller != o.controller || replicate != o.replicate ||
      seed != o.seed || status != o.status || axis_values != o.axis_values ||
      metrics.size() != o.metrics.size() ||
      diverged_at.has_value() != o.diverged_at.has_value()) {
    return false;
  }
  if (diverged_at && *diverged_at != *o.diverged_at) return false;
  for (size_t i = 0; i < metrics.size(); ++i) {
    if (!SameDouble(metrics[i], o.metrics[i])) return false;
  }
  return true;
}

SweepStore::SweepStore(const std::filesystem::path& file,
                       const StoreHeader& header, bool must_exist)
    : file_(file) {
  std::error_code ec;
  const bool exists = std::filesystem::exists(file, ec);
  if (must_exist && !exists) {
    throw StoreError(file.string() +
                     ": no such store to resume (run the sweep without "
                     "--resume to start it)");
  }
  if (exists && !std::filesystem::is_regular_file(file, ec))
    throw StoreError(file.string() + ": not a regular file");
  if (sqlite3_open_v2(file.c_str(), &db_,
                      SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE,
                      nullptr) != SQLITE_OK) {
    const std::string why = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    throw StoreError(file.string() + ": cannot open the store: " + why);
  }
  sqlite3_busy_timeout(db_, 30000);
  try {
    LockForWriting();
    writer_ = true;
    // Continuing a store: the id index alone may hide damage elsewhere.
    if (exists) CheckIntegrity();
    Exec("PRAGMA journal_mode=WAL");
    Exec("PRAGMA synchronous=NORMAL");
    ReadHeader();
    if (header_.hash.empty()) {
      CreateTables(header);
      ReadHeader();
    } else if (header_.hash != header.hash) {
      Fail("holds sweep \"" + header_.name + "\" with other runs (hash " +
           header_.hash + ", this sweep's is " + header.hash +
           "); give another --db, or delete the file to start over");
    } else {
      AddMissingMetricColumns();
    }
  } catch (...) {
    Close();
    throw;
  }
}

SweepStore::SweepStore(const std::filesystem::path& file) : file_(file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    throw StoreError(file.string() + ": no such sweep store");
  // Read-only: a store in a read-only folder (or of mode 444) can be read,
  // and reading creates nothing. A store left in WAL mode by a killed writer
  // needs its -shm file; where that cannot be made (a read-only folder),
  // the file is read as immutable, which is what it is there.
  for (const bool immutable : {false, true}) {
    const std::string uri = "file:" + UriPath(file) + "?mode=ro" +
                            (immutable ? "&immutable=1" : "");
    if (sqlite3_open_v2(uri.c_str(), &db_,
                        SQLITE_OPEN_READONLY | SQLITE_OPEN_URI,
                        nullptr) != SQLITE_OK) {
      const std::string why = db_ ? sqlite3_errmsg(db_) : "out of memory";
      Close();
      throw StoreError(file.string() + ": cannot open the store: " + why);
    }
    sqlite3_busy_timeout(db_, 30000);
    try {
      ReadHeader();
      if (header_.hash.empty()) Fail("is an empty store (no sweep in it)");
      return;
    } catch (const StoreError&) {
      // WAL mode without a -shm that can be made: "unable to open" or
      // "attempt to write a readonly database".
      const int code = sqlite3_errcode(db_) & 0xff;
      const bool wal_blocked =
          code == SQLITE_CANTOPEN || code == SQLITE_READONLY;
      Close();
      if (immutable || !wal_blocked) throw;
    }
  }
}

SweepStore::~SweepStore() { Close(); }

void SweepStore::Close() {
  if (db_ != nullptr) {
    if (writer_) {
      // Back to a rollback journal when the last writer leaves: the file then
      // stands alone (no -wal or -shm beside it), and readers in a read-only
      // folder need nothing else. Best effort: a reader still attached keeps
      // WAL mode, which is as correct.
      sqlite3_exec(db_, "PRAGMA journal_mode=DELETE", nullptr, nullptr,
                   nullptr);
    }
    sqlite3_close(db_);
    db_ = nullptr;
  }
  if (lock_fd_ >= 0) {
    ::close(lock_fd_);  // after SQLite's own descriptors are gone
    lock_fd_ = -1;
  }
}

void SweepStore::LockForWriting() {
  // flock is independent of SQLite's POSIX record locks on Linux; the
  // descriptor stays open until Close, after SQLite has closed its own.
  lock_fd_ = ::open(file_.c_str(), O_RDONLY | O_CLOEXEC);
  if (lock_fd_ < 0)
    Fail(std::string("cannot lock the store: ") + std::strerror(errno));
  if (::flock(lock_fd_, LOCK_EX | LOCK_NB) != 0) {
    const bool busy = errno == EWOULDBLOCK;
    const std::string why = std::strerror(errno);
    Fail(busy ? "is being written by another rfptbench (a sweep, merge or "
                "tune); wait for it, or give another --db"
              : "cannot lock the store: " + why);
  }
}

void SweepStore::CheckIntegrity() const {
  std::string first;
  long problems = 0;
  sqlite3_stmt* q = nullptr;
  if (sqlite3_prepare_v2(db_, "PRAGMA quick_check", -1, &q, nullptr) ==
      SQLITE_OK) {
    int rc;
    while ((rc = sqlite3_step(q)) == SQLITE_ROW) {
      const auto* t = reinterpret_cast<const char*>(sqlite3_column_text(q, 0));
      const std::string line = t != nullptr ? t : "";
      if (line != "ok" && problems++ == 0) first = line;
    }
    if (rc != SQLITE_DONE && problems++ == 0) first = sqlite3_errmsg(db_);
  } else {
    first = sqlite3_errmsg(db_);  // not even its schema can be read
    problems = 1;
  }
  sqlite3_finalize(q);
  // SQLite's report can span lines ("*** in database main ***\nPage 3: …").
  const std::string banner = "*** in database main ***";
  if (first.starts_with(banner)) first.erase(0, banner.size());
  for (char& c : first) {
    if (c == '\n' || c == '\r') c = ';';
  }
  while (!first.empty() && (first.front() == ';' || first.front() == ' '))
    first.erase(0, 1);
  if (first.size() > 200) first = first.substr(0, 200) + "…";
  if (problems > 0 &&
      first.find("file is not a database") != std::string::npos) {
    Fail("not an SQLite file (" + first + ")");
  }
  if (problems > 0) {
    Fail("is damaged (SQLite's quick_check: " + first +
         (problems > 1 ? "; and " + std::to_string(problems - 1) + " more"
                       : std::string()) +
         "); merge its shards again or delete it to start over");
  }
}

void SweepStore::Fail(const std::string& what) const {
  throw StoreError(file_.string() + ": " + what);
}

void SweepStore::Exec(const std::string& sql) const {
  char* message = nullptr;
  if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &message) != SQLITE_OK) {
    std::string why = message != nullptr ? message : sqlite3_errmsg(db_);
    sqlite3_free(message);
    if (why.find("file is not a database") != std::string::npos)
      why = "not an SQLite file (" + why + ")";
    Fail(why);
  }
}

void SweepStore::ReadHeader() {
  header_ = {};
  int tables = 0;
  bool has_sweep = false;
  {
    Statement q(db_, "SELECT name FROM sqlite_master WHERE type = 'table'",
                *this);
    while (q.Step(*this)) {
      ++tables;
      has_sweep = has_sweep || q.Text(0) == "sweep";
    }
  }
  if (!has_sweep) {
    if (tables > 0) Fail("an SQLite file, but not an rfptbench sweep store");
    return;  // a new, empty file
  }
  Statement q(db_,
              "SELECT name, hash, spec, sweep_file, tool_version, axis_keys, "
              "runs_expected FROM sweep",
              *this);
  if (!q.Step(*this)) Fail("its sweep table is empty");
  header_.name = q.Text(0);
  header_.hash = q.Text(1);
  header_.spec_json = q.Text(2);
  // Reports embed the spec as it is: it must be JSON (a hand edit may break
  // it).
  if (const std::string why = JsonSyntaxError(header_.spec_json);
      !why.empty()) {
    Fail("its sweep table's spec is not valid JSON (" + why + ")");
  }
  header_.sweep_file = q.Text(3);
  header_.tool_version = q.Text(4);
  std::istringstream keys(q.Text(5));
  for (std::string k; std::getline(keys, k);) header_.axis_keys.push_back(k);
  header_.runs_expected = q.Long(6);
  ReadRunColumns();
}

void SweepStore::ReadRunColumns() {
  run_columns_.clear();
  Statement q(db_, "SELECT name FROM pragma_table_info('runs')", *this);
  while (q.Step(*this)) run_columns_.insert(q.Text(0));
}

void SweepStore::AddMissingMetricColumns() {
  bool added = false;
  for (const std::string& m : MetricNames()) {
    if (run_columns_.count(m) > 0) continue;
    Exec("ALTER TABLE runs ADD COLUMN " + Quoted(m) + " REAL");
    added = true;
  }
  if (added) ReadRunColumns();
}

void SweepStore::CreateTables(const StoreHeader& h) {
  std::string runs =
      "CREATE TABLE runs (run_id TEXT PRIMARY KEY, run_index INTEGER NOT "
      "NULL, cell INTEGER NOT NULL, controller TEXT NOT NULL, replicate "
      "INTEGER NOT NULL, seed INTEGER NOT NULL";
  for (const std::string& k : h.axis_keys) runs += ", " + Quoted(AxisColumn(k));
  runs += ", status TEXT NOT NULL, diverged_at REAL";
  for (const std::string& m : MetricNames()) runs += ", " + Quoted(m) + " REAL";
  runs += ", wall_s REAL, ns_per_step REAL, finished_utc TEXT)";
  std::string keys;
  for (const std::string& k : h.axis_keys) keys += k + "\n";
  Exec("BEGIN IMMEDIATE");
  try {
    Exec(
        "CREATE TABLE sweep (name TEXT NOT NULL, hash TEXT NOT NULL, spec "
        "TEXT NOT NULL, sweep_file TEXT NOT NULL, tool_version TEXT NOT NULL, "
        "axis_keys TEXT NOT NULL, runs_expected INTEGER NOT NULL, created_utc "
        "TEXT NOT NULL)");
    Exec(runs);
    Exec("CREATE INDEX runs_by_index ON runs (run_index)");
    Statement insert(db_, "INSERT INTO sweep VALUES (?, ?, ?, ?, ?, ?, ?, ?)",
                     *this);
    insert.Bind(1, h.name);
    insert.Bind(2, h.hash);
    insert.Bind(3, h.spec_json);
    insert.Bind(4, h.sweep_file);
    insert.Bind(5, h.tool_version);
    insert.Bind(6, keys);
    insert.Bind(7, h.runs_expected);
    insert.Bind(8, UtcNow());
    insert.Step(*this);
    Exec("COMMIT");
  } catch (...) {
    sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
}

std::set<std::string> SweepStore::RunIds() const {
  std::set<std::string> ids;
  Statement q(db_, "SELECT run_id FROM runs", *this);
  for (long row = 0; q.Step(*this); ++row) {
    if ((row & 4095) == 4095) ThrowIfStopRequested();
    ids.insert(q.Text(0));
  }
  return ids;
}

// A metric the store has no column for (it was written before the metric
// existed) reads as NULL.
std::string SweepStore::SelectRuns() const {
  std::string sql =
      "SELECT run_id, run_index, cell, controller, replicate, seed";
  for (const std::string& k : header_.axis_keys)
    sql += ", " + Quoted(AxisColumn(k));
  sql += ", status, diverged_at";
  for (const std::string& m : MetricNames())
    sql += run_columns_.count(m) > 0 ? ", " + Quoted(m) : ", NULL";
  sql += ", wall_s, ns_per_step FROM runs";
  return sql;
}

namespace {

StoreRun ReadRun(const Statement& q, const StoreHeader& h) {
  StoreRun r;
  int i = 0;
  r.run_id = q.Text(i++);
  r.run_index = q.Long(i++);
  r.cell = q.Long(i++);
  r.controller = q.Text(i++);
  r.replicate = q.Long(i++);
  r.seed = q.Long(i++);
  for (size_t a = 0; a < h.axis_keys.size(); ++a)
    r.axis_values.push_back(q.Value(i++));
  r.status = q.Text(i++);
  if (!q.IsNull(i)) r.diverged_at = q.Double(i);
  ++i;
  for (size_t m = 0; m < MetricNames().size(); ++m)
    r.metrics.push_back(q.Double(i++));
  r.wall_s = q.Double(i++);
  r.ns_per_step = q.Double(i++);
  return r;
}

}  // namespace

void SweepStore::CheckColumns(std::span<const std::string> metrics) const {
  std::set<std::string> have;
  {
    Statement q(db_, "PRAGMA table_info(runs)", *this);
    while (q.Step(*this)) have.insert(q.Text(1));
  }
  std::vector<std::string> want = {"run_id",     "run_index", "cell",
                                   "controller", "replicate", "seed"};
  for (const std::string& k : header_.axis_keys) want.push_back(AxisColumn(k));
  want.insert(want.end(), {"status", "diverged_at"});
  want.insert(want.end(), metrics.begin(), metrics.end());
  want.insert(want.end(), {"wall_s", "ns_per_step"});
  for (const std::string& c : want) {
    if (have.count(c) == 0) {
      Fail(
          "not a store of this rfptbench's schema: its runs table has no "
          "column \"" +
          c + "\" (" + std::to_string(have.size()) +
          " columns); run its sweep again with this version");
    }
  }
}

std::optional<StoreRun> SweepStore::Find(const std::string& run_id) const {
  Statement q(db_, SelectRuns() + " WHERE run_id = ?", *this);
  q.Bind(1, run_id);
  if (!q.Step(*this)) return std::nullopt;
  return ReadRun(q, header_);
}

std::vector<StoreRun> SweepStore::Runs() const {
  std::vector<StoreRun> runs;
  Statement q(db_, SelectRuns() + " ORDER BY run_index", *this);
  for (long row = 0; q.Step(*this); ++row) {
    if ((row & 4095) == 4095) ThrowIfStopRequested();
    runs.push_back(ReadRun(q, header_));
  }
  return runs;
}

bool SweepStore::InsertInTransaction(const StoreRun& run) {
  const size_t metric_count = MetricNames().size();
  if (run.metrics.size() != metric_count ||
      run.axis_values.size() != header_.axis_keys.size()) {
    Fail("run " + run.run_id + " does not have this store's columns");
  }
  if (const std::optional<StoreRun> old = Find(run.run_id)) {
    if (!old->SameResult(run)) {
      Fail("run " + run.run_id + " (" + run.controller + ", cell " +
           std::to_string(run.cell) + ", replicate " +
           std::to_string(run.replicate) +
           ") is already stored with other numbers");
    }
    return false;
  }
  // Columns by name: a store resumed after a metric was added has that
  // metric's column last (AddMissingMetricColumns).
  std::string sql =
      "INSERT INTO runs (run_id, run_index, cell, controller, replicate, seed";
  for (const std::string& k : header_.axis_keys)
    sql += ", " + Quoted(AxisColumn(k));
  sql += ", status, diverged_at";
  for (const std::string& m : MetricNames()) sql += ", " + Quoted(m);
  sql += ", wall_s, ns_per_step, finished_utc) VALUES (?";
  const size_t columns = 6 + header_.axis_keys.size() + 2 + metric_count + 3;
  for (size_t i = 1; i < columns; ++i) sql += ", ?";
  sql += ")";
  Statement insert(db_, sql, *this);
  int i = 1;
  insert.Bind(i++, run.run_id);
  insert.Bind(i++, run.run_index);
  insert.Bind(i++, run.cell);
  insert.Bind(i++, run.controller);
  insert.Bind(i++, run.replicate);
  insert.Bind(i++, run.seed);
  for (const StoreValue& v : run.axis_values) insert.Bind(i++, v);
  insert.Bind(i++, run.status);
  insert.Bind(i++, run.diverged_at.value_or(std::nan("")));
  for (const double m : run.metrics) insert.Bind(i++, m);
  insert.Bind(i++, run.wall_s);
  insert.Bind(i++, run.ns_per_step);
  insert.Bind(i++, UtcNow());
  insert.Step(*this);
  return true;
}

bool SweepStore::Insert(const StoreRun& run) { return InsertAll({run}) == 1; }

long SweepStore::InsertAll(const std::vector<StoreRun>& runs) {
  Exec("BEGIN IMMEDIATE");
  try {
    long added = 0;
    for (const StoreRun& r : runs) {
      if ((added & 1023) == 1023) ThrowIfStopRequested();  // rolls back
      added += InsertInTransaction(r) ? 1 : 0;
    }
    Exec("COMMIT");
    return added;
  } catch (...) {
    sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
}

}  // namespace rfpt
