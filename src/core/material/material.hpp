#pragma once
// Materials (bulk properties of one solid) and interactions (properties of a pair of surfaces).
// Seed 001 gives particle-particle and particle-boundary interaction parameters separately
// (its Table 2), so interaction properties belong to a pair of materials, not to one material.
#include <string>
#include <vector>

namespace regolith {

struct Material {
  std::string name = "regolith";
  double density = 2900.0;          // kg/m^3 (solid grain density)
  double youngs_modulus = 45e6;     // Pa
  double poisson_ratio = 0.3;       // (-1, 0.5]
  void validate(const std::string& where) const;  // throws std::invalid_argument naming the key
};

// Surface-pair properties. Every field is used by at least one sub-model; the contact model's
// registry says which.
struct Interaction {
  double restitution = 0.5;               // normal coefficient of restitution (0, 1]
  double friction = 0.5;                  // Coulomb (static) friction coefficient f
  double rolling_friction = 0.0;          // rolling resistance coefficient f_r (seed 001 eq. 23)
  double tangential_stiffness_ratio = 1;  // r_K of seed 001 eq. 20
  double hysteretic_lambda = 0.001;       // lambda of seed 001 eq. 2
  double surface_energy = 0.0;            // J/m^2, JKR (seed 000 Table 1); work of adhesion = 2*gamma
  double adhesive_distance = 0.0;         // m, delta_adh of seed 001
  double adhesive_force_fraction = 0.0;   // f_adh of seed 001
  void validate(const std::string& where) const;
};

// The set of materials and the interaction of every pair (symmetric).
class MaterialTable {
 public:
  int add(const Material& m);  // returns its index
  int size() const { return static_cast<int>(materials_.size()); }
  const Material& material(int i) const { return materials_.at(i); }
  Material& material(int i) { return materials_.at(i); }
  int find(const std::string& name) const;  // -1 when absent
  void set_default_interaction(const Interaction& x) { default_ = x; }
  void set_interaction(int a, int b, const Interaction& x);
  const Interaction& interaction(int a, int b) const;
  void validate() const;

 private:
  std::vector<Material> materials_;
  Interaction default_;
  std::vector<std::pair<std::pair<int, int>, Interaction>> overrides_;
};

}  // namespace regolith
