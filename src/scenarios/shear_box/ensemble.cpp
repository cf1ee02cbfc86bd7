#include "scenarios/shear_box/ensemble.hpp"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <mutex>
#include <sstream>
#include <thread>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "output/csv_writer.hpp"
#include "output/json_file.hpp"
#include "scenarios/load.hpp"
#include "scenarios/output_dir.hpp"
#include "scenarios/run_pool.hpp"
#include "scenarios/shear_box/shear_box_run.hpp"

namespace shearbox {

std::vector<std::uint64_t> parse_seeds(const std::string& text) {
  std::vector<std::uint64_t> seeds;
  std::stringstream ss(text);
  for (std::string item; std::getline(ss, item, ',');) {
    errno = 0;
    // strtoull takes "-1" as 2^64 - 1: only digits are a seed.
    const bool digits = !item.empty() && item.find_first_not_of("0123456789") == std::string::npos;
    const unsigned long long v = digits ? std::strtoull(item.c_str(), nullptr, 10) : 0;
    if (!digits || errno == ERANGE)
      throw UsageError(fmt::format("--seeds '{}': '{}' is not a count (4) or a seed (3,7,11): whole numbers from 0 "
                                   "to 18446744073709551615", text, item));
    seeds.push_back(v);
  }
  if (seeds.size() == 1 && text.find(',') == std::string::npos) {
    const std::uint64_t n = seeds[0];
    if (n == 0 || n > 10000) throw UsageError(fmt::format("--seeds {}: the count must be from 1 to 10000", text));
    seeds.clear();
    for (std::uint64_t s = 1; s <= n; ++s) seeds.push_back(s);
  }
  // Each seed has its folder, seed_<seed>: one given twice would be two runs writing one folder.
  std::vector<std::uint64_t> sorted = seeds;
  std::sort(sorted.begin(), sorted.end());
  if (const auto twice = std::adjacent_find(sorted.begin(), sorted.end()); twice != sorted.end())
    throw UsageError(fmt::format("--seeds '{}': seed {} is given twice (each seed runs once, into seed_{}/)", text, *twice,
                                 *twice));
  return seeds;
}

EnsembleResult run_ensemble(const std::filesystem::path& config, const std::vector<std::string>& overrides,
                            const std::vector<std::uint64_t>& seeds, const RunOptions& options) {
  // Load every realisation first: a bad configuration stops before any run.
  std::vector<ShearBoxScene> boxes;
  for (std::uint64_t s : seeds) {
    std::vector<std::string> o = overrides;
    o.push_back(fmt::format("simulation.seed={}", s));
    boxes.push_back(load_shear_box(config, o));
  }
  prepare_output_dir(options.out, options.force);
  EnsembleResult result;
  result.out = options.out;
  result.runs.resize(seeds.size());
  const auto start = std::chrono::steady_clock::now();
  std::mutex print;
  const unsigned wanted = options.parallel_runs > 0 ? unsigned(options.parallel_runs) : std::thread::hardware_concurrency();
  run_pool(
      seeds.size(), wanted,
      [&](std::size_t k) {
        RunOptions o = options;
        o.out = options.out / fmt::format("seed_{}", seeds[k]);
        o.quiet = true;
        result.runs[k] = run_shear_box(boxes[k], o);
        std::lock_guard<std::mutex> lock(print);
        if (!options.quiet)
          std::fprintf(stderr, "seed %llu done in %.1f s -> %s\n", static_cast<unsigned long long>(seeds[k]),
                       result.runs[k].wall_time_s, o.out.string().c_str());
      },
      [&](std::size_t k) { return fmt::format("seed {}", seeds[k]); });
  result.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  summarise_ensemble(options.out, seeds);
  return result;
}

namespace {
struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};
Table read_csv(const std::filesystem::path& path) {
  Table t;
  std::ifstream in(path);
  std::string line;
  auto split = [](const std::string& l) {
    std::vector<std::string> out;
    std::stringstream ss(l);
    for (std::string c; std::getline(ss, c, ',');) out.push_back(c);
    return out;
  };
  if (std::getline(in, line)) t.header = split(line);
  while (std::getline(in, line)) t.rows.push_back(split(line));
  return t;
}
}  // namespace

void summarise_ensemble(const std::filesystem::path& out, const std::vector<std::uint64_t>& seeds) {
  std::vector<Table> tables;
  for (std::uint64_t s : seeds) tables.push_back(read_csv(out / fmt::format("seed_{}", s) / "timeseries.csv"));
  const Table& first = tables.front();
  std::size_t rows = first.rows.size();
  for (const Table& t : tables) rows = std::min(rows, t.rows.size());
  std::vector<std::string> columns{"time_s", "stage", "shear_displacement_mm"};
  std::vector<std::size_t> numeric;
  for (std::size_t c = 0; c < first.header.size(); ++c) {
    const std::string& name = first.header[c];
    if (name == "time_s" || name == "stage" || name == "shear_displacement_mm") continue;
    numeric.push_back(c);
    columns.push_back(name + "_mean");
    columns.push_back(name + "_std");
  }
  CsvWriter csv(out / "ensemble.csv", columns);
  const double n = double(tables.size());
  for (std::size_t r = 0; r < rows; ++r) {
    std::vector<CsvValue> row{std::stod(first.rows[r][0]), first.rows[r][1], std::stod(first.rows[r][2])};
    for (std::size_t c : numeric) {
      double sum = 0.0;
      for (const Table& t : tables) sum += std::stod(t.rows[r][c]);
      const double mean = sum / n;
      // Two passes: the sum of squares less n mean^2 cancels to noise where the seeds agree
      // (a wall's position: 1e-8 of it instead of 0).
      double squares = 0.0;
      for (const Table& t : tables) {
        const double deviation = std::stod(t.rows[r][c]) - mean;
        squares += deviation * deviation;
      }
      row.emplace_back(mean);
      row.emplace_back(n > 1 ? std::sqrt(squares / (n - 1.0)) : 0.0);
    }
    csv.row(row);
  }
  nlohmann::json per_seed = nlohmann::json::array();
  std::vector<double> f;
  for (std::uint64_t s : seeds) {
    std::ifstream in(out / fmt::format("seed_{}", s) / "summary.json");
    const nlohmann::json summary = nlohmann::json::parse(in);
    per_seed.push_back({{"seed", s}, {"critical_failure", summary["critical_failure"]}});
    if (summary["critical_failure"].is_object()) f.push_back(summary["critical_failure"]["shear_displacement_mm"].get<double>());
  }
  double mean = 0.0, var = 0.0;
  for (double v : f) mean += v / double(f.size());
  for (double v : f) var += (v - mean) * (v - mean) / std::max(1.0, double(f.size()) - 1.0);
  write_json_atomically(out / "ensemble.json",
                        {{"seeds", seeds},
                         {"critical_failure_mm", {{"mean", f.empty() ? 0.0 : mean}, {"std", std::sqrt(var)}, {"count", f.size()}}},
                         {"runs", per_seed}});
}

}  // namespace shearbox
