#pragma once
// Verlet half list built from a cell list, with per-pair contact history that survives rebuilds.
// Each pair is listed once, in the row of the particle with the smaller Particles::id, and rows
// are sorted by the partner's id. Both are independent of the particles' storage order, so the
// World may reorder particles (spatial sorting) without flipping any pair's orientation, and a
// rebuild carries history over by a linear merge on ids.
#include <algorithm>
#include <cstdint>
#include <memory>
#include <vector>

#include "base/particles.hpp"

namespace regolith {

class NeighborList {
 public:
  // skin: extra distance kept in the list; gap: largest interacting surface gap (adhesion);
  // odd_history: the history components that change sign when a pair's particles swap roles
  // (HistoryLayout::odd), for the inner list, which stores each pair in the row of its lower index.
  void configure(double skin, double gap, int history_stride, int threads, std::uint32_t odd_history = 0);
  // Rebuilds when any particle moved more than skin/2 since the last build. Returns true if it did.
  bool update(const Particles& p, bool force = false);
  void build(const Particles& p);
  // True when build() must run: the particle count changed or a particle moved > skin/2.
  bool needs_build(const Particles& p) const;

  std::size_t pairs() const { return partner_.size(); }
  const std::vector<std::uint32_t>& offsets() const { return offset_; }   // row i: [offset[i], offset[i+1])
  const std::vector<std::uint32_t>& partners() const { return partner_; }
  // History of pair k. The writable form marks the pair active (so that the engine clears it
  // once the pair separates) and makes the inner list gather the histories anew.
  double* history(std::size_t k) {
    edit_history();
    active_[k] = 1;
    return history_.data() + k * stride_;
  }
  const double* history(std::size_t k) const {
    flush_pool();
    return history_.data() + k * stride_;
  }
  int stride() const { return stride_; }
  // Per listed pair: 1 when its history may be non-zero (the pair touched when last seen).
  const std::vector<std::uint8_t>& active_flags() const {
    flush_pool();
    return active_;
  }
  void clear_history(std::size_t k) {
    edit_history();
    std::fill_n(history_.data() + k * stride_, stride_, 0.0);
  }
  std::uint64_t builds() const { return builds_; }
  double skin() const { return skin_; }
  const std::vector<Vec3>& build_positions() const { return x_build_; }
  double rebuild_distance2() const { return 0.25 * skin_ * skin_; }


  // Inner list: the pairs of the list whose surfaces were within gap + margin at its build; the
  // force loop visits only these. It is rebuilt when a particle moved more than margin/2 since
  // (or the list changed); a pair left out cannot touch before that, and its history is cleared
  // when it is left out, exactly as the force loop would clear it. Derived state only: results
  // do not depend on when it was built. Row i: entries [inner_offsets()[i], inner_offsets()[i+1]).
  //
  // Unlike the list, the inner list stores each pair in the row of its lower storage index, so
  // every partner lies ahead of its row: once the force loop has passed row i, particle i's
  // forces are complete (the fused step kicks it right behind the sweep instead of a window
  // later). A row holds first its own list pairs with a partner ahead (list order), then the
  // pairs that rows ahead list with it, by ascending row; both orders are independent of when the
  // inner list was built, so the force sums are too. A pair stored the other way round from the
  // list keeps its history in the pool with the odd components negated.
  //
  // While the inner list lives, the history of its pairs lives in a pool of slots, packed in
  // sweep order at build_inner (the pairs then in contact first, new contacts appended), so that
  // the force loop reads a dense stream instead of one cache line per listed pair. Every reader
  // of the list's history (history(), state(), build(), permute(), renumber()) first writes the
  // pool back (flush_pool), so the list's own history stays the one exact record.
  struct InnerPair {
    // ref: a pool slot s (live history), s | kHeldZero (the pair holds slot s, history zero), or
    // kUnslotted | [kFlipped] | index into the list (no slot; history zero)
    std::uint32_t ref, j;
  };
  static constexpr std::uint32_t kUnslotted = 0x80000000u, kHeldZero = 0x40000000u;
  static constexpr std::uint32_t kFlags = kUnslotted | kHeldZero;
  // In an unslotted ref and in a pool key: the inner row is the list pair's partner.
  static constexpr std::uint32_t kFlipped = 0x40000000u, kIndexMask = 0x3fffffffu;
  // The force loop's side of the pool. touch(e): the pair touches; returns its slot (a pair
  // without live history gets one, history zero). release(e): the pair separated; its history
  // is forgotten (it keeps its slot for a later touch). One slot per inner pair at most, so the
  // pool never runs out.
  double* pool() { return pool_.get(); }
  std::uint32_t touch(InnerPair& e) {
    const std::uint32_t r = e.ref;
    if (!(r & kFlags)) return r;
    std::uint32_t s;
    if (r & kUnslotted) {
      s = __atomic_fetch_add(&pool_used_, 1u, __ATOMIC_RELAXED);
      pool_key_[s] = r & ~kUnslotted;  // the list index and kFlipped (= kKeyFlip)
    } else {
      s = r & ~kHeldZero;
      pool_key_[s] &= ~kKeyZero;
    }
    std::fill_n(pool_.get() + std::size_t(s) * stride_, stride_, 0.0);
    e.ref = s;
    return s;
  }
  void release(InnerPair& e) {
    const std::uint32_t s = e.ref;
    if (s & kFlags) return;
    pool_key_[s] |= kKeyZero;
    e.ref = s | kHeldZero;
  }
  // A force loop is about to use the pool (touch, release, history writes): call it before.
  void mark_pool_dirty() { pool_dirty_ = true; }

  void set_inner_margin(double margin);  // m; <= 0: automatic (0.2 skin); >= skin: every pair
  double inner_margin() const;
  bool inner_valid() const { return inner_valid_; }
  void build_inner(const Particles& p);
  const std::vector<Vec3>& inner_positions() const { return x_inner_; }
  double inner_rebuild_distance2() const;
  InnerPair* inner_pairs() { return inner_.data(); }
  const std::uint32_t* inner_offsets() const { return inner_offset_.data(); }
  std::uint64_t inner_builds() const { return inner_builds_; }
  std::size_t inner_size() const;

  // Exact state for checkpoints: positions at the last build + the lists + history.
  struct State {
    std::vector<Vec3> x_build;
    std::vector<std::uint32_t> offset, partner;
    std::vector<double> history;
    std::uint64_t builds = 0;
  };
  State state() const {
    flush_pool();
    return {x_build_, offset_, partner_, history_, builds_};
  }
  void restore(const State& s);
  // Particles were removed/renumbered: new_index[i] is i's new index or -1 when removed
  // (order preserved). History of surviving pairs is kept.
  void renumber(const std::vector<long>& new_index);
  // Particles were reordered: the particle now at index k was at order[k] before (a permutation).
  // Rows, partners, history and build positions follow; the pair orientation does not change.
  void permute(const std::vector<std::uint32_t>& order);
  std::size_t memory_bytes() const;

 private:
  void flush_pool() const;  // pool -> the list's history (const: the record does not change)
  std::size_t found_bytes() const;
  void edit_history() {     // the list's history is about to be written from outside
    flush_pool();
    inner_valid_ = false;
  }
  double skin_ = 0, gap_ = 0;
  int stride_ = 0, threads_ = 1;
  std::uint32_t odd_ = 0;  // history components negated for a pair stored the other way round
  std::vector<Vec3> x_build_;
  std::vector<std::uint32_t> offset_, partner_;
  mutable std::vector<double> history_;
  mutable std::vector<std::uint8_t> active_;
  // scratch for binning
  std::vector<std::uint32_t> cell_start_, cell_items_, cell_of_;
  std::vector<std::vector<std::uint32_t>> found_;  // per thread: partners found by build()
  std::uint64_t builds_ = 0;
  double inner_margin_ = 0;
  bool inner_valid_ = false;
  std::vector<InnerPair> inner_;
  std::vector<std::uint32_t> inner_offset_;
  std::vector<std::uint8_t> inner_mark_;     // scratch: 1 per list pair kept in the inner list
  std::vector<std::uint32_t> inner_cursor_;  // scratch: fill position per row
  std::vector<Vec3> x_inner_;
  std::uint64_t inner_builds_ = 0;
  // history pool of the inner list: slots x stride doubles (uninitialised beyond pool_used_),
  // the list index of each slot (| kKeyZero while its history is zero), slots handed out, and
  // whether the pool was written since the last flush
  std::unique_ptr<double[]> pool_;
  std::size_t pool_capacity_ = 0;
  std::vector<std::uint32_t> pool_key_;
  std::uint32_t pool_used_ = 0;
  static constexpr std::uint32_t kKeyZero = 0x80000000u;  // pool_key_ flag: the slot's history is zero
  static constexpr std::uint32_t kKeyFlip = kFlipped;     // pool_key_ flag: the pair is stored flipped
  // copies a history block, negating the odd components when flip (an exact operation)
  void copy_history(const double* from, double* to, bool flip) const {
    for (int c = 0; c < stride_; ++c) to[c] = flip && (odd_ >> c & 1u) ? -from[c] : from[c];
  }
  mutable bool pool_dirty_ = false;
  std::vector<std::uint32_t> row_slots_;  // scratch: pool slots per row at build_inner
};

}  // namespace regolith
