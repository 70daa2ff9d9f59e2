#pragma once
// Verlet half list built from a cell list, with per-pair contact history that survives rebuilds.
// Each pair is listed once, in the row of the particle with the smaller Particles::id, and rows
// are sorted by the partner's id. Both are independent of the particles' storage order, so the
// World may reorder particles (spatial sorting) without flipping any pair's orientation, and a
// rebuild carries history over by a linear merge on ids.
#include <cstdint>
#include <vector>

#include "world/particles.hpp"

namespace regolith {

class NeighborList {
 public:
  // skin: extra distance kept in the list; gap: largest interacting surface gap (adhesion).
  void configure(double skin, double gap, int history_stride, int threads);
  // Rebuilds when any particle moved more than skin/2 since the last build. Returns true if it did.
  bool update(const Particles& p, bool force = false);
  void build(const Particles& p);
  // True when build() must run: the particle count changed or a particle moved > skin/2.
  bool needs_build(const Particles& p) const;

  std::size_t pairs() const { return partner_.size(); }
  const std::vector<std::uint32_t>& offsets() const { return offset_; }   // row i: [offset[i], offset[i+1])
  const std::vector<std::uint32_t>& partners() const { return partner_; }
  // Writable history of pair k (marks the pair active, so that the engine clears it once the
  // pair separates).
  double* history(std::size_t k) {
    active_[k] = 1;
    return history_.data() + k * stride_;
  }
  const double* history(std::size_t k) const { return history_.data() + k * stride_; }
  int stride() const { return stride_; }
  void clear_history(std::size_t k) { std::fill_n(history_.data() + k * stride_, stride_, 0.0); }
  std::uint64_t builds() const { return builds_; }
  double skin() const { return skin_; }
  const std::vector<Vec3>& build_positions() const { return x_build_; }
  double rebuild_distance2() const { return 0.25 * skin_ * skin_; }

  // Raw access for the engine's pair loop: history block base and the per-pair flag that is 0
  // only when the pair's history is all zero.
  double* history_data() { return history_.data(); }
  std::uint8_t* active_data() { return active_.data(); }

  // Inner list: the pairs of the list whose surfaces were within gap + margin at its build; the
  // force loop visits only these. It is rebuilt when a particle moved more than margin/2 since
  // (or the list changed); a pair left out cannot touch before that, and its history is cleared
  // when it is left out, exactly as the force loop would clear it. Derived state only: results
  // do not depend on when it was built. Row i: entries [offsets()[i], offsets()[i] + count[i]).
  struct InnerPair {
    std::uint32_t k, j;  // index into the list (history, flags) and the partner
  };
  void set_inner_margin(double margin);  // m; <= 0: automatic (0.2 skin); >= skin: every pair
  double inner_margin() const;
  bool inner_valid() const { return inner_valid_; }
  void build_inner(const Particles& p);
  const std::vector<Vec3>& inner_positions() const { return x_inner_; }
  double inner_rebuild_distance2() const;
  const InnerPair* inner_pairs() const { return inner_.data(); }
  const std::uint32_t* inner_counts() const { return inner_count_.data(); }
  std::uint64_t inner_builds() const { return inner_builds_; }
  std::size_t inner_size() const;

  // Exact state for checkpoints: positions at the last build + the lists + history.
  struct State {
    std::vector<Vec3> x_build;
    std::vector<std::uint32_t> offset, partner;
    std::vector<double> history;
    std::uint64_t builds = 0;
  };
  State state() const { return {x_build_, offset_, partner_, history_, builds_}; }
  void restore(const State& s);
  // Particles were removed/renumbered: new_index[i] is i's new index or -1 when removed
  // (order preserved). History of surviving pairs is kept.
  void renumber(const std::vector<long>& new_index);
  // Particles were reordered: the particle now at index k was at order[k] before (a permutation).
  // Rows, partners, history and build positions follow; the pair orientation does not change.
  void permute(const std::vector<std::uint32_t>& order);
  std::size_t memory_bytes() const;

 private:
  double skin_ = 0, gap_ = 0;
  int stride_ = 0, threads_ = 1;
  std::vector<Vec3> x_build_;
  std::vector<std::uint32_t> offset_, partner_;
  std::vector<double> history_;
  std::vector<std::uint8_t> active_;
  // scratch for binning
  std::vector<std::uint32_t> cell_start_, cell_items_, cell_of_;
  std::uint64_t builds_ = 0;
  double inner_margin_ = 0;
  bool inner_valid_ = false;
  std::vector<InnerPair> inner_;
  std::vector<std::uint32_t> inner_count_;
  std::vector<Vec3> x_inner_;
  std::uint64_t inner_builds_ = 0;
};

}  // namespace regolith
