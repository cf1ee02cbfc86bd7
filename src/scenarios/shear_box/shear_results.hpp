#pragma once
// What a direct-shear test reports (as ASTM D3080 asks): the peak shear stress with the
// horizontal and vertical displacements at which it occurs, the residual shear stress, and the
// normal stress actually carried across the shear plane.
#include <stdexcept>
#include <vector>

#include <nlohmann/json.hpp>

#include "scenarios/shear_box/shear_box_probes.hpp"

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
    out.put_vector(rows_);
  }
  void load(ByteReader& in) {
    d_ = in.get_vector<double>();
    rows_ = in.get_vector<ShearBoxProbes::Stresses>();
    if (rows_.size() != d_.size()) throw std::runtime_error("the shear results' rows do not match their displacements");
  }

 private:
  double kn_;
  std::vector<double> d_;
  std::vector<ShearBoxProbes::Stresses> rows_;
};

}  // namespace shearbox
