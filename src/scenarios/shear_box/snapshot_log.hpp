#pragma once
// A shear-box run's snapshots: their files (output/snapshot_writer.hpp), snapshots/index.csv and
// the two ParaView collections (grains.pvd, contacts.pvd), kept in step, and kept in checkpoints.
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

#include "engine/byte_stream.hpp"
#include "engine/parallel.hpp"
#include "engine/world.hpp"
#include "output/csv_writer.hpp"
#include "output/pvd_collection.hpp"
#include "output/snapshot_state.hpp"
#include "output/snapshot_writer.hpp"
#include "scenarios/shear_box/shear_box.hpp"

namespace shearbox {

// The state a snapshot of the box writes: the world's records and the free surface over the box.
void capture_box(const World& world, const ShearBoxSpec& spec, SnapshotState& state);

class SnapshotLog {
 public:
  SnapshotLog(const std::filesystem::path& out, CsvMode mode);

  // Checkpoints: the next index and both collections' entries (index.csv is cut back and
  // appended to like the other files).
  struct Saved {
    int next = 0;
    std::vector<PvdCollection::Entry> grains, contacts;
  };
  static Saved read(ByteReader& in);
  void restore(Saved s);
  void save(ByteWriter& out) const;

  // A snapshot of `world` now.
  void write(const World& world, const ShearBoxSpec& spec, double displacement, const std::string& label);
  // A snapshot of a captured state (the failure tracker's), its files formatted and written by
  // two threads when the program has them.
  void write(const SnapshotState& state, double displacement, const std::string& label);

  // The same for a step inside World::run, in two calls: write_share() by each thread of the
  // world's team in its each_thread (thread 0 captures the state, then it formats and writes the
  // CSVs and thread 1 the VTP files; alone, all five), then list() in its after().
  void write_share(const World& world, const ShearBoxSpec& spec, int thread, bool team);
  void list(double displacement, const std::string& label);

 private:
  // each_thread must not throw: list() does.
  template <class Work>
  void guarded(int thread, Work&& work) {
    try {
      work();
    } catch (...) {
      if (!error_[thread]) error_[thread] = std::current_exception();
    }
  }
  // One share's files, formatted and written: each thread writes its own.
  void format_and_write(const SnapshotState& state, SnapshotShare share);
  // Lists the snapshot just written, once all its files are.
  void add(double time, double displacement, const std::string& label);

  std::filesystem::path folder_;
  CsvWriter index_;
  PvdCollection grains_, contacts_;
  int next_ = 0;
  // Their memory reused by every snapshot: fresh pages cost as much as the digits.
  SnapshotState now_;
  SnapshotText text_;
  std::exception_ptr error_[2];
  PairBarrier barrier_;  // spins, as the step's own barriers do (engine/parallel.hpp)
};

}  // namespace shearbox
