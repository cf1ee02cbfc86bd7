#pragma once
// Problems found in a configuration, each naming the file, line, key, value and limit, so that
// `shearbox check` can list every one at once and `run` can refuse before any work.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace shearbox {

struct Problem {
  std::string file;
  std::int64_t line = 0;  // 0 when unknown (a --set override, a generated value)
  std::string key;        // dotted path, e.g. "interactions[0].kn"
  std::string message;    // what is wrong, with the value and the limit
  std::string text() const;
};

class Diagnostics {
 public:
  void add(Problem p) { problems_.push_back(std::move(p)); }
  bool empty() const { return problems_.empty(); }
  const std::vector<Problem>& problems() const { return problems_; }
  std::string text() const;

 private:
  std::vector<Problem> problems_;
};

// Thrown when a configuration cannot be used; the program exits with code 2.
class ConfigError : public std::runtime_error {
 public:
  explicit ConfigError(Diagnostics d) : std::runtime_error(d.text()), diagnostics_(std::move(d)) {}
  const Diagnostics& diagnostics() const { return diagnostics_; }

 private:
  Diagnostics diagnostics_;
};

// The known name closest to `name` (edit distance at most 3), or "" when none is close.
std::string closest_name(const std::string& name, const std::vector<std::string>& known);

}  // namespace shearbox
