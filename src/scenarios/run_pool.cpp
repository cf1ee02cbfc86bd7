#include "scenarios/run_pool.hpp"

#include <algorithm>
#include <atomic>
#include <optional>
#include <stdexcept>
#include <thread>
#include <vector>

#include <fmt/format.h>
#include <omp.h>

#include "engine/guards.hpp"

namespace shearbox {

void run_pool(std::size_t count, unsigned threads, const std::function<void(std::size_t)>& run,
              const std::function<std::string(std::size_t)>& label) {
  std::atomic<std::size_t> next{0};
  std::vector<std::string> errors(count);
  std::vector<std::optional<GuardViolation>> stopped(count);
  auto worker = [&] {
    omp_set_num_threads(1);  // one run a core: results do not depend on it
    for (std::size_t k = next++; k < count; k = next++) {
      try {
        run(k);
      } catch (const RunGuardError& e) {  // kept as such: the program exits with code 3
        errors[k] = e.what();
        stopped[k] = e.violation();
      } catch (const std::exception& e) {
        errors[k] = e.what();
      }
    }
  };
  const std::size_t n = std::max<std::size_t>(1, std::min<std::size_t>(threads, count));
  std::vector<std::thread> pool;
  for (std::size_t t = 0; t < n; ++t) pool.emplace_back(worker);
  for (std::thread& t : pool) t.join();
  for (std::size_t k = 0; k < count; ++k)
    if (stopped[k]) throw RunGuardError(*stopped[k], fmt::format("{}: {}", label(k), errors[k]));
    else if (!errors[k].empty()) throw std::runtime_error(fmt::format("{}: {}", label(k), errors[k]));
}

}  // namespace shearbox
