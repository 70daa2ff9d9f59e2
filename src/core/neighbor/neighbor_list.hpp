#pragma once
// Verlet half list built from a cell list, with per-pair contact history that survives rebuilds.
// Rows are sorted by partner index so a rebuild carries history over by a linear merge.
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

  std::size_t pairs() const { return partner_.size(); }
  const std::vector<std::uint32_t>& offsets() const { return offset_; }   // row i: [offset[i], offset[i+1])
  const std::vector<std::uint32_t>& partners() const { return partner_; }
  double* history(std::size_t k) { return history_.data() + k * stride_; }
  int stride() const { return stride_; }
  void clear_history(std::size_t k) { std::fill_n(history_.data() + k * stride_, stride_, 0.0); }
  std::uint64_t builds() const { return builds_; }
  double skin() const { return skin_; }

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
  std::size_t memory_bytes() const;

 private:
  double skin_ = 0, gap_ = 0;
  int stride_ = 0, threads_ = 1;
  std::vector<Vec3> x_build_;
  std::vector<std::uint32_t> offset_, partner_;
  std::vector<double> history_;
  // scratch for binning
  std::vector<std::uint32_t> cell_start_, cell_items_, cell_of_;
  std::uint64_t builds_ = 0;
};

}  // namespace regolith
