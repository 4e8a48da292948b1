// The trace as one HDF5 table, written a block of rows at a time.
#include "io/hdf5_trace.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <stdexcept>
#include <string>
#include <system_error>

#include "io/atomic_file.h"

namespace rfpt {
namespace {

std::atomic<long> g_temp_counter{0};

// An attribute of `dataset`: one variable-length UTF-8 string per column.
bool WriteStrings(hid_t dataset, const char* name,
                  const std::vector<std::string>& values) {
  std::vector<const char*> text;
  for (const std::string& v : values) text.push_back(v.c_str());
  const hsize_t n = text.size();
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, H5T_VARIABLE);
  H5Tset_cset(type, H5T_CSET_UTF8);
  const hid_t space = H5Screate_simple(1, &n, nullptr);
  const hid_t attr =
      H5Acreate2(dataset, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
  const bool ok = attr >= 0 && H5Awrite(attr, type, text.data()) >= 0;
  if (attr >= 0) H5Aclose(attr);
  H5Sclose(space);
  H5Tclose(type);
  return ok;
}

}  // namespace

Hdf5TraceWriter::Hdf5TraceWriter(const std::filesystem::path& path,
                                 const PlantModel& plant)
    : path_(path) {
  temp_ = path_;
  temp_ += ".tmp-" + std::to_string(::getpid()) + "-" +
           std::to_string(g_temp_counter++);
  const std::vector<std::string> columns = TraceColumns(plant);
  columns_ = columns.size();
  block_.resize(kBlockRows * columns_);
  // Once per process, before HDF5 starts: no atexit handler. After a failed
  // write (a full disk) HDF5 1.10 cannot close the file, and its handler
  // then crashes at exit closing it again; the process ends anyway.
  static const bool no_atexit = [] { return H5dont_atexit() >= 0; }();
  (void)no_atexit;
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors are ours to report
  file_ = H5Fcreate(temp_.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (file_ < 0) {
    // HDF5 does not say why; the folder's own check does.
    std::error_code ec;
    std::filesystem::remove(temp_, ec);
    throw OutputError("cannot write " + path_.string() +
                      ": HDF5 could not create the file");
  }
  const hsize_t dims[2] = {0, columns_};
  const hsize_t max_dims[2] = {H5S_UNLIMITED, columns_};
  const hsize_t chunk[2] = {kBlockRows, columns_};
  const hid_t space = H5Screate_simple(2, dims, max_dims);
  const hid_t props = H5Pcreate(H5P_DATASET_CREATE);
  H5Pset_chunk(props, 2, chunk);
  dataset_ = H5Dcreate2(file_, "trace", H5T_IEEE_F64LE, space, H5P_DEFAULT,
                        props, H5P_DEFAULT);
  H5Pclose(props);
  H5Sclose(space);
  if (dataset_ < 0 || !WriteStrings(dataset_, "columns", columns) ||
      !WriteStrings(dataset_, "units", TraceUnits(plant))) {
    CloseHandles();
    std::error_code ec;
    std::filesystem::remove(temp_, ec);
    throw OutputError("cannot write " + path_.string() +
                      ": HDF5 could not create the table");
  }
}

Hdf5TraceWriter::~Hdf5TraceWriter() {
  CloseHandles();
  if (!committed_) {
    std::error_code ec;
    std::filesystem::remove(temp_, ec);
  }
}

void Hdf5TraceWriter::CloseHandles() {
  if (dataset_ >= 0 && H5Dclose(dataset_) < 0) failed_ = true;
  if (file_ >= 0 && H5Fclose(file_) < 0) failed_ = true;
  dataset_ = file_ = -1;
}

void Hdf5TraceWriter::Write(const CycleSample& row) {
  // The columns of trace.csv, in its order (io/trace.h's TraceRow).
  TraceRow(row, std::span<double>(block_.data() + rows_in_block_ * columns_,
                                  columns_));
  if (++rows_in_block_ == kBlockRows) Flush();
}

void Hdf5TraceWriter::Flush() {
  if (rows_in_block_ == 0 || dataset_ < 0) return;
  const hsize_t new_dims[2] = {rows_written_ + rows_in_block_, columns_};
  const hsize_t start[2] = {rows_written_, 0};
  const hsize_t count[2] = {rows_in_block_, columns_};
  bool ok = H5Dset_extent(dataset_, new_dims) >= 0;
  const hid_t file_space = ok ? H5Dget_space(dataset_) : -1;
  const hid_t memory_space = H5Screate_simple(2, count, nullptr);
  ok = ok && file_space >= 0 &&
       H5Sselect_hyperslab(file_space, H5S_SELECT_SET, start, nullptr, count,
                           nullptr) >= 0 &&
       H5Dwrite(dataset_, H5T_NATIVE_DOUBLE, memory_space, file_space,
                H5P_DEFAULT, block_.data()) >= 0;
  if (file_space >= 0) H5Sclose(file_space);
  H5Sclose(memory_space);
  if (!ok) failed_ = true;
  rows_written_ += rows_in_block_;
  rows_in_block_ = 0;
}

void Hdf5TraceWriter::Close() {
  if (file_ < 0) {
    if (failed_) throw OutputError("cannot write " + path_.string());
    return;
  }
  Flush();
  CloseHandles();
  if (failed_) {
    throw OutputError("cannot write " + path_.string() +
                      ": an HDF5 write failed (a full disk?)");
  }
}

void Hdf5TraceWriter::Commit() {
  Close();
  std::error_code ec;
  std::filesystem::rename(temp_, path_, ec);
  if (ec) {
    throw OutputError("cannot write " + path_.string() + ": " + ec.message());
  }
  committed_ = true;
}

}  // namespace rfpt
