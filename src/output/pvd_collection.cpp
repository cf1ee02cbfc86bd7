#include "output/pvd_collection.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>

#include "output/atomic_file.hpp"

namespace shearbox {
namespace {

std::string xml_escape(std::string_view s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

}  // namespace

PvdCollection::PvdCollection(std::filesystem::path pvd_path) : path_(std::move(pvd_path)) {}

void PvdCollection::add(double time_s, const std::filesystem::path& dataset) {
  if (!std::isfinite(time_s))
    throw std::runtime_error(fmt::format("{}: time {} of '{}' is not finite", path_.string(), time_s,
                                         dataset.string()));
  const std::filesystem::path folder = std::filesystem::absolute(path_).lexically_normal().parent_path();
  const std::filesystem::path full = std::filesystem::absolute(dataset).lexically_normal();
  std::filesystem::path relative = full.lexically_relative(folder);
  if (relative.empty()) relative = full;

  std::vector<Entry> next = entries_;
  next.push_back({time_s, relative.generic_string()});
  // The list grows only once the file holding it is written, so a failed add can be retried.
  write(next);
  entries_ = std::move(next);
}

void PvdCollection::restore(std::vector<Entry> entries) {
  write(entries);
  entries_ = std::move(entries);
}

void PvdCollection::write(const std::vector<Entry>& entries) const {
  std::string text =
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      "  <Collection>\n";
  // ParaView plays a collection in the order of its timesteps and keeps one dataset a timestep:
  // the datasets in time order (a shear box adds its dense failure snapshots after the run), and
  // of two at one instant (a regular snapshot that is also a failure one: the same state), the first.
  std::vector<Entry> in_time = entries;
  std::stable_sort(in_time.begin(), in_time.end(), [](const Entry& a, const Entry& b) { return a.time_s < b.time_s; });
  in_time.erase(std::unique(in_time.begin(), in_time.end(), [](const Entry& a, const Entry& b) { return a.time_s == b.time_s; }),
                in_time.end());
  for (const Entry& e : in_time)
    fmt::format_to(std::back_inserter(text), "    <DataSet timestep=\"{}\" part=\"0\" file=\"{}\"/>\n",
                   e.time_s, xml_escape(e.file));
  text += "  </Collection>\n</VTKFile>\n";
  write_file_atomically(path_, text, Durability::whole);
}

}  // namespace shearbox
