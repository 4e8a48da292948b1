// sweep-merge: the union of shard stores by run id.
#include "sweep/merge.h"

#include <memory>
#include <stdexcept>
#include <string>

#include "io/atomic_file.h"
#include "sweep/store.h"

namespace rfpt {

MergeOutcome MergeStores(const std::filesystem::path& out,
                         const std::vector<std::filesystem::path>& inputs) {
  std::vector<std::unique_ptr<SweepStore>> stores;
  for (const std::filesystem::path& in : inputs) {
    // By path, then by device and inode: a hard link is the output too.
    std::error_code ec;
    const bool same_path = std::filesystem::weakly_canonical(in, ec) ==
                           std::filesystem::weakly_canonical(out, ec);
    if (same_path || std::filesystem::equivalent(in, out, ec)) {
      throw std::invalid_argument(
          in.string() + " is the output store itself" +
          (same_path ? "" : " (a hard link to " + out.string() + ")"));
    }
    stores.push_back(std::make_unique<SweepStore>(in));
    const StoreHeader& first = stores.front()->header();
    const StoreHeader& this_one = stores.back()->header();
    if (this_one.hash != first.hash) {
      throw StoreError(in.string() + ": holds another sweep (\"" +
                       this_one.name + "\", hash " + this_one.hash + ") than " +
                       inputs[0].string() + " (\"" + first.name + "\", hash " +
                       first.hash + ")");
    }
  }
  if (!out.parent_path().empty()) EnsureWritableDirectory(out.parent_path());
  std::error_code ec;
  const bool existed = std::filesystem::exists(out, ec);
  MergeOutcome outcome;
  outcome.stores = stores.size();
  outcome.expected = stores.front()->header().runs_expected;
  try {
    SweepStore merged(out, stores.front()->header());
    std::vector<StoreRun> all;
    for (const auto& s : stores) {
      std::vector<StoreRun> runs = s->Runs();
      outcome.offered += static_cast<long>(runs.size());
      all.insert(all.end(), std::make_move_iterator(runs.begin()),
                 std::make_move_iterator(runs.end()));
    }
    outcome.added = merged.InsertAll(all);
    outcome.total = merged.RunIds().size();
  } catch (...) {
    if (!existed) {  // no half-made store left behind
      for (const char* suffix : {"", "-wal", "-shm"})
        std::filesystem::remove(out.string() + suffix, ec);
    }
    throw;
  }
  return outcome;
}

}  // namespace rfpt
