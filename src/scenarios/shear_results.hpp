#pragma once
// What a direct-shear test reports (as ASTM D3080 asks): the peak shear stress with the
// horizontal and vertical displacements at which it occurs, the residual shear stress, and the
// normal stress actually carried across the shear plane.
#include <stdexcept>
#include <vector>

#include <nlohmann/json.hpp>

#include "scenarios/shear_box_probes.hpp"

namespace shearbox {

class ShearResults {
 public:
  // kn: the grain-grain normal stiffness as run, for the stiffness number kn/(sigma L).
  explicit ShearResults(double kn) : kn_(kn) {}
  void add(double shear_displacement, const ShearBoxProbes::Stresses& s) {
    d_.push_back(shear_displacement);
    rows_.push_back(s);
  }
  nlohmann::json summary() const;
  // Checkpoints: the rows so far.
  void save(ByteWriter& out) const {
    out.put_vector(d_);
    out.put(std::uint64_t(rows_.size()));
    for (const auto& s : rows_)
      for (double v : {s.wall, s.upper_box, s.plane, s.normal_plane, s.lid, s.lid_displacement, s.inertial}) out.put(v);
  }
  void load(ByteReader& in) {
    d_ = in.get_vector<double>();
    const auto n = std::size_t(in.get<std::uint64_t>());
    if (n != d_.size()) throw std::runtime_error("the shear results' rows do not match their displacements");
    rows_.assign(n, {});
    for (auto& s : rows_)
      for (double* v : {&s.wall, &s.upper_box, &s.plane, &s.normal_plane, &s.lid, &s.lid_displacement, &s.inertial})
        *v = in.get<double>();
  }

 private:
  double kn_;
  std::vector<double> d_;
  std::vector<ShearBoxProbes::Stresses> rows_;
};

}  // namespace shearbox
