#pragma once
// The contact law of DESIGN.md section 1 (Fig. 2 of the paper): a Voigt element (spring and
// dashpot in parallel) in the normal direction that never pulls, and a spring-dashpot with a
// Coulomb slider in the tangential direction. One set of constants per pair of materials.
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

namespace shearbox {

struct ContactLaw {
  double kn = 0.0;     // normal spring, N/m (per metre of depth)
  double ks = 0.0;     // tangential spring, N/m
  double eta_n = 0.0;  // normal dashpot, kg/s (N s/m)
  double eta_s = 0.0;  // tangential dashpot, kg/s
  double mu = 0.0;     // Coulomb friction coefficient of the slider, -
};

// Damping constant that makes a mode of stiffness k and effective mass m critically damped
// (zeta = 1): eta = 2 sqrt(m k). Table 1 uses eta = sqrt(2 m k), i.e. zeta = 1 for a grain pair
// (m_eff = m/2) with the grain mass m.
inline double critical_damping(double k, double m_eff) {
  return 2.0 * std::sqrt(m_eff * k);
}

// Material index pairs -> law; symmetric. Materials are shared by grains and walls.
class ContactLawTable {
 public:
  ContactLawTable() : ContactLawTable(0) {}
  explicit ContactLawTable(std::size_t materials)
      : n_(materials), laws_(materials * materials), set_(materials * materials, false) {}
  std::size_t materials() const { return n_; }
  void set(std::size_t a, std::size_t b, const ContactLaw& law) {
    laws_[a * n_ + b] = law;
    laws_[b * n_ + a] = law;
    set_[a * n_ + b] = set_[b * n_ + a] = true;
  }
  bool has(std::size_t a, std::size_t b) const { return set_[a * n_ + b]; }
  const ContactLaw& get(std::size_t a, std::size_t b) const { return laws_[a * n_ + b]; }
  std::size_t index(std::size_t a, std::size_t b) const { return a * n_ + b; }
  const ContactLaw& at(std::size_t index) const { return laws_[index]; }
  const ContactLaw* data() const { return laws_.data(); }

 private:
  std::size_t n_;
  std::vector<ContactLaw> laws_;
  std::vector<bool> set_;
};

}  // namespace shearbox
