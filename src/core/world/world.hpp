#pragma once
// The DEM world: particles, walls, one contact model, gravity. Configure, initialise(), then
// step(). Velocity-Verlet integration as LIGGGHTS' nve/sphere; forces summed per thread and
// reduced in a fixed order, so a fixed thread count gives bit-identical runs.
#include <array>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "contact/contact_model.hpp"
#include "contact/kernel.hpp"
#include "geometry/wall.hpp"
#include "material/material.hpp"
#include "neighbor/neighbor_list.hpp"
#include "world/body_dynamics.hpp"
#include "world/force_hook.hpp"
#include "world/wall_screen.hpp"
#include "base/particles.hpp"

namespace regolith {

// Raised when a run turns unstable (NaN, a particle crossing too much of its radius in a step).
class SimulationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct WorldSettings {
  Vec3 gravity{0, 0, -9.81};       // m/s^2, any vector (Moon: 1.62, Mars: 3.71)
  double time_step = 0;            // s; 0 = time_step_safety x critical time step
  double time_step_safety = 0.2;   // fraction of the critical time step, in (0, 0.5]
  double skin = 0;                 // m; 0 = half the largest particle radius
  int threads = 1;
  double max_step_travel = 0.5;    // stop when a particle moves more than this x its radius per step
  // Spatial sorting: at neighbour rebuilds inside step(), particles are reordered along the cell
  // grid for memory locality (all per-particle arrays, pair and wall history follow; Particles::id
  // is kept, indices change; World::reorders() counts it; the members of a clump stay together, in
  // the rows of its first member's cell, and the clumps follow). Skipped for worlds of fewer than
  // spatial_sort_min particles and for body dynamics other than clumps.
  bool spatial_sort = true;
  std::size_t spatial_sort_min = 1024;
  // The fused pass of World::step (drift, forces and kick in one cache-friendly sweep) on the
  // steps where the last kick predicts no list rebuild; clumps take it too (each body is
  // integrated where the sweep reaches its member rows). Results are the same bits either way;
  // off only to measure or test it.
  bool fused_pass = true;
  // The wall loop visits only the particles that can reach a wall before the next list build
  // (World::WallReach), not every particle every step. The same bits either way; off only to
  // measure or test it.
  bool wall_reach = true;
  // The inner list's margin follows how long the list stands (World::choose_inner_margin): from
  // a fifth of the skin where grains are slow up to the whole skin in a falling stream. The same
  // bits either way while radii stay as they are (a protocol that grows them between list builds,
  // as the triaxial preparation does, budgets its rebuilds against a fixed margin and turns this
  // off); off also to measure or test it, or to keep a margin set on the list by hand
  // (NeighborList::set_inner_margin), which the next list build would otherwise replace.
  bool adaptive_inner_margin = true;
  // Time the phases of each step (World::phase_times()). The fused pass interleaves drift,
  // forces and kick, so a profiled step takes the plain loops (the same bits, somewhat slower).
  bool profile_phases = false;
  // Evaluate every contact with the general slot kernel (evaluate_contact) even where one of the
  // Hertzian fast paths covers the composition: the same physics to rounding, several times
  // slower; on only to check or diagnose the fast paths.
  bool force_general_kernel = false;
};

// Wall-clock seconds spent in each phase of step() while WorldSettings::profile_phases is on;
// pairs and finish are the first thread's share (the others run the same phases alongside).
struct PhaseTimes {
  double drift = 0;   // first half kick, drift, rebuild screens
  double sort = 0;    // spatial sorting at list rebuilds
  double list = 0;    // neighbour list rebuilds
  double inner = 0;   // inner list rebuilds
  double pairs = 0;   // particle-particle contacts (screen, law, scatter)
  double finish = 0;  // buffer reduction, wall contacts and the second half kick
  std::uint64_t steps = 0;
};

class World {
 public:
  World() = default;
  explicit World(const WorldSettings& s) : settings_(s) {}

  // Every non-const accessor that can move particles or change the lists drops the displacement
  // prediction of the last step (see step()), so that the next step's rebuild screen sees the
  // change; walls() does not (walls do not enter the neighbour lists).
  WorldSettings& settings() { return touched(settings_); }
  const WorldSettings& settings() const { return settings_; }
  MaterialTable& materials() { return touched(materials_); }
  const MaterialTable& materials() const { return materials_; }
  void set_contact_model(const ContactModelSpec& spec) { touched(spec_) = spec; }
  const ContactModel& contact_model() const { return model_; }

  int add_sphere(const Vec3& x, double radius, int material, const Vec3& v = Vec3::Zero());
  Wall& add_wall(std::unique_ptr<Wall> w);
  template <class W, class... A>
  W& emplace_wall(A&&... a) {
    return static_cast<W&>(add_wall(std::make_unique<W>(std::forward<A>(a)...)));
  }
  void set_body_dynamics(std::unique_ptr<BodyDynamics> b) { touched(bodies_) = std::move(b); }
  BodyDynamics* body_dynamics() { return touched(bodies_).get(); }
  const BodyDynamics* body_dynamics() const { return bodies_.get(); }
  // Extra forces (bonds, membranes) evaluated every step after pair and wall forces and before the
  // second half kick, in the order added (world/force_hook.hpp). The world shares ownership.
  void add_force_hook(std::shared_ptr<ForceHook> h) {
    if (!h) throw std::invalid_argument("force hook: null");
    touched(hooks_).push_back(std::move(h));
  }
  bool remove_force_hook(const ForceHook* h) {
    for (auto it = hooks_.begin(); it != hooks_.end(); ++it)
      if (it->get() == h) { hooks_.erase(it); return true; }
    return false;
  }
  const std::vector<std::shared_ptr<ForceHook>>& force_hooks() const { return hooks_; }

  // Validates everything, derives the time step, builds neighbour lists and the first forces.
  // Throws std::invalid_argument naming the setting at fault.
  void initialise();
  // The same between two steps of a running world whose grains were added, removed or resized
  // (a recycled bed window), except that the forces of the new state are evaluated with the
  // contact springs as they are: initialise() evaluates them as a step does, advancing every
  // touching pair's tangential and rolling springs by one step of its relative motion, which
  // mid-run would add that increment once more at each call.
  void reinitialise();
  bool initialised() const { return initialised_; }
  void step();
  void run(std::uint64_t steps) { for (std::uint64_t k = 0; k < steps; ++k) step(); }
  // Steps taken by the fused pass (drift, forces and kick swept together over the spatially
  // sorted rows, so that each particle's data is touched while it is in cache), and steps whose
  // fused drift found a particle past the full list's rebuild distance that the prediction had
  // not seen (state changed behind the world's back): the list is rebuilt at the next step. (A
  // particle past only the inner list's distance makes the next step rebuild that list, uncounted.)
  std::uint64_t fused_steps() const { return fused_steps_; }
  std::uint64_t prediction_misses() const { return prediction_misses_; }
  // Rows whose packed pair-loop copies the last fused pass kept in per-thread rings (KinView).
  std::size_t ring_rows() const { return ring_rows_; }
  // Largest |j - i| of a listed pair (i, j): how far in storage order a particle's partners lie.
  long pair_window() const { return window_; }
  const PhaseTimes& phase_times() const { return phases_; }

  // Critical time step of the current particles and materials (Rayleigh time for Hertz, the
  // spring period for linear laws), and the bound above which a user time step is refused.
  double critical_time_step() const;
  double max_stable_time_step() const { return 0.5 * critical_time_step(); }
  double dt() const { return dt_; }
  double time() const { return time_; }
  std::uint64_t steps() const { return steps_; }

  Particles& particles() { return touched(p_); }
  const Particles& particles() const { return p_; }
  std::vector<std::unique_ptr<Wall>>& walls() { return walls_; }
  const std::vector<std::unique_ptr<Wall>>& walls() const { return walls_; }
  NeighborList& neighbors() { return touched(nlist_); }
  const NeighborList& neighbors() const { return nlist_; }

  double kinetic_energy() const;           // translational + rotational, bodies included
  double max_speed() const;
  std::size_t touching_pairs() const { return touching_; }
  std::uint64_t reorders() const { return reorders_; }  // spatial sorts so far (indices changed)
  std::size_t memory_bytes() const;
  // Removes particles for which keep(i) is false, keeping order: free spheres only (a clump's
  // members stay; ClumpSet::remove_if removes whole clumps).
  std::size_t remove_particles_if_not(const std::function<bool(std::size_t)>& keep);

  // Per-particle wall contact history (one entry per touched wall feature).
  static constexpr int kMaxHistory = 16;
  struct WallContactState {
    int wall, feature;
    std::array<double, kMaxHistory> h;
  };
  std::vector<std::vector<WallContactState>>& wall_history() {
    wall_reach_.valid = false;
    return touched(wall_hist_);
  }
  const std::vector<std::vector<WallContactState>>& wall_history() const { return wall_hist_; }
  void restore_clock(double time, std::uint64_t steps) {
    touched(time_) = time;
    steps_ = steps;
  }
  // Checkpoint restart (io/checkpoint), after initialise(): installs saved neighbour lists with
  // their contact history and drops the thread partition derived from the lists it replaces.
  void restore_neighbors(const NeighborList::State& s) {
    touched(nlist_).restore(s);
    wall_reach_.valid = false;
    partition_builds_ = ~std::uint64_t(0);
  }
  // The threads' rows, [rows[t], rows[t+1]): balanced by the contact state at the last list
  // build, so a restart must install them (after restore_neighbors) to sum in the same order.
  // Ignored when they do not fit this world's thread count and particles.
  const std::vector<long>& thread_rows() const { return row_bounds_; }
  void restore_thread_rows(const std::vector<long>& rows);

 private:
  // Packed per-particle data of the pair loop (refreshed every step from Particles): predicted
  // velocities and mass in one 64-byte line. (The screen reads positions and radii from
  // Particles itself: a packed copy cost a write stream per step and gained nothing.)
  struct alignas(64) Kin {
    double v[3], m, w[3], pad;
  };
  // Where the loops of one thread find particle j's Kin. In the fused pass a Kin is written by
  // the drift and last read a window later, so a thread keeps its interior rows' Kin in a ring
  // of a window's size that stays in cache, instead of streaming a 64-byte line per particle
  // through memory every step; the other rows (and every row of the unfused pass) use kin_.
  struct KinView {
    const Kin* full = nullptr;
    Kin* ring = nullptr;
    std::size_t mask = 0, lo = 0, span = 0;  // rows [lo, lo + span) are at ring[row & mask]
    Kin& at(std::size_t j) const { return j - lo < span ? ring[j & mask] : const_cast<Kin&>(full[j]); }
    const Kin& operator[](std::size_t j) const { return at(j); }
  };
  KinView plain_kin() const { return KinView{kin_.data(), nullptr, 0, 0, 0}; }  // every row in kin_
  template <class T>
  T& touched(T& member) {
    predicted_ = false;
    return member;
  }
  void initialise(bool hold_springs);  // initialise (false), reinitialise (true)
  // One force evaluation. kick: the second half kick follows in the same pass (and predicts the
  // next drift's rebuild screen). fused: the drift of this step is swept along too (step()).
  void compute_forces(bool kick, bool fused = false);
  // First half kick and drift of free spheres [lo, hi), the packed copies, loads reset to gravity
  // (preset), and the rebuild screens against the list's build positions.
  // kin: where the packed copies go (kin_ unless the fused pass's view says otherwise).
  void drift_rows(long lo, long hi, bool preset, int& moved, int& moved_inner, const KinView* kin = nullptr);
  // Second half kick of [lo, hi), the instability screen and, with predict, the rebuild screens
  // of the next step's drift (computed exactly as drift_rows will).
  void kick_rows(long lo, long hi, bool predict, int& flagged, int& next_build, int& next_inner);
  void kick_after_hooks();  // second half kick + instability screen, when hooks ran after the forces
  // Bodies (clumps) in the fused pass, whose members lie in consecutive rows (body_rows_):
  // first half of the bodies whose first member row is in [lo, hi), with the exact rebuild
  // screens of their members (the fused drift's safety net).
  void start_bodies(long lo, long hi, int& moved, int& moved_inner);
  // The bodies whose last member row is in [lo, hi): with second, their second half; then the
  // instability screen of their members and, with predict, the rebuild screens of the next
  // first half (from BodyDynamics::travel_bound).
  void finish_bodies(long lo, long hi, bool second, bool predict, int& flagged, int& next_build, int& next_inner);
  template <class Rows>
  void sweep_rows(int& a, int& b, Rows rows);  // rows(lo, hi, a, b) on the threads (world.cpp)
  void check_stability() const;
  void refresh_packed();
  void sort_particles();
  void prepare_partition();
  void derive_partition_windows();  // from row_bounds_ and the list: buffers, window_, zones_
  // The inner list's margin, chosen at each list build from the steps the last list stood
  // (world.cpp; WorldSettings::adaptive_inner_margin).
  void choose_inner_margin();
  // The rows that may touch a wall before the next list build: every particle whose position at
  // the build lies within reach of a wall's screen (world/wall_screen.hpp, as the walls stood
  // when the set was made) by the list's rebuild distance, one step's largest travel and an
  // allowance for the walls' own travel, plus every particle holding wall history. The others
  // would be screened out one by one (wall_forces_range): skipping them as a set changes no bit.
  // Made again at a list build, when a wall moves past the allowance, turns, appears, goes or is
  // switched, and whenever wall history is set from outside.
  struct WallReach {
    std::vector<std::uint32_t> rows;  // ascending
    bool valid = false;
    std::uint64_t builds = 0;  // nlist_.builds() when made
    std::size_t n = 0;
    double gap = 0, allowance = 0;
    std::vector<const Wall*> walls;
    std::vector<char> enabled;
    std::vector<WallScreen> screens;  // the walls' screens when made
  };
  // Whether every enabled wall has a screen (and at most eight do); then wall_reach_ is made
  // valid for this evaluation and its rows are what wall_forces_range visits.
  bool update_wall_reach(const std::vector<WallScreen>& planes);
  // fast: the Hertz-Mindlin coefficients per material pair when the fast path applies (the same
  // law as the general kernel, written out), else null. reach: the rows to visit (ascending;
  // null: all of [lo, hi)).
  void wall_forces_range(long lo, long hi, int tid, const WallScreen* planes, const HertzMindlinCoeffs* fast,
                         const std::vector<std::uint32_t>* reach);
  // Rows [lo, hi) of thread tid, whose own particles are [own_lo, own_hi): partners outside
  // those go to the thread's buffer.
  template <class Law>
  std::size_t pair_rows(const Law& law, long lo, long hi, long own_lo, long own_hi, int tid);
  template <bool Rolling, bool Coulomb>
  std::size_t pair_rows_batched(const HertzMindlinCoeffs& c, long lo, long hi, long own_lo, long own_hi, int tid);

  // Per-thread accumulators for the rows of one thread's contiguous range that reach particles
  // of other threads: only the window [lo, hi) of such partners is kept, not all N.
  struct ThreadBuffer {
    long lo = 0, hi = 0;
    std::vector<Vec3> f, t;
    std::vector<int> c;
    std::vector<Kin> ring;  // the fused pass's Kin of the interior rows (KinView)
    KinView kin;            // this evaluation's view
  };

  WorldSettings settings_;
  MaterialTable materials_;
  ContactModelSpec spec_;
  ContactModel model_;
  Particles p_;
  std::vector<std::unique_ptr<Wall>> walls_;
  std::unique_ptr<BodyDynamics> bodies_;
  NeighborList nlist_;
  std::vector<std::vector<WallContactState>> wall_hist_;
  WallReach wall_reach_;
  int grain_mat_ = -1;    // the grains' common material at the last evaluation (-1: several)
  long grain_mat_n_ = -1;  // the particle count it was found for
  std::vector<double> k_self_;  // E_i d_i per particle (seed 001 eq. 3)
  // Velocities at the end of the step, predicted from the last accelerations: the dashpots see
  // v(t+dt) to O(dt^2) instead of the half-step velocity, which keeps restitution exact at
  // practical time steps. Kept in kin_ beside the mass.
  std::vector<Kin> kin_;
  std::vector<long> row_bounds_;          // thread t owns rows [row_bounds_[t], row_bounds_[t+1])
  long window_ = 0;                       // largest |j - i| of a listed pair (i, j)
  std::vector<long> zones_;               // thread t's interior rows: [zones_[2t], zones_[2t+1])
  std::vector<ThreadBuffer> tbuf_;
  std::vector<HertzMindlinBatch> batches_;  // per thread, for pair_rows_batched
  std::uint64_t partition_builds_ = ~std::uint64_t(0);
  std::vector<Vec3> wall_f_, wall_t_;     // per thread x wall loads
  std::vector<std::size_t> wall_c_;       // per thread x wall: grains touching
  std::uint64_t reorders_ = 0;
  std::vector<HertzMindlinCoeffs> fast_coeffs_;  // per material pair, for the Hertz-Mindlin fast path
  int stability_flag_ = 0;
  // The bodies' members lie in consecutive rows and no thread's rows or zone split a body: the
  // fused pass can integrate them body by body (derive_partition_windows).
  bool body_rows_ = false;
  long body_span_ = 0;  // largest member count of a body
  bool forces_preset_ = false;  // step() has set f = m g, t = 0, contacts = 0 for this evaluation
  bool initialised_ = false, need_k_lin_ = false;
  // The last step's kick predicted the next drift's rebuild screens (valid while predicted_).
  bool predicted_ = false;
  int next_build_ = 1, next_inner_ = 1;
  std::uint64_t fused_steps_ = 0, prediction_misses_ = 0;
  double inner_fraction_ = 0;       // the inner margin / skin set last (0: the list's default)
  std::uint64_t list_built_at_ = 0;  // steps_ at the last list build in step()
  std::size_t ring_rows_ = 0;
  PhaseTimes phases_;
  double dt_ = 0, time_ = 0, gap_ = 0;
  std::uint64_t steps_ = 0;
  std::size_t touching_ = 0;
  std::vector<std::shared_ptr<ForceHook>> hooks_;
};

}  // namespace regolith
