#include "neighbor/neighbor_list.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace regolith {

void NeighborList::configure(double skin, double gap, int history_stride, int threads, std::uint32_t odd_history) {
  if (!(skin > 0)) throw std::invalid_argument("neighbor.skin: must be > 0");
  if (history_stride < 0 || history_stride > 32) throw std::invalid_argument("neighbor: history stride outside [0, 32]");
  skin_ = skin;
  gap_ = std::max(gap, 0.0);
  stride_ = history_stride;
  odd_ = odd_history;
  threads_ = std::max(threads, 1);
  x_build_.clear();
  inner_valid_ = false;
  pool_used_ = 0;
  pool_dirty_ = false;
}

void NeighborList::flush_pool() const {
  if (!pool_dirty_) return;
  const std::size_t st = std::size_t(stride_);
  const long used = long(std::min<std::size_t>(pool_used_, pool_key_.size()));
  const double* pool = pool_.get();
#pragma omp parallel for num_threads(threads_) schedule(static)
  for (long s = 0; s < used; ++s) {
    const std::uint32_t key = pool_key_[std::size_t(s)];
    const std::size_t k = key & kIndexMask;
    if (key & kKeyZero) {
      std::fill_n(history_.data() + k * st, st, 0.0);
      active_[k] = 0;
    } else {
      copy_history(pool + std::size_t(s) * st, history_.data() + k * st, key & kKeyFlip);
      active_[k] = 1;
    }
  }
  pool_dirty_ = false;
}

void NeighborList::set_inner_margin(double margin) {
  inner_margin_ = margin;
  inner_valid_ = false;
}

double NeighborList::inner_margin() const {
  const double m = inner_margin_ > 0 ? inner_margin_ : 0.2 * skin_;
  return std::min(m, skin_);
}

double NeighborList::inner_rebuild_distance2() const {
  const double m = inner_margin();
  return m >= skin_ ? std::numeric_limits<double>::infinity() : 0.25 * m * m;
}

std::size_t NeighborList::inner_size() const {
  return inner_valid_ && !inner_offset_.empty() ? inner_offset_.back() : 0;
}

void NeighborList::build_inner(const Particles& p) {
  const std::size_t n = p.size();
  if (offset_.size() != n + 1) throw std::logic_error("neighbor: inner list before the list");
  if (partner_.size() > kIndexMask) throw std::length_error("neighbor: too many pairs for the inner list");
  flush_pool();
  const std::size_t np = partner_.size();
  inner_.resize(np);
  inner_mark_.resize(np);
  inner_offset_.assign(n + 1, 0);
  inner_cursor_.resize(n + 1);
  row_slots_.resize(n + 1);
  x_inner_ = p.x;
  const double margin = inner_margin();
  const bool all = margin >= skin_;
  const long ln = long(n);
  const std::size_t st = std::size_t(stride_);
  std::uint32_t* const own = inner_cursor_.data();  // pairs each row keeps of its own list row
  // which list pairs are near enough; a far pair's contact is over (clear it as the force loop
  // would); count each row's own pairs (partner ahead) and, atomically, the pairs it receives
  // from rows ahead (a count, so the same whatever the order)
#pragma omp parallel for num_threads(threads_) schedule(static)
  for (long li = 0; li < ln; ++li) {
    const std::size_t i = std::size_t(li);
    const Vec3 xi = p.x[i];
    const double ri = p.radius[i] + gap_ + margin;
    std::uint32_t m = 0;
    for (std::uint32_t k = offset_[i]; k < offset_[i + 1]; ++k) {
      const std::uint32_t j = partner_[k];
      const double cut = ri + p.radius[j];
      const bool near = all || (p.x[j] - xi).squaredNorm() < cut * cut;
      inner_mark_[k] = near;
      if (near) {
        if (j > i) ++m;
        else __atomic_fetch_add(&inner_offset_[j + 1], 1u, __ATOMIC_RELAXED);
      } else if (active_[k]) {
        std::fill_n(history_.data() + k * st, st, 0.0);
        active_[k] = 0;
      }
    }
    own[i] = m;
  }
  for (std::size_t i = 0; i < n; ++i) inner_offset_[i + 1] += inner_offset_[i] + own[i];
  if (inner_offset_[n] >= kHeldZero) throw std::length_error("neighbor: too many pairs for the history pool");
  // each row's own pairs first, in list order
#pragma omp parallel for num_threads(threads_) schedule(static)
  for (long li = 0; li < ln; ++li) {
    const std::size_t i = std::size_t(li);
    InnerPair* row = inner_.data() + inner_offset_[i];
    for (std::uint32_t k = offset_[i]; k < offset_[i + 1]; ++k)
      if (inner_mark_[k] && partner_[k] > i) *row++ = {k | kUnslotted, partner_[k]};
    own[i] = std::uint32_t(row - inner_.data());
  }
  // then the pairs received from the rows ahead, by ascending row (one ordered pass)
  for (std::size_t i = 0; i < n; ++i)
    for (std::uint32_t k = offset_[i]; k < offset_[i + 1]; ++k) {
      const std::uint32_t j = partner_[k];
      if (inner_mark_[k] && j < i) inner_[own[j]++] = {k | kUnslotted | kFlipped, std::uint32_t(i)};
    }
  // the pool: the pairs with history first, in sweep order; room for every other inner pair
#pragma omp parallel for num_threads(threads_) schedule(static)
  for (long li = 0; li < ln; ++li) {
    std::uint32_t live = 0;
    for (std::uint32_t m = inner_offset_[li]; m < inner_offset_[li + 1]; ++m)
      live += active_[inner_[m].ref & kIndexMask];
    row_slots_[std::size_t(li) + 1] = live;
  }
  row_slots_[0] = 0;
  for (std::size_t i = 0; i < n; ++i) row_slots_[i + 1] += row_slots_[i];
  const std::size_t total = inner_offset_[n];
  if (pool_capacity_ < total * st || !pool_) {
    pool_capacity_ = std::max<std::size_t>(total * st + total * st / 4, 64);
    pool_.reset(new double[pool_capacity_]);  // uninitialised: slots are written when handed out
  }
  pool_key_.resize(std::max<std::size_t>(total, 1));
  double* const pool = pool_.get();
#pragma omp parallel for num_threads(threads_) schedule(static)
  for (long li = 0; li < ln; ++li) {
    std::uint32_t s = row_slots_[std::size_t(li)];
    for (std::uint32_t m = inner_offset_[li]; m < inner_offset_[li + 1]; ++m) {
      InnerPair& e = inner_[m];
      const std::uint32_t k = e.ref & kIndexMask, flip = e.ref & kFlipped;
      if (!active_[k]) continue;
      copy_history(history_.data() + std::size_t(k) * st, pool + std::size_t(s) * st, flip);
      pool_key_[s] = k | flip;
      e.ref = s++;
    }
  }
  pool_used_ = row_slots_[n];
  pool_dirty_ = false;
  inner_valid_ = true;
  ++inner_builds_;
}

bool NeighborList::needs_build(const Particles& p) const {
  if (x_build_.size() != p.size() || offset_.size() != p.size() + 1) return true;
  const double lim2 = rebuild_distance2();
  const long n = static_cast<long>(p.size());
  int moved = 0;
#pragma omp parallel for num_threads(threads_) reduction(| : moved) schedule(static)
  for (long i = 0; i < n; ++i)
    if ((p.x[i] - x_build_[i]).squaredNorm() > lim2) moved = 1;
  return moved != 0;
}

bool NeighborList::update(const Particles& p, bool force) {
  if (force || needs_build(p)) {
    build(p);
    return true;
  }
  return false;
}

void NeighborList::build(const Particles& p) {
  flush_pool();
  pool_used_ = 0;  // its keys index the list being replaced
  const std::size_t n = p.size();
  // Bounds and largest radius, in four independent lanes (one chain of max over N particles
  // was a quarter of this function's time).
  double rm[4] = {0, 0, 0, 0}, l[4][3], h[4][3];
  for (int a = 0; a < 4; ++a)
    for (int c = 0; c < 3; ++c) {
      l[a][c] = 1e300;
      h[a][c] = -1e300;
    }
  auto take = [&](int a, std::size_t i) {
    rm[a] = std::max(rm[a], p.radius[i]);
    for (int c = 0; c < 3; ++c) {
      l[a][c] = std::min(l[a][c], p.x[i][c]);
      h[a][c] = std::max(h[a][c], p.x[i][c]);
    }
  };
  std::size_t i4 = 0;
  for (; i4 + 4 <= n; i4 += 4)
    for (int a = 0; a < 4; ++a) take(a, i4 + std::size_t(a));
  for (; i4 < n; ++i4) take(0, i4);
  double rmax = 0;
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  for (int a = 0; a < 4; ++a) {
    rmax = std::max(rmax, rm[a]);
    for (int c = 0; c < 3; ++c) {
      lo[c] = std::min(lo[c], l[a][c]);
      hi[c] = std::max(hi[c], h[a][c]);
    }
  }
  std::vector<std::uint32_t> new_offset(n + 1, 0), new_partner;
  if (n == 0) {
    offset_ = new_offset;
    partner_.clear();
    history_.clear();
    active_.clear();
    x_build_ = p.x;
    ++builds_;
    inner_valid_ = false;
    return;
  }
  // Cells no smaller than the largest cut-off; coarsened if a few stray particles would make
  // the grid huge (the count of cells is kept below 4 per particle).
  double cell = 2 * rmax + gap_ + skin_;
  const Vec3 ext = hi - lo;
  auto dims = [&](double c) {
    return Eigen::Array3i(int(ext.x() / c) + 1, int(ext.y() / c) + 1, int(ext.z() / c) + 1);
  };
  Eigen::Array3i nc = dims(cell);
  while (double(nc.x()) * nc.y() * nc.z() > 4.0 * n + 64) {
    cell *= 1.25;
    nc = dims(cell);
  }
  const std::size_t ncell = std::size_t(nc.x()) * nc.y() * nc.z();
  cell_start_.assign(ncell + 1, 0);
  cell_of_.resize(n);
  const double inv = 1.0 / cell;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 q = (p.x[i] - lo) * inv;
    const int cx = std::min(int(q.x()), nc.x() - 1), cy = std::min(int(q.y()), nc.y() - 1),
              cz = std::min(int(q.z()), nc.z() - 1);
    cell_of_[i] = std::uint32_t((std::size_t(cz) * nc.y() + cy) * nc.x() + cx);
    ++cell_start_[cell_of_[i] + 1];
  }
  for (std::size_t c = 0; c < ncell; ++c) cell_start_[c + 1] += cell_start_[c];
  cell_items_.resize(n);
  {
    std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
    for (std::size_t i = 0; i < n; ++i) cell_items_[fill[cell_of_[i]]++] = std::uint32_t(i);
  }
  const double extra = gap_ + skin_;
  // visit(i, sink): every partner j > i within cut-off, not of the same clump, appended through
  // sink (Sink below).
  auto visit = [&](std::size_t i, auto&& sink) {
    const std::uint32_t c = cell_of_[i];
    const int cx = int(c % nc.x()), cy = int((c / nc.x()) % nc.y()), cz = int(c / (nc.x() * nc.y()));
    const Vec3 xi = p.x[i];
    const double ri = p.radius[i];
    const int bi = p.body[i];
    const std::uint64_t idi = p.id[i];
    for (int dz = -1; dz <= 1; ++dz) {
      const int z = cz + dz;
      if (z < 0 || z >= nc.z()) continue;
      for (int dy = -1; dy <= 1; ++dy) {
        const int y = cy + dy;
        if (y < 0 || y >= nc.y()) continue;
        for (int dx = -1; dx <= 1; ++dx) {
          const int x = cx + dx;
          if (x < 0 || x >= nc.x()) continue;
          const std::size_t cc = (std::size_t(z) * nc.y() + y) * nc.x() + x;
          // every candidate is written and kept by advancing the count, not by a branch: the
          // tests below pass in no pattern a branch predictor learns
          const std::uint32_t k0 = cell_start_[cc], k1 = cell_start_[cc + 1];
          std::uint32_t* const out = sink(k1 - k0);
          std::uint32_t kept = 0;
          for (std::uint32_t k = k0; k < k1; ++k) {
            const std::uint32_t j = cell_items_[k];
            // listed in the row of the smaller id (index breaks ties of duplicate ids)
            const std::uint64_t idj = p.id[j];
            const bool order = idj > idi || (idj == idi && j > i);
            const bool other_body = bi < 0 || p.body[j] != bi;
            const double cut = ri + p.radius[j] + extra;
            const bool near = (p.x[j] - xi).squaredNorm() < cut * cut;
            out[kept] = j;
            kept += std::uint32_t(order & other_body & near);
          }
          sink.kept(kept);
        }
      }
    }
  };
  const long ln = long(n);
  // One visit per particle: each thread collects the partners of its rows, in row order, in its
  // own buffer; once every row's count is known they are copied into place, sorted by partner id
  // and merged with the old rows.
  const std::uint64_t* id = p.id.data();
  auto before = [id](std::uint32_t a, std::uint32_t b) { return id[a] < id[b] || (id[a] == id[b] && a < b); };
  const bool carry = offset_.size() == n + 1 && stride_ > 0 && active_.size() == partner_.size();
  std::vector<double> new_history;
  std::vector<std::uint8_t> new_active;
  found_.resize(std::size_t(threads_));
#pragma omp parallel num_threads(threads_)
  {
    const int tid = omp_get_thread_num(), nt = omp_get_num_threads();
    const long lo = ln * tid / nt, hi = ln * (tid + 1) / nt;
    std::vector<std::uint32_t>& buf = found_[std::size_t(tid)];
    // the sink of visit(): room for a cell's candidates at the end of buf, then how many stayed
    struct Sink {
      std::vector<std::uint32_t>& buf;
      std::size_t used;
      std::uint32_t* operator()(std::uint32_t room) {
        if (buf.size() < used + room) buf.resize(std::max(2 * buf.size(), used + room + 64));
        return buf.data() + used;
      }
      void kept(std::uint32_t k) { used += k; }
    } sink{buf, 0};
    for (long i = lo; i < hi; ++i) {
      const std::size_t at = sink.used;
      visit(std::size_t(i), sink);
      new_offset[std::size_t(i) + 1] = std::uint32_t(sink.used - at);
    }
    buf.resize(sink.used);
#pragma omp barrier
#pragma omp master
    {  // (the calling thread allocates: from another thread's malloc arena the new list would
       // raise the peak memory when the old one is freed)
      for (std::size_t i = 0; i < n; ++i) new_offset[i + 1] += new_offset[i];
      new_partner.resize(new_offset[n]);
      new_history.assign(std::size_t(new_offset[n]) * std::size_t(stride_), 0.0);
      new_active.assign(new_offset[n], 0);
    }
#pragma omp barrier
    std::copy(buf.begin(), buf.end(), new_partner.data() + new_offset[std::size_t(lo)]);
    for (long i = lo; i < hi; ++i) {
      std::uint32_t* row = new_partner.data() + new_offset[i];
      const std::uint32_t m = new_offset[i + 1] - new_offset[i];
      std::sort(row, row + m, before);
      if (!carry) continue;
      // Merge with the old row (sorted by partner id too) to carry the history of pairs that stay
      // listed; only pairs flagged active can hold non-zero history.
      std::uint32_t a = offset_[i], ae = offset_[i + 1], b = 0;
      while (a < ae && b < m) {
        if (!active_[a]) { ++a; continue; }
        const std::uint32_t pa = partner_[a];
        if (before(pa, row[b])) ++a;
        else if (before(row[b], pa)) ++b;
        else {
          const std::size_t k = std::size_t(new_offset[i]) + b;
          std::copy_n(history_.data() + std::size_t(a) * stride_, stride_, new_history.data() + k * stride_);
          new_active[k] = 1;
          ++a;
          ++b;
        }
      }
    }
  }
  offset_.swap(new_offset);
  partner_.swap(new_partner);
  history_.swap(new_history);
  active_.swap(new_active);
  x_build_ = p.x;
  ++builds_;
  inner_valid_ = false;
}

void NeighborList::restore(const State& s) {
  pool_used_ = 0;  // the pool holds nothing of the restored record
  pool_dirty_ = false;
  x_build_ = s.x_build;
  offset_ = s.offset;
  partner_ = s.partner;
  history_ = s.history;
  builds_ = s.builds;
  inner_valid_ = false;
  active_.assign(partner_.size(), 0);
  if (stride_ > 0 && history_.size() >= partner_.size() * std::size_t(stride_))
    for (std::size_t k = 0; k < partner_.size(); ++k)
      active_[k] = std::any_of(history_.begin() + k * stride_, history_.begin() + (k + 1) * stride_,
                               [](double v) { return v != 0.0; });
}

void NeighborList::renumber(const std::vector<long>& new_index) {
  if (offset_.size() != new_index.size() + 1) return;  // no list yet
  flush_pool();
  pool_used_ = 0;
  std::vector<std::uint32_t> off{0}, part;
  std::vector<double> hist;
  std::vector<std::uint8_t> act;
  std::vector<Vec3> xb;
  for (std::size_t i = 0; i < new_index.size(); ++i) {
    if (new_index[i] < 0) continue;
    for (std::uint32_t k = offset_[i]; k < offset_[i + 1]; ++k) {
      const long j = new_index[partner_[k]];
      if (j < 0) continue;
      part.push_back(std::uint32_t(j));
      hist.insert(hist.end(), history_.begin() + std::size_t(k) * stride_,
                  history_.begin() + std::size_t(k + 1) * stride_);
      act.push_back(k < active_.size() ? active_[k] : 1);
    }
    off.push_back(std::uint32_t(part.size()));
    if (i < x_build_.size()) xb.push_back(x_build_[i]);
  }
  offset_.swap(off);
  partner_.swap(part);
  history_.swap(hist);
  active_.swap(act);
  x_build_.swap(xb);
  inner_valid_ = false;
}

void NeighborList::permute(const std::vector<std::uint32_t>& order) {
  const std::size_t n = order.size();
  if (offset_.size() != n + 1) return;  // no list for these particles
  flush_pool();
  pool_used_ = 0;
  std::vector<std::uint32_t> inv(n);
  for (std::size_t k = 0; k < n; ++k) inv[order[k]] = std::uint32_t(k);
  std::vector<std::uint32_t> off(n + 1, 0), part(partner_.size());
  std::vector<double> hist(history_.size());
  std::vector<std::uint8_t> act(partner_.size());
  for (std::size_t k = 0; k < n; ++k) off[k + 1] = off[k] + (offset_[order[k] + 1] - offset_[order[k]]);
  const long ln = long(n);
  const std::size_t st = std::size_t(stride_);
#pragma omp parallel for num_threads(threads_) schedule(static)
  for (long k = 0; k < ln; ++k) {
    const std::uint32_t o = order[k];
    std::uint32_t dst = off[k];
    for (std::uint32_t a = offset_[o]; a < offset_[o + 1]; ++a, ++dst) {
      part[dst] = inv[partner_[a]];  // the partner's id, hence the row order, is unchanged
      act[dst] = active_.empty() ? 1 : active_[a];
      std::copy_n(history_.data() + a * st, st, hist.data() + dst * st);
    }
  }
  offset_.swap(off);
  partner_.swap(part);
  history_.swap(hist);
  active_.swap(act);
  if (x_build_.size() == n) {
    std::vector<Vec3> xb(n);
    for (std::size_t k = 0; k < n; ++k) xb[k] = x_build_[order[k]];
    x_build_.swap(xb);
  }
  inner_valid_ = false;
}

std::size_t NeighborList::found_bytes() const {
  std::size_t b = 0;
  for (const auto& f : found_) b += f.capacity() * 4;
  return b;
}

std::size_t NeighborList::memory_bytes() const {
  return x_build_.capacity() * sizeof(Vec3) + offset_.capacity() * 4 + partner_.capacity() * 4 +
         history_.capacity() * 8 + active_.capacity() + inner_.capacity() * sizeof(InnerPair) +
         (inner_offset_.capacity() + inner_cursor_.capacity()) * 4 + inner_mark_.capacity() + x_inner_.capacity() * sizeof(Vec3) + pool_capacity_ * 8 +
         (pool_key_.capacity() + row_slots_.capacity()) * 4 + (cell_start_.capacity() + cell_items_.capacity() + cell_of_.capacity()) * 4 +
         found_bytes();
}

}  // namespace regolith
