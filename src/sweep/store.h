// The sweep store (method §10): one SQLite file per sweep or shard, used
// through SQLite's C API (Debian's libsqlite3-dev) behind this small RAII
// class.
//
//   sweep (one row): name, hash (of every run id in order), spec (the resolved
//                    sweep as JSON), sweep_file (its text), tool_version,
//                    axis_keys (one per line), runs_expected, created_utc
//   runs:            run_id (primary key), run_index, cell, controller,
//                    replicate, seed, "axis:<key>" per axis, status
//                    ("finished" | "diverged"), diverged_at, one column per
//                    metric named as in summary.json, wall_s, ns_per_step,
//                    finished_utc
//
// WAL journal while a writer has it open (a writer leaving it switches it
// back to a rollback journal, so a closed store is one file); every run is
// inserted in its own transaction, so a process killed at any moment leaves
// every committed run whole and no other.
#pragma once

#include <filesystem>
#include <optional>
#include <set>
#include <span>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

struct sqlite3;

namespace rfpt {

// The store cannot be used: not an rfptbench store, another sweep's, or an
// SQLite error. The message names the file.
class StoreError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct StoreHeader {
  std::string name;
  std::string hash;
  std::string spec_json;
  std::string sweep_file;
  std::string tool_version;
  std::vector<std::string> axis_keys;  // in the sweep's order
  long runs_expected = 0;              // of the whole sweep (every shard)
};

// A number or a string (an axis value).
using StoreValue = std::variant<double, std::string>;

struct StoreRun {
  std::string run_id;
  long run_index = 0;
  long cell = 0;
  std::string controller;
  long replicate = 0;
  long seed = 0;
  std::vector<StoreValue> axis_values;  // one per StoreHeader::axis_keys
  std::string status;                   // "finished" or "diverged"
  std::optional<double> diverged_at;
  std::vector<double> metrics;  // MetricNames() order; NaN stored as NULL
  double wall_s = 0;
  double ns_per_step = 0;

  // The same run with the same numbers (timing aside).
  bool SameResult(const StoreRun& other) const;
};

class SweepStore {
 public:
  // Opens `file`, creating it (and its tables, from `header`) when absent.
  // An existing store must hold the sweep of `header.hash`; a file that is
  // not an rfptbench store is refused. `must_exist`: refuse to create.
  SweepStore(const std::filesystem::path& file, const StoreHeader& header,
             bool must_exist = false);
  // The writer holds an exclusive lock on the file (a second writer of the
  // same store is refused) and checks an existing store's integrity.
  //
  // Opens an existing store as it is, read-only (merge's inputs, report):
  // nothing is written or created beside it.
  explicit SweepStore(const std::filesystem::path& file);
  ~SweepStore();
  SweepStore(const SweepStore&) = delete;
  SweepStore& operator=(const SweepStore&) = delete;

  const StoreHeader& header() const { return header_; }
  const std::filesystem::path& file() const { return file_; }

  std::set<std::string> RunIds() const;
  // Inserts one run in its own transaction; throws StoreError when its id is
  // present with other numbers (the same numbers: nothing happens). Returns
  // whether a row was added.
  bool Insert(const StoreRun& run);
  // Inserts `runs` in one transaction: all, or (on a conflict, which throws)
  // none. Returns how many were new.
  long InsertAll(const std::vector<StoreRun>& runs);
  std::optional<StoreRun> Find(const std::string& run_id) const;
  // Every run, in run_index order.
  std::vector<StoreRun> Runs() const;
  // Throws StoreError naming the first column a reader of `metrics` needs
  // that the store lacks: one of the run's identity, status and timing, an
  // axis, or one of `metrics` (a store of another schema, or one written
  // before a metric existed). (Runs() alone would not notice: it reads a
  // metric column the store lacks as NaN, and SQLite reads a quoted name that
  // is no column as a string.) A store older than a metric stays readable for
  // the others.
  void CheckColumns(std::span<const std::string> metrics) const;

 private:
  void Exec(const std::string& sql) const;
  bool InsertInTransaction(const StoreRun& run);
  [[noreturn]] void Fail(const std::string& what) const;
  void ReadHeader();
  // The runs table's columns (read by ReadHeader).
  void ReadRunColumns();
  // A store written before a metric existed (e.g. model_err) gets its column,
  // NULL for the runs already in it, so that it can be resumed.
  void AddMissingMetricColumns();
  std::string SelectRuns() const;
  void CreateTables(const StoreHeader& header);
  void LockForWriting();
  void CheckIntegrity() const;
  void Close();

  std::filesystem::path file_;
  sqlite3* db_ = nullptr;
  bool writer_ = false;
  int lock_fd_ = -1;  // the writer's flock
  StoreHeader header_;
  std::set<std::string> run_columns_;
};

}  // namespace rfpt
