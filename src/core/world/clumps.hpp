#pragma once
// Multi-sphere clumps: rigid bodies made of member spheres, integrated here for the World through
// the BodyDynamics hook.
//
// Mass properties are those of the union of the spheres (overlaps counted once), by
// inclusion-exclusion: spheres minus the lenses of overlapping pairs, both exact (spherical caps),
// plus the remainder where three or more spheres overlap, integrated on lines parallel to z
// through an N x N grid over the triple-overlap region, each line exactly (chords merged).
// Without mutually overlapping triples the result is exact; otherwise error_estimate = the change
// on halving N (N = 256: ~1e-5 or better, checked against a fine voxel count in test_clumps).
//
// Integration (per body): velocity Verlet for the centre of mass; for rotation the state is the
// orientation q (body -> space) and the angular momentum L in the space frame. A step is kick
// (L += dt/2 T) - free rotation - kick. The free rotation is a NO_SQUISH-like symplectic
// splitting (Miller et al., J. Chem. Phys. 116, 8649, 2002) of the rotor Hamiltonian written as
// |L|^2 / 2 I1 (a Casimir, rotated exactly: about L at |L| / I1) plus the axis terms
// pi_k^2 (1/I_k - 1/I1) / 2 for k = 0, 2, applied as exact rotations about body axes in the
// symmetric order R2(dt/2) R0(dt) R2(dt/2). Every piece is an exact flow of part of H, so the
// scheme is symplectic and time reversible, keeps L in space to round-off, bounds the energy
// error at O((w dt)^2) without drift, and is exact for spherical and symmetric tops.
//
// Members carry the clump's mass (and the mean principal moment as a representative inertia), so
// contact damping sees the body's mass. The neighbour list skips pairs of one body.
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "world/body_dynamics.hpp"

namespace YAML {
class Node;
}

namespace regolith {

class World;

// Volume, centroid and inertia about the centroid of a union of spheres, per unit density.
struct UnionMassProperties {
  double volume = 0;
  Vec3 centroid = Vec3::Zero();
  Mat3 inertia = Mat3::Zero();
  bool exact = true;          // no three spheres overlap mutually
  double error_estimate = 0;  // relative (volume and inertia), 0 when exact
};
UnionMassProperties union_mass_properties(const std::vector<Vec3>& centres, const std::vector<double>& radii,
                                          int resolution = 256);

// A clump shape. Spheres are stored in the body frame: origin at the centre of mass, axes along
// the principal axes (moments ascending), so the body inertia is diagonal.
//
// YAML (config/clumps/*.yaml):
//   name: fjs1_elongated
//   units: m | mm | um            (default m)
//   spheres:                      (in any frame; the body frame is derived)
//     - [x, y, z, radius]
struct ClumpTemplate {
  std::string name;
  std::vector<Vec3> offsets;   // body frame
  std::vector<double> radii;
  double volume = 0;           // of the union, m^3
  Vec3 moments = Vec3::Zero(); // principal moments per unit density (m^5), ascending
  Vec3 file_centroid = Vec3::Zero();        // centre of mass in the frame the spheres were given in
  Quat file_rotation = Quat::Identity();    // body -> that frame
  bool exact = true;
  double error_estimate = 0;
  double bounding_radius = 0;  // of the member spheres about the centre of mass

  static ClumpTemplate from_spheres(const std::string& name, const std::vector<Vec3>& centres,
                                    const std::vector<double>& radii, int resolution = 256);
  static ClumpTemplate from_yaml(const YAML::Node& n, const std::string& where = "clump");
  static ClumpTemplate load(const std::string& path);
  // YAML with the spheres in the body frame (and the derived properties as comments).
  std::string to_yaml() const;
  void save(const std::string& path) const;
  ClumpTemplate scaled(double s) const;  // lengths x s (volume s^3, moments s^5)
  double equivalent_diameter() const;    // of the sphere of equal volume
  // Pose of the body frame for a pose of the template's own (file) frame.
  Quat body_orientation(const Quat& file_orientation) const { return file_orientation * file_rotation; }
  Vec3 body_position(const Vec3& file_origin, const Quat& file_orientation) const {
    return file_origin + file_orientation * file_centroid;
  }
};

// Clump shapes mixed by number, as a sample of a soil's grains falls into shape classes (seed
// 000's four). A mix file (config/clumps/fjs1_mix.yaml):
//   classes:                      (at least one)
//     - template: fjs1_flat.yaml  (a ClumpTemplate file, relative to the mix file)
//       fraction: 0.25            (> 0, by number; the fractions sum to 1)
// A ClumpTemplate file loads as a mix of one class.
struct ClumpMix {
  std::vector<ClumpTemplate> templates;
  std::vector<double> fractions;  // by number, summing to 1
  // std::invalid_argument naming the file and key for a malformed mix or template.
  static ClumpMix load(const std::string& path);
  // The class a uniform number u in [0, 1) falls into (fractions taken in order).
  std::size_t pick(double u) const;
  // Every class scaled to the equivalent diameter d (of the sphere of equal volume); returns the
  // radius, about a clump's centre of mass, of the sphere that holds the widest class.
  double scale_to_equivalent_diameter(double d);
};

// The inverse moments free_rotation uses, once per body instead of every step.
struct RotorCoeffs {
  Vec3 inv_I = Vec3::Zero();  // 1 / I_k
  double axis0 = 0, axis2 = 0;  // 1/I_0 - 1/I_1, 1/I_2 - 1/I_1
  explicit RotorCoeffs(const Vec3& I = Vec3::Ones())
      : inv_I(1 / I[0], 1 / I[1], 1 / I[2]), axis0(1 / I[0] - 1 / I[1]), axis2(1 / I[2] - 1 / I[1]) {}
};

// The free rotations of a run of up to kLanes bodies, side by side (structure of arrays), so that
// the lanes run in SIMD registers; a lane's result is that of free_rotation for its body alone.
struct RotorLanes {
  static constexpr int kLanes = 8;
  double w[kLanes], x[kLanes], y[kLanes], z[kLanes];  // q, body -> space
  double p0[kLanes], p1[kLanes], p2[kLanes];          // pi, the angular momentum in the body frame
  double axis0[kLanes], axis2[kLanes], inv_I1[kLanes]; // of each body's RotorCoeffs
  void set(int lane, const Quat& q, const Vec3& pi, const RotorCoeffs& c);
  void clear();  // every lane a body at rest (it stays so)
  Quat quat(int lane) const { return Quat(w[lane], x[lane], y[lane], z[lane]); }
  void rotate(double dt);
};

class ClumpSet : public BodyDynamics {
 public:
  // Exact per-body state for checkpoints (force/torque: the loads of the last step, which the
  // next first kick uses).
  struct State {
    Vec3 x, v;    // centre of mass
    Quat q;       // body -> space
    Vec3 L;       // angular momentum about the centre of mass, space frame
    Vec3 force, torque;
  };

  // The World's ClumpSet, installed on first use (throws if other body dynamics are installed).
  static ClumpSet& of(World& w);

  int add_template(const ClumpTemplate& t);
  int templates() const { return int(templates_.size()); }
  const ClumpTemplate& clump_template(int i) const { return templates_.at(std::size_t(i)); }

  // Adds a clump whose body frame sits at (x, q): its members become particles of `material`
  // with body = the returned clump index. omega: angular velocity in the space frame.
  int add(World& w, int template_index, int material, const Vec3& x, const Quat& q = Quat::Identity(),
          const Vec3& v = Vec3::Zero(), const Vec3& omega = Vec3::Zero());

  void first_half(Particles& p, double dt) override;
  void second_half(Particles& p, double dt, const Vec3& gravity) override;
  double kinetic_energy() const override;
  std::size_t bodies() const override { return state_.size(); }
  void reordered(const std::vector<std::uint32_t>& order) override;
  bool members_contiguous(const Particles& p) override;
  void first_half_rows(Particles& p, long lo, long hi, double dt) override;
  void second_half_rows(Particles& p, long lo, long hi, double dt, const Vec3& gravity) override;
  double travel_bound(std::size_t b, double dt) const override;

  const State& state(std::size_t b) const { return state_.at(slot(b)); }
  std::vector<State> states() const;  // by body index
  // Restores states saved by states() on an identically built set and re-places the members.
  void restore(const std::vector<State>& s, Particles& p);
  double mass(std::size_t b) const { return body_.at(slot(b)).mass; }
  Vec3 principal_moments(std::size_t b) const { return body_.at(slot(b)).I; }  // kg m^2
  int template_of(std::size_t b) const { return body_.at(slot(b)).tmpl; }
  Mat3 rotation(std::size_t b) const { return state_.at(slot(b)).q.toRotationMatrix(); }
  Vec3 angular_velocity(std::size_t b) const;  // space frame
  Mat3 inertia_space(std::size_t b) const;     // about the centre of mass, space frame
  // Particle indices of a body's members (kept valid when World removes free spheres).
  std::vector<std::size_t> members(std::size_t b) const;
  // Removes the bodies for which drop(body index) is true, with their member spheres, from this
  // set and from w (whose ClumpSet this is); the bodies kept are renumbered 0, 1, ... in their
  // order and keep their state to the bit. Returns the number of bodies removed. Between steps.
  std::size_t remove_if(World& w, const std::function<bool(std::size_t)>& drop);
  // What rebuilds the set in another world (a checkpoint restored into a world without clumps):
  // the templates, and per body (by index) its template and its members' particle ids in member
  // order.
  struct Composition {
    std::vector<ClumpTemplate> templates;
    std::vector<int> body_template;
    std::vector<std::vector<std::uint64_t>> member_ids;
  };
  Composition composition() const;
  // Installs a set of that composition in w (which has no body dynamics, or an empty ClumpSet
  // (no bodies) that this one replaces), whose particles (with these ids, their body index,
  // material, mass and inertia) are already in place; the states are then restore()'s. Throws
  // std::invalid_argument when a member id is missing or the composition is inconsistent.
  static ClumpSet& adopt(World& w, const Composition& c);
  // Sets x, v, w of every member from its body.
  void place_members(Particles& p);
  void set_threads(int t) { threads_ = t < 1 ? 1 : t; }
  // The gravity of the first kick, before a second_half has passed one (taken from the World
  // when a clump is added).
  void set_gravity(const Vec3& g) { gravity_ = g; }

 private:
  struct Body {
    int tmpl;
    double mass;
    Vec3 I;               // principal moments, kg m^2
    std::size_t first, count;  // members: [first, first + count) of the member arrays
    RotorCoeffs rotor;    // of I
  };
  // A body of template ti (T) and material density rho, its members from index_[first]: the one
  // derivation of its mass properties (add, adopt).
  static Body body_of_template(int ti, const ClumpTemplate& T, double rho, std::size_t first);
  // row: the first member's row when the members are consecutive rows, kIndexed: from index_
  static constexpr std::size_t kIndexed = ~std::size_t(0);
  // The per-body arrays (body_, state_, fresh_, the member runs of index_ and id_) are kept in
  // slots, in the order of the bodies' first rows after each sort of the World, so that the
  // fused pass, which meets the bodies in row order, reads their states in memory order rather
  // than at random; a body's index (p.body, the public calls) maps to its slot. Per body the
  // arithmetic does not depend on its slot: the same bits whatever the slot order.
  std::size_t slot(std::size_t b) const { return slot_.at(b); }
  // The half steps of a run of up to RotorLanes::kLanes bodies (slots; rows: each one's first
  // member row, or kIndexed), each in phases over the whole run: the first half kicks and drifts
  // every body (first_kick_drift), rotates them side by side (RotorLanes), then places their
  // members; the second half gathers and kicks every body (second_motion), then places.
  void first_kick_drift(const Particles& p, std::size_t s, std::size_t row, double dt);
  void first_half_run(Particles& p, const std::size_t* slots, const std::size_t* rows, int m, double dt);
  void second_motion(const Particles& p, std::size_t s, std::size_t row, double dt, const Vec3& g);
  void gather_body(const Particles& p, std::size_t s, const Vec3& g, std::size_t row = kIndexed);
  void remap(const Particles& p);
  void place(Particles& p, std::size_t s, bool positions, std::size_t row = kIndexed) const;
  void order_slots_by_row();
  // The per-slot arrays remade from the old slots `from` (new slot t is old slot from[t]), each
  // body taking the index renumber[old index]; bodies not in `from` are dropped.
  void take_slots(const std::vector<std::uint32_t>& from, const std::vector<long>& renumber);

  std::vector<ClumpTemplate> templates_;
  std::vector<double> reach_;            // per template: largest member offset from the centre of mass
  std::vector<Body> body_;
  std::vector<State> state_;
  std::vector<std::size_t> index_;       // member particle indices
  std::vector<std::uint64_t> id_;        // member particle ids (to follow renumbering)
  Vec3 gravity_ = Vec3::Zero();
  std::vector<char> fresh_;              // loads not gathered yet (added since the last step)
  struct Travel {                       // travel_bound for dt, from the last second half
    double dt = std::numeric_limits<double>::quiet_NaN(), bound = 0;  // (none yet: matches no dt)
  };
  std::vector<Travel> travel_;
  double travel_of(std::size_t s, double dt) const;
  std::vector<std::uint32_t> slot_;      // body index -> slot
  std::vector<std::uint32_t> body_of_;   // slot -> body index
  int threads_ = 1;
};

// Rotates (q, body angular momentum pi) freely for dt by the splitting above (exposed for tests).
void free_rotation(Quat& q, Vec3& body_L, const Vec3& I, double dt);
void free_rotation(Quat& q, Vec3& body_L, const RotorCoeffs& c, double dt);

}  // namespace regolith
