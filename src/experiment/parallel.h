// Independent tasks on a few threads of their own.
#pragma once

#include <cstddef>
#include <functional>

namespace rfpt {

// Calls task(0) ... task(count − 1), each exactly once, on up to `jobs`
// threads (on the calling thread when jobs ≤ 1 or count ≤ 1); a task's index
// says what it writes, so results do not depend on `jobs`. The first exception
// a task throws stops handing out further tasks and is rethrown here once the
// running ones have finished.
void ForEachOnThreads(std::size_t count, int jobs,
                      const std::function<void(std::size_t)>& task);

// The default of every --jobs: one thread per core (at least one).
int DefaultJobs();

}  // namespace rfpt
