#pragma once
// The linear parallel bond of PFC (Potyondy & Cundall 2004), as seed 002 writes it (eqs. 1-6): a
// cement disc of radius R = lambda min(R_A, R_B) between two particles, a bed of normal and shear
// springs of stiffness k_n, k_s per unit area, acting in parallel with the contact model.
//
//   area, inertias        A = pi R^2,  I = pi R^4 / 4,  J = pi R^4 / 2
//   force increments      F_n += k_n A dU_n,  F_s += k_s A dU_s           (eq. 1), dU = V dt (eq. 2)
//   moment increments     M_t += k_s J dtheta_n,  M_b += k_n I dtheta_s  (eqs. 3-5),
//                         dtheta = (w_B - w_A) dt
//   edge stresses         sigma = F_n / A + beta |M_b| R / I,  tau = |F_s| / A + beta |M_t| R / J
//   breakage              sigma >= sigma_c (tension), or tau >= tau_c = c - (F_n / A) tan(phi)
//                         (shear; eq. 6). A broken bond carries nothing from that step on.
//
// Sign convention: n is the unit vector from A to B; F_n > 0 is tension (the bond pulls A towards
// B); dU is the velocity of B's side of the contact point relative to A's side times dt, so
// dU_n > 0 opens the bond. F_s, M_t n + M_b are the force and moment the bond applies to A; B gets
// the opposite (and the moment of F_s about its own centre). The contact point lies mid-way in the
// gap: x_c = x_A + (R_A + g / 2) n. A bond is created stress-free (all forces zero), like PFC's.
// As the pair turns, the shear force and bending moment are rotated with the normal (the shortest
// rotation from the old normal to the new one).
//
// The bond model is a ForceHook (world/force_hook.hpp): World::add_force_hook(model). It keeps
// its bonds keyed by Particles::id, so the engine's spatial re-sorting of indices does not disturb
// it: the id -> index map is rebuilt when World::reorders() or the particle count changes (and
// whenever a cached index no longer holds the id). A bond whose particle was removed is dropped
// (state Lost).
#include <cstdint>
#include <functional>
#include <set>
#include <string>
#include <vector>

#include "world/force_hook.hpp"
#include "base/types.hpp"

namespace YAML {
class Node;
}

namespace regolith {

struct Particles;

struct ParallelBondParams {
  double normal_stiffness = 1.0e8;   // k_n, Pa/m (normal stress per unit opening); seed 002 Table 1
  double shear_stiffness = 0.85e8;   // k_s, Pa/m
  double radius_multiplier = 1.0;    // lambda > 0: R = lambda min(R_A, R_B)
  double normal_strength = 1.0e5;    // sigma_c, Pa (tensile strength)
  double shear_strength = 1.0e5;     // c, Pa (cohesion of the shear strength)
  double friction_angle_deg = 0.0;   // phi in [0, 90): tau_c = c - sigma_n tan(phi), sigma_n = F_n / A
  double moment_factor = 1.0;        // beta in [0, 1]: share of the moment in the edge stresses
  double creation_gap = 0.0;         // m: bond_pairs_within() bonds pairs with a surface gap <= this

  void validate(const std::string& where = "bond") const;  // std::invalid_argument naming the key
  // Reads the keys above (unknown keys are an error naming them); absent keys keep their value.
  void read_yaml(const YAML::Node& n, const std::string& where = "bond");
  std::string to_yaml() const;  // flow map of every key (17 digits)
  // Named access for sweeps: normal_stiffness, shear_stiffness, radius_multiplier, ...
  static const std::vector<std::string>& names();
  double* field(const std::string& name);  // nullptr for an unknown name
};

struct ParallelBond {
  enum class State : std::uint8_t { Intact, BrokenTension, BrokenShear, Lost };
  std::uint64_t id_a = 0, id_b = 0;  // Particles::id of the two ends, id_a < id_b
  double radius = 0, area = 0, inertia = 0, polar = 0;  // R, A, I, J
  double fn = 0;                     // normal force, tension positive (N)
  Vec3 fs = Vec3::Zero();            // shear force on A (N)
  double mt = 0;                     // twisting moment on A about n (N m)
  Vec3 mb = Vec3::Zero();            // bending moment on A (N m)
  Vec3 n = Vec3::Zero();             // unit normal A -> B at the last evaluation
  Vec3 point = Vec3::Zero();         // contact point at the last evaluation
  double sigma = 0, tau = 0;         // edge stresses at the last evaluation (Pa)
  double tau_limit = 0;              // tau_c at the last evaluation (Pa)
  State state = State::Intact;
  double broken_at = -1;             // simulated time of breakage (s), -1 while intact
  bool intact() const { return state == State::Intact; }
};

class ParallelBondModel : public ForceHook {
 public:
  explicit ParallelBondModel(const ParallelBondParams& p = {});
  const ParallelBondParams& params() const { return params_; }

  // Bonds every pair of the world's particles whose surface gap is <= gap (default
  // params().creation_gap; 0 = touching or overlapping only) and that is not bonded yet; filter(i,
  // j), when given, may veto a pair (current indices). Cell-list search, O(N). Returns how many
  // bonds were created.
  std::size_t bond_pairs_within(const World& w, double gap = -1,
                                const std::function<bool(std::size_t, std::size_t)>& filter = {});
  // One bond between the particles now at indices i and j (false when they are already bonded or
  // i == j). The bond radius uses the current radii.
  bool add_bond(const World& w, std::size_t i, std::size_t j);

  void add_forces(World& w, double dt) override;
  std::string name() const override { return "parallel_bond"; }

  std::size_t size() const { return bonds_.size(); }
  std::size_t intact() const { return intact_; }
  std::size_t broken() const { return broken_tension_ + broken_shear_; }
  std::size_t broken_in_tension() const { return broken_tension_; }
  std::size_t broken_in_shear() const { return broken_shear_; }
  std::size_t lost() const { return lost_; }
  const std::vector<ParallelBond>& bonds() const { return bonds_; }
  // Called once for each bond as it breaks (state tells how), after its state is set.
  std::function<void(const ParallelBond&)> on_break;

  // Stiffest bond spring against the lighter particle: the period pi / sqrt(k / m*) of the bed of
  // springs (normal k_n A, or the shear spring acting on rotation, 2.5 k_s A, as World does for
  // contacts), the smallest over intact bonds; +inf with none. Keep dt well below it.
  double critical_time_step(const Particles& p) const;
  double max_normal_stiffness() const;  // max k_n A over intact bonds (N/m)
  // Index of the particle with this id in the current storage order (-1 when absent). Valid after
  // the last add_forces / bond_pairs_within on a world whose indices have not changed since.
  long index_of(std::uint64_t id) const { return id < index_.size() ? index_[id] : -1; }
  std::uint64_t index_rebuilds() const { return index_rebuilds_; }

 private:
  void refresh_index(const Particles& p, std::uint64_t reorders, bool force);
  bool has_bond(std::uint64_t a, std::uint64_t b) const;

  ParallelBondParams params_;
  std::vector<ParallelBond> bonds_;
  std::vector<long> index_;  // id -> current index (-1: absent)
  std::uint64_t seen_reorders_ = ~std::uint64_t(0), index_rebuilds_ = 0;
  std::size_t seen_size_ = 0;
  std::size_t intact_ = 0, broken_tension_ = 0, broken_shear_ = 0, lost_ = 0;
  std::set<std::pair<std::uint64_t, std::uint64_t>> pairs_;  // (id_a, id_b) of every bond
};

}  // namespace regolith
