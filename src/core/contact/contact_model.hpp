#pragma once
// A contact model is a composition of sub-models in fixed slots, evaluated in a fixed order
// (normal -> damping -> adhesion -> tangential -> rolling -> bond), in the manner of LAMMPS'
// refactored GRANULAR package. The same composition serves particle-particle and particle-wall
// contacts. Each sub-model is one row of the registry (registry.cpp): its slot, its name, the
// interaction parameters it reads and the per-contact history it needs.
#include <cstdint>
#include <string>
#include <vector>

#include "material/material.hpp"

namespace regolith {

enum class Slot { Normal, Damping, Tangential, Rolling, Adhesion, Bond };
enum class NormalModel { HystereticLinear, LinearDashpot, Hertz };
// How the normal dashpot coefficient follows from the restitution coefficient.
enum class DampingModel { None, Restitution, Seed001 };
enum class TangentialModel { None, MindlinDeresiewicz, LinearCoulomb, MindlinHistory };
enum class RollingModel { None, LinearSpringLimit, Epsd2 };
enum class AdhesionModel { None, Jkr, DistanceFraction, WeightFraction };
enum class BondModel { None, ParallelBond };  // bonds act through a force hook (world/parallel_bond.hpp)

struct SubModelInfo {
  Slot slot;
  const char* name;
  int code;                          // the enum value of its slot
  std::vector<const char*> params;   // Interaction fields it reads
  int history;                       // doubles of per-contact history
  const char* requires_normal;       // nullptr, or the normal model it only works with
  const char* summary;
};
const std::vector<SubModelInfo>& sub_model_registry();
const char* slot_name(Slot s);

// What the user chooses: one sub-model name per slot.
struct ContactModelSpec {
  std::string normal = "hertz";
  std::string damping = "restitution";
  std::string tangential = "mindlin_history";
  std::string rolling = "none";
  std::string adhesion = "none";
  std::string bond = "none";
};

// Interaction constants of a material pair that do not depend on particle size, precomputed once.
struct PairCoeffs {
  double e_star = 0;        // effective Young's modulus (seed 001 eq. 13)
  double g_star = 0;        // effective shear modulus 1/G* = (2-nu1)/G1 + (2-nu2)/G2
  double e1 = 0, e2 = 0;    // the two Young's moduli (for the linear stiffness E*L in series)
  double damping = 0;       // dimensionless dashpot constant: C = damping * sqrt(m* K)
  double unload_ratio = 1;  // K_nu / K_nl = 1/eps^2 (eq. 4)
  double lambda = 0.001;
  double friction = 0;
  double tangential_ratio = 1;
  double tangential_damping = 0;  // eta_T of eq. 16 (<= 0)
  double md_smax_factor = 0;      // f * ((1-nu1)/(2-nu1) + (1-nu2)/(2-nu2))^-1 (eq. 17)
  double rolling_friction = 0;
  double work_of_adhesion = 0;    // 2 * surface energy (Dupre, like surfaces)
  double adhesive_distance = 0;
  double adhesive_fraction = 0;
};

// History layout: offsets into each contact's history block (-1 when the slot keeps none).
struct HistoryLayout {
  int normal = -1, tangential = -1, rolling = -1, adhesion = -1, bond = -1;
  int stride = 0;
  // Bit c set: component c changes sign when the pair's two particles swap roles (the tangential
  // and rolling histories are vectors of the pair's relative motion; the normal and adhesion
  // ones are scalars), so a list may store a pair either way round (neighbor/neighbor_list.hpp).
  std::uint32_t odd = 0;
};

class ContactModel {
 public:
  ContactModel() = default;
  // Resolves names through the registry; throws std::invalid_argument naming the slot and the
  // choices for an unknown name or an impossible combination.
  explicit ContactModel(const ContactModelSpec& spec);

  // Precomputes the pair table of a material table; call again when materials change.
  void prepare(const MaterialTable& materials);

  const ContactModelSpec& spec() const { return spec_; }
  const HistoryLayout& layout() const { return layout_; }
  const PairCoeffs& pair(int a, int b) const { return pairs_[a * nmat_ + b]; }
  // Largest surface gap at which a pair still interacts (adhesion), for the neighbour cut-off.
  double max_interaction_gap(double r_max) const;

  NormalModel normal = NormalModel::Hertz;
  DampingModel damping = DampingModel::Restitution;
  TangentialModel tangential = TangentialModel::MindlinHistory;
  RollingModel rolling = RollingModel::None;
  AdhesionModel adhesion = AdhesionModel::None;
  BondModel bond = BondModel::None;

 private:
  ContactModelSpec spec_;
  HistoryLayout layout_;
  std::vector<PairCoeffs> pairs_;
  int nmat_ = 0;
  double max_adhesive_distance_ = 0, max_work_ = 0, min_e_star_ = 0;
};

// Restitution <-> dashpot constant maps (exact for the force laws used, see restitution.cpp).
double linear_damping_ratio_from_restitution(double e);  // Schwager & Poeschel, eqs. 7-9
double linear_restitution_from_damping_ratio(double eta);
double hertz_damping_from_restitution(double e);         // C_H / sqrt(m* K_H), exact (ODE)

}  // namespace regolith
