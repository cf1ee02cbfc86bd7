#pragma once
// Independent runs (the realisations of `--seeds`, the runs of a sweep) on a pool of threads, one
// run a core: each thread takes the next run not yet taken, with OpenMP at one thread inside it.
#include <cstddef>
#include <functional>
#include <string>

namespace shearbox {

// Calls run(k) for every k in [0, count) on `threads` threads (at most count, at least one). A run
// that throws does not stop the others; once all have ended, the first failed run's error (by k)
// is thrown again with label(k) before its message: a guard violation as a RunGuardError (the
// program exits with code 3), any other error as std::runtime_error.
void run_pool(std::size_t count, unsigned threads, const std::function<void(std::size_t)>& run,
              const std::function<std::string(std::size_t)>& label);

}  // namespace shearbox
