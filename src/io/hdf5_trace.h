// The decimated trace of an episode as HDF5 (trace = "hdf5"): one chunked
// table "trace" of float64, rows × columns, in the columns' order of
// trace.csv, with the column names and their SI units as the table's
// attributes "columns" and "units". Rows are gathered in a block allocated
// once and written a block at a time; the doubles are the episode's, bit for
// bit (no text round trip). Readable with h5py: f["trace"][:, i].
#pragma once

#include <hdf5.h>

#include <filesystem>
#include <vector>

#include "io/trace.h"

namespace rfpt {

class Hdf5TraceWriter final : public TraceFile {
 public:
  // Rows per block (and per HDF5 chunk).
  static constexpr hsize_t kBlockRows = 1024;

  // Creates the file under a temporary name next to `path`; throws
  // OutputError naming `path` when it cannot.
  Hdf5TraceWriter(const std::filesystem::path& path, const PlantModel& plant);
  ~Hdf5TraceWriter() override;  // removes the temporary file unless committed
  Hdf5TraceWriter(const Hdf5TraceWriter&) = delete;
  Hdf5TraceWriter& operator=(const Hdf5TraceWriter&) = delete;

  void Write(const CycleSample& row) override;
  // Writes the last block and closes the file (throws OutputError on a
  // failed write).
  void Close() override;
  // Close() if still open, then renames onto the final path.
  void Commit() override;

 private:
  void Flush();  // the rows gathered so far, appended to the table
  void CloseHandles();

  std::filesystem::path path_, temp_;
  hid_t file_ = -1, dataset_ = -1;
  hsize_t columns_ = 0;
  hsize_t rows_written_ = 0;
  hsize_t rows_in_block_ = 0;
  std::vector<double> block_;  // kBlockRows × columns_, allocated once
  bool failed_ = false;
  bool committed_ = false;
};

}  // namespace rfpt
