#pragma once
// A ParaView collection (.pvd): the snapshot .vtp files as one time series.
#include <filesystem>
#include <string>
#include <vector>

namespace shearbox {

// Rewrites the .pvd atomically on every add(), so that at any moment, even after a crash, it
// names every dataset written so far and nothing else: in time order, one a timestep (the first
// added at that time).
class PvdCollection {
 public:
  struct Entry {
    double time_s;
    std::string file;  // as written in the .pvd: relative to the .pvd's folder when possible
  };

  explicit PvdCollection(std::filesystem::path pvd_path);

  // `dataset` should already exist; it is stored relative to the .pvd's folder (an absolute path
  // or one relative to the working directory is converted) so that the results folder can move.
  void add(double time_s, const std::filesystem::path& dataset);

  // Resuming a run (docs/checkpoints.md): the collection as it was, written out again at once, so
  // that the .pvd names exactly these datasets whatever a later, abandoned part of the run added.
  void restore(std::vector<Entry> entries);

  const std::vector<Entry>& entries() const { return entries_; }
  const std::filesystem::path& path() const { return path_; }

 private:
  void write(const std::vector<Entry>& entries) const;
  std::filesystem::path path_;
  std::vector<Entry> entries_;
};

}  // namespace shearbox
