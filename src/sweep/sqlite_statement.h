// A prepared SQLite statement behind RAII, for the store's own use
// (src/sweep/store.cc): binding, stepping and reading columns, every error a
// StoreError naming the store's file.
#pragma once

#include <sqlite3.h>

#include <cmath>
#include <string>

#include "sweep/store.h"

namespace rfpt {

// A prepared statement, finalised on scope exit.
class Statement {
 public:
  Statement(sqlite3* db, const std::string& sql, const SweepStore& store)
      : db_(db) {
    if (sqlite3_prepare_v2(db, sql.c_str(), -1, &stmt_, nullptr) != SQLITE_OK) {
      throw StoreError(store.file().string() + ": " + sqlite3_errmsg(db));
    }
  }
  ~Statement() { sqlite3_finalize(stmt_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  void Bind(int i, double v) {
    if (std::isnan(v)) {
      sqlite3_bind_null(stmt_, i);
    } else {
      sqlite3_bind_double(stmt_, i, v);
    }
  }
  void Bind(int i, long v) { sqlite3_bind_int64(stmt_, i, v); }
  void Bind(int i, const std::string& v) {
    sqlite3_bind_text(stmt_, i, v.c_str(), static_cast<int>(v.size()),
                      SQLITE_TRANSIENT);
  }
  void Bind(int i, const StoreValue& v) {
    if (const double* d = std::get_if<double>(&v)) {
      Bind(i, *d);
    } else {
      Bind(i, std::get<std::string>(v));
    }
  }
  // true: a row is ready; false: done. Throws on an error.
  bool Step(const SweepStore& store) {
    const int rc = sqlite3_step(stmt_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    throw StoreError(store.file().string() + ": " + sqlite3_errmsg(db_));
  }
  double Double(int i) const {
    return sqlite3_column_type(stmt_, i) == SQLITE_NULL
               ? std::nan("")
               : sqlite3_column_double(stmt_, i);
  }
  long Long(int i) const {
    return static_cast<long>(sqlite3_column_int64(stmt_, i));
  }
  std::string Text(int i) const {
    const unsigned char* t = sqlite3_column_text(stmt_, i);
    return t == nullptr ? std::string() : reinterpret_cast<const char*>(t);
  }
  StoreValue Value(int i) const {
    if (sqlite3_column_type(stmt_, i) == SQLITE_TEXT) return Text(i);
    return Double(i);
  }
  bool IsNull(int i) const {
    return sqlite3_column_type(stmt_, i) == SQLITE_NULL;
  }

 private:
  sqlite3* db_;
  sqlite3_stmt* stmt_ = nullptr;
};

}  // namespace rfpt
