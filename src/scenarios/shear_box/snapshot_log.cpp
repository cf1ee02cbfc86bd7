#include "scenarios/shear_box/snapshot_log.hpp"

#include <cstdint>
#include <utility>

#include "scenarios/shear_box/shear_box_probes.hpp"

namespace shearbox {

void capture_box(const World& world, const ShearBoxSpec& spec, SnapshotState& state) {
  capture_snapshot(world, state);
  state.surface = surface_profile(world, spec);
}

SnapshotLog::SnapshotLog(const std::filesystem::path& out, CsvMode mode)
    : folder_(out / "snapshots"),
      index_((std::filesystem::create_directories(folder_), folder_ / "index.csv"),
             {"index", "time_s", "shear_displacement_mm", "label"}, mode),
      grains_(out / "grains.pvd"),
      contacts_(out / "contacts.pvd") {}

SnapshotLog::Saved SnapshotLog::read(ByteReader& in) {
  Saved s;
  s.next = in.get<int>();
  for (auto* list : {&s.grains, &s.contacts}) {
    const auto n = std::size_t(in.get<std::uint64_t>());
    for (std::size_t k = 0; k < n; ++k) {
      const double t = in.get<double>();
      list->push_back({t, in.get_string()});
    }
  }
  return s;
}

void SnapshotLog::restore(Saved s) {
  next_ = s.next;
  grains_.restore(std::move(s.grains));
  contacts_.restore(std::move(s.contacts));
}

void SnapshotLog::save(ByteWriter& out) const {
  out.put(next_);
  for (const PvdCollection* c : {&grains_, &contacts_}) {
    out.put(std::uint64_t(c->entries().size()));
    for (const PvdCollection::Entry& e : c->entries()) {
      out.put(e.time_s);
      out.put(e.file);
    }
  }
}

void SnapshotLog::write(const World& world, const ShearBoxSpec& spec, double displacement, const std::string& label) {
  capture_box(world, spec, now_);
  write(now_, displacement, label);
}

void SnapshotLog::write(const SnapshotState& state, double displacement, const std::string& label) {
  run_both(true, [&] { format_and_write(state, SnapshotShare::first); },
           [&] { format_and_write(state, SnapshotShare::second); });
  add(state.time, displacement, label);
}

void SnapshotLog::write_share(const World& world, const ShearBoxSpec& spec, int thread, bool team) {
  if (thread == 0) guarded(0, [&] { capture_box(world, spec, now_); });
  if (team) barrier_.wait(thread);  // the state is captured
  const SnapshotShare share = !team ? SnapshotShare::all : thread == 0 ? SnapshotShare::first : SnapshotShare::second;
  guarded(thread, [&] { format_and_write(now_, share); });
}

void SnapshotLog::list(double displacement, const std::string& label) {
  for (std::exception_ptr& e : error_)
    if (e) std::rethrow_exception(std::exchange(e, nullptr));
  add(now_.time, displacement, label);
}

void SnapshotLog::format_and_write(const SnapshotState& state, SnapshotShare share) {
  const SnapshotPaths paths{folder_, next_};
  format_snapshot(state, paths, share, text_);
  write_snapshot_text(text_, paths, share);
}

void SnapshotLog::add(double time, double displacement, const std::string& label) {
  const SnapshotPaths paths{folder_, next_};
  index_.row({std::int64_t(next_), time, displacement * 1e3, label});
  grains_.add(time, paths.grains_vtp());
  contacts_.add(time, paths.contacts_vtp());
  ++next_;
}

}  // namespace shearbox
