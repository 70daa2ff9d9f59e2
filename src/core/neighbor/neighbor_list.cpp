#include "neighbor/neighbor_list.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace regolith {

void NeighborList::configure(double skin, double gap, int history_stride, int threads) {
  if (!(skin > 0)) throw std::invalid_argument("neighbor.skin: must be > 0");
  skin_ = skin;
  gap_ = std::max(gap, 0.0);
  stride_ = history_stride;
  threads_ = std::max(threads, 1);
  x_build_.clear();
}

bool NeighborList::update(const Particles& p, bool force) {
  if (force || x_build_.size() != p.size()) {
    build(p);
    return true;
  }
  const double lim2 = 0.25 * skin_ * skin_;
  const long n = static_cast<long>(p.size());
  int moved = 0;
#pragma omp parallel for num_threads(threads_) reduction(| : moved) schedule(static)
  for (long i = 0; i < n; ++i)
    if ((p.x[i] - x_build_[i]).squaredNorm() > lim2) moved = 1;
  if (moved) build(p);
  return moved;
}

void NeighborList::build(const Particles& p) {
  const std::size_t n = p.size();
  double rmax = 0;
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  for (std::size_t i = 0; i < n; ++i) {
    rmax = std::max(rmax, p.radius[i]);
    lo = lo.cwiseMin(p.x[i]);
    hi = hi.cwiseMax(p.x[i]);
  }
  std::vector<std::uint32_t> new_offset(n + 1, 0), new_partner;
  if (n == 0) {
    offset_ = new_offset;
    partner_.clear();
    history_.clear();
    x_build_ = p.x;
    ++builds_;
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
  // visit(i, fn): every partner j > i within cut-off, not of the same clump.
  auto visit = [&](std::size_t i, auto&& fn) {
    const std::uint32_t c = cell_of_[i];
    const int cx = int(c % nc.x()), cy = int((c / nc.x()) % nc.y()), cz = int(c / (nc.x() * nc.y()));
    const Vec3 xi = p.x[i];
    const double ri = p.radius[i];
    const int bi = p.body[i];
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
          for (std::uint32_t k = cell_start_[cc]; k < cell_start_[cc + 1]; ++k) {
            const std::uint32_t j = cell_items_[k];
            if (j <= i) continue;
            if (bi >= 0 && p.body[j] == bi) continue;
            const double cut = ri + p.radius[j] + extra;
            if ((p.x[j] - xi).squaredNorm() < cut * cut) fn(j);
          }
        }
      }
    }
  };
  const long ln = long(n);
#pragma omp parallel for num_threads(threads_) schedule(static)
  for (long i = 0; i < ln; ++i) {
    std::uint32_t count = 0;
    visit(std::size_t(i), [&](std::uint32_t) { ++count; });
    new_offset[i + 1] = count;
  }
  for (std::size_t i = 0; i < n; ++i) new_offset[i + 1] += new_offset[i];
  new_partner.resize(new_offset[n]);
  const std::size_t npairs = new_offset[n];
  std::vector<double> new_history(npairs * std::size_t(stride_), 0.0);
  const bool carry = offset_.size() == n + 1 && stride_ > 0;
#pragma omp parallel for num_threads(threads_) schedule(static)
  for (long i = 0; i < ln; ++i) {
    std::uint32_t* row = new_partner.data() + new_offset[i];
    std::uint32_t m = 0;
    visit(std::size_t(i), [&](std::uint32_t j) { row[m++] = j; });
    std::sort(row, row + m);
    if (!carry) continue;
    // Merge with the old sorted row to carry the history of pairs that stay listed.
    std::uint32_t a = offset_[i], ae = offset_[i + 1], b = 0;
    while (a < ae && b < m) {
      if (partner_[a] < row[b]) ++a;
      else if (partner_[a] > row[b]) ++b;
      else {
        std::copy_n(history_.data() + std::size_t(a) * stride_, stride_,
                    new_history.data() + (std::size_t(new_offset[i]) + b) * stride_);
        ++a;
        ++b;
      }
    }
  }
  offset_.swap(new_offset);
  partner_.swap(new_partner);
  history_.swap(new_history);
  x_build_ = p.x;
  ++builds_;
}

void NeighborList::restore(const State& s) {
  x_build_ = s.x_build;
  offset_ = s.offset;
  partner_ = s.partner;
  history_ = s.history;
  builds_ = s.builds;
}

void NeighborList::renumber(const std::vector<long>& new_index) {
  if (offset_.size() != new_index.size() + 1) return;  // no list yet
  std::vector<std::uint32_t> off{0}, part;
  std::vector<double> hist;
  std::vector<Vec3> xb;
  for (std::size_t i = 0; i < new_index.size(); ++i) {
    if (new_index[i] < 0) continue;
    for (std::uint32_t k = offset_[i]; k < offset_[i + 1]; ++k) {
      const long j = new_index[partner_[k]];
      if (j < 0) continue;
      part.push_back(std::uint32_t(j));
      hist.insert(hist.end(), history_.begin() + std::size_t(k) * stride_,
                  history_.begin() + std::size_t(k + 1) * stride_);
    }
    off.push_back(std::uint32_t(part.size()));
    if (i < x_build_.size()) xb.push_back(x_build_[i]);
  }
  offset_.swap(off);
  partner_.swap(part);
  history_.swap(hist);
  x_build_.swap(xb);
}

std::size_t NeighborList::memory_bytes() const {
  return x_build_.capacity() * sizeof(Vec3) + offset_.capacity() * 4 + partner_.capacity() * 4 +
         history_.capacity() * 8 + (cell_start_.capacity() + cell_items_.capacity() + cell_of_.capacity()) * 4;
}

}  // namespace regolith
