// sweep-merge (method §10): the union of shard stores by run id into one.
#pragma once

#include <filesystem>
#include <vector>

namespace rfpt {

struct MergeOutcome {
  long offered = 0;   // runs in the inputs, counted with repeats
  long added = 0;     // of them, new to the output
  size_t stores = 0;  // inputs read
  size_t total = 0;   // runs the output holds now
  long expected = 0;  // runs of the whole sweep
};

// Unions `inputs` (stores of one sweep) into `out`, created if absent.
// Idempotent; the same run id with other numbers is a StoreError and changes
// nothing. Refuses an input that is the output (by path, or a hard link to
// it) and inputs of different sweeps; a store it created is removed again
// when the merge fails.
MergeOutcome MergeStores(const std::filesystem::path& out,
                         const std::vector<std::filesystem::path>& inputs);

}  // namespace rfpt
