#include "world/world.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "contact/kernel.hpp"

namespace regolith {

int World::add_sphere(const Vec3& x, double radius, int material, const Vec3& v) {
  if (!x.allFinite() || !v.allFinite())
    throw std::invalid_argument("particle: position and velocity must be finite");
  if (!(radius > 0 && std::isfinite(radius)))
    throw std::invalid_argument("particle.radius: must be a positive number");
  if (material < 0 || material >= materials_.size())
    throw std::invalid_argument("particle.material: no material with index " + std::to_string(material));
  const int i = p_.add(x, radius, materials_.material(material).density, material, v);
  wall_hist_.emplace_back();
  if (need_k_lin_) k_self_.push_back(materials_.material(material).youngs_modulus * 2 * radius);
  return i;
}

Wall& World::add_wall(std::unique_ptr<Wall> w) {
  if (!w) throw std::invalid_argument("wall: null");
  if (w->material < 0 || w->material >= materials_.size())
    throw std::invalid_argument("wall." + w->name + ".material: no material with index " +
                                std::to_string(w->material));
  walls_.push_back(std::move(w));
  return *walls_.back();
}

double World::critical_time_step() const {
  double t = 1e300;
  for (std::size_t i = 0; i < p_.size(); ++i) {
    const Material& m = materials_.material(p_.material[i]);
    const double r = p_.radius[i];
    if (model_.normal == NormalModel::Hertz) {
      // Rayleigh wave time across the particle (the usual Hertz bound, e.g. EDEM, LIGGGHTS).
      const double G = m.youngs_modulus / (2 * (1 + m.poisson_ratio));
      t = std::min(t, kPi * r * std::sqrt(m.density / G) / (0.1631 * m.poisson_ratio + 0.8766));
    } else {
      // Period of the stiffest spring on the lightest sphere: normal (unloading for the
      // hysteretic law) or tangential acting on rotation (I = 2/5 m r^2 makes it 2.5x stiffer).
      double k = m.youngs_modulus * 2 * r, ratio = 1, unload = 1;
      for (int b = 0; b < materials_.size(); ++b) {
        const PairCoeffs& pc = model_.pair(p_.material[i], b);
        ratio = std::max(ratio, 2.5 * pc.tangential_ratio);
        if (model_.normal == NormalModel::HystereticLinear) unload = std::max(unload, pc.unload_ratio);
      }
      k *= std::max(ratio, unload);
      t = std::min(t, kPi / std::sqrt(k / p_.mass[i]));
    }
  }
  return t;
}

void World::initialise() {
  materials_.validate();
  model_ = ContactModel(spec_);
  model_.prepare(materials_);
  if (model_.layout().stride > kMaxHistory)
    throw std::invalid_argument("contact: history of this composition exceeds the wall store");
  if (p_.size() == 0) throw std::invalid_argument("particles: the world has no particles");
  if (!settings_.gravity.allFinite()) throw std::invalid_argument("gravity: must be finite");
  if (!(settings_.time_step_safety > 0 && settings_.time_step_safety <= 0.5))
    throw std::invalid_argument("time_step_safety: must lie in (0, 0.5]");
  if (settings_.threads < 1) throw std::invalid_argument("threads: must be >= 1");
  if (!(settings_.time_step >= 0)) throw std::invalid_argument("time_step: must be >= 0 (0 = automatic)");
  need_k_lin_ = model_.normal != NormalModel::Hertz || model_.adhesion == AdhesionModel::DistanceFraction;
  k_self_.clear();
  if (need_k_lin_)
    for (std::size_t i = 0; i < p_.size(); ++i)
      k_self_.push_back(materials_.material(p_.material[i]).youngs_modulus * 2 * p_.radius[i]);
  const double tc = critical_time_step();
  if (settings_.time_step > 0) {
    if (settings_.time_step > max_stable_time_step()) {
      std::ostringstream m;
      m << "time_step: " << settings_.time_step << " s exceeds the stability bound "
        << max_stable_time_step() << " s (half the critical time step " << tc
        << " s of the stiffest, smallest particle)";
      throw std::invalid_argument(m.str());
    }
    dt_ = settings_.time_step;
  } else {
    dt_ = settings_.time_step_safety * tc;
  }
  double rmax = 0;
  for (double r : p_.radius) rmax = std::max(rmax, r);
  const double skin = settings_.skin > 0 ? settings_.skin : 0.5 * rmax;
  if (!(skin > 0)) throw std::invalid_argument("skin: must be > 0");
  gap_ = model_.max_interaction_gap(rmax);
  nlist_.configure(skin, gap_, model_.layout().stride, settings_.threads);
  nlist_.build(p_);
  initialised_ = true;
  v_pred_ = p_.v;
  w_pred_ = p_.w;
  compute_forces();
}

void World::compute_forces() {
  pair_forces();
  wall_forces();
  const long n = long(p_.size());
  const Vec3 g = settings_.gravity;
#pragma omp parallel for num_threads(settings_.threads) schedule(static)
  for (long i = 0; i < n; ++i)
    if (p_.body[i] < 0) p_.f[i] += p_.mass[i] * g;
}

void World::pair_forces() {
  const int T = settings_.threads;
  const std::size_t n = p_.size();
  if (int(thread_f_.size()) != T) {
    thread_f_.assign(T, {});
    thread_t_.assign(T, {});
    thread_c_.assign(T, {});
  }
  const auto& off = nlist_.offsets();
  const auto& part = nlist_.partners();
  const ContactModel& cm = model_;
  const double dt = dt_;
  const bool klin = need_k_lin_;
  std::size_t touching = 0;
#pragma omp parallel num_threads(T) reduction(+ : touching)
  {
    const int tid = omp_get_thread_num();
    Vec3* F;
    Vec3* M;
    int* C;
    if (tid == 0) {
      F = p_.f.data();
      M = p_.t.data();
      C = p_.contacts.data();
    } else {
      thread_f_[tid].resize(n);
      thread_t_[tid].resize(n);
      thread_c_[tid].resize(n);
      F = thread_f_[tid].data();
      M = thread_t_[tid].data();
      C = thread_c_[tid].data();
    }
    std::fill_n(F, n, Vec3::Zero());
    std::fill_n(M, n, Vec3::Zero());
    std::fill_n(C, n, 0);
#pragma omp barrier
    ContactGeometry g;
    ContactResult res;
#pragma omp for schedule(static) nowait
    for (long li = 0; li < long(n); ++li) {
      const std::size_t i = std::size_t(li);
      const Vec3 xi = p_.x[i], vi = v_pred_[i], wi = w_pred_[i];
      const double ri = p_.radius[i], mi = p_.mass[i];
      const int mati = p_.material[i];
      for (std::uint32_t k = off[i]; k < off[i + 1]; ++k) {
        const std::uint32_t j = part[k];
        const Vec3 d = xi - p_.x[j];
        const double rj = p_.radius[j];
        const double dist2 = d.squaredNorm();
        const double reach = ri + rj + gap_;
        double* h = nlist_.history(k);
        if (dist2 >= reach * reach) {
          if (cm.layout().stride) std::fill_n(h, cm.layout().stride, 0.0);
          continue;
        }
        const double dist = std::sqrt(dist2);
        g.n = d / dist;
        g.overlap = ri + rj - dist;
        g.vrel = vi - v_pred_[j] - (ri * wi + rj * w_pred_[j]).cross(g.n);
        g.wrel = wi - w_pred_[j];
        g.r_eff = ri * rj / (ri + rj);
        const double mj = p_.mass[j];
        g.m_eff = mi * mj / (mi + mj);
        if (klin) g.k_lin = k_self_[i] * k_self_[j] / (k_self_[i] + k_self_[j]);
        const PairCoeffs& pc = cm.pair(mati, p_.material[j]);
        if (!evaluate_contact(cm, pc, g, dt, h, res)) {
          if (cm.layout().stride) std::fill_n(h, cm.layout().stride, 0.0);
          continue;
        }
        F[i] += res.force;
        F[j] -= res.force;
        const Vec3 tq = g.n.cross(res.tangential);
        M[i] += res.rolling_torque - ri * tq;
        M[j] += -res.rolling_torque - rj * tq;
        if (g.overlap > 0) {
          ++C[i];
          ++C[j];
          ++touching;
        }
      }
    }
#pragma omp barrier
    if (T > 1) {
#pragma omp for schedule(static)
      for (long li = 0; li < long(n); ++li) {
        for (int t = 1; t < T; ++t) {
          p_.f[li] += thread_f_[t][li];
          p_.t[li] += thread_t_[t][li];
          p_.contacts[li] += thread_c_[t][li];
        }
      }
    }
  }
  touching_ = touching;
}

void World::wall_forces() {
  for (auto& w : walls_) {
    w->force.setZero();
    w->torque.setZero();
  }
  if (walls_.empty()) return;
  const int T = settings_.threads;
  const std::size_t nw = walls_.size();
  std::vector<Vec3> wf(T * nw, Vec3::Zero()), wt(T * nw, Vec3::Zero());
  const ContactModel& cm = model_;
  const int stride = cm.layout().stride;
  const double dt = dt_;
  const long n = long(p_.size());
#pragma omp parallel num_threads(T)
  {
    const int tid = omp_get_thread_num();
    std::vector<WallContactPoint> pts;
    std::vector<WallContactState> next;
    ContactGeometry g;
    ContactResult res;
#pragma omp for schedule(static)
    for (long li = 0; li < n; ++li) {
      const std::size_t i = std::size_t(li);
      const Vec3 xi = p_.x[i];
      const double ri = p_.radius[i];
      auto& hist = wall_hist_[i];
      next.clear();
      for (std::size_t wi = 0; wi < nw; ++wi) {
        const Wall& wall = *walls_[wi];
        if (!wall.enabled) continue;
        pts.clear();
        wall.find_contacts(xi, ri, gap_, pts);
        for (const auto& c : pts) {
          WallContactState st{int(wi), c.feature, {}};
          st.h.fill(0.0);
          for (const auto& old : hist)
            if (old.wall == int(wi) && old.feature == c.feature) { st.h = old.h; break; }
          g.n = c.normal;
          g.overlap = ri - c.distance;
          const Vec3 cp = xi - ri * g.n;
          g.vrel = v_pred_[i] - ri * w_pred_[i].cross(g.n) - wall.velocity_at(cp);
          g.wrel = w_pred_[i] - wall.angular_velocity;
          g.r_eff = ri;
          g.m_eff = p_.mass[i];
          if (need_k_lin_) {
            const double kw = materials_.material(wall.material).youngs_modulus * 2 * ri;
            g.k_lin = k_self_[i] * kw / (k_self_[i] + kw);
          }
          const PairCoeffs& pc = cm.pair(p_.material[i], wall.material);
          if (!evaluate_contact(cm, pc, g, dt, st.h.data(), res)) continue;
          p_.f[i] += res.force;
          const Vec3 tq = -ri * g.n.cross(res.tangential);
          p_.t[i] += res.rolling_torque + tq;
          if (g.overlap > 0) ++p_.contacts[i];
          wf[tid * nw + wi] -= res.force;
          wt[tid * nw + wi] += (cp - wall.origin).cross(-res.force) - res.rolling_torque;
          if (stride) next.push_back(st);
        }
      }
      hist.swap(next);
    }
  }
  for (int t = 0; t < T; ++t)
    for (std::size_t wi = 0; wi < nw; ++wi) {
      walls_[wi]->force += wf[t * nw + wi];
      walls_[wi]->torque += wt[t * nw + wi];
    }
}

void World::predict_velocities() {
  const long n = long(p_.size());
  v_pred_.resize(n);
  w_pred_.resize(n);
  const double h = 0.5 * dt_;
#pragma omp parallel for num_threads(settings_.threads) schedule(static)
  for (long i = 0; i < n; ++i) {
    v_pred_[i] = p_.v[i] + (h / p_.mass[i]) * p_.f[i];
    w_pred_[i] = p_.w[i] + (h / p_.inertia[i]) * p_.t[i];
  }
}

void World::step() {
  if (!initialised_) throw std::logic_error("World::step before initialise()");
  const double dt = dt_, h = 0.5 * dt_;
  const long n = long(p_.size());
#pragma omp parallel for num_threads(settings_.threads) schedule(static)
  for (long i = 0; i < n; ++i) {
    if (p_.body[i] >= 0) continue;
    p_.v[i] += (h / p_.mass[i]) * p_.f[i];
    p_.w[i] += (h / p_.inertia[i]) * p_.t[i];
    p_.x[i] += dt * p_.v[i];
  }
  predict_velocities();
  if (bodies_) bodies_->first_half(p_, dt);
  for (auto& w : walls_) w->advance(dt);
  nlist_.update(p_);
  compute_forces();
#pragma omp parallel for num_threads(settings_.threads) schedule(static)
  for (long i = 0; i < n; ++i) {
    if (p_.body[i] >= 0) continue;
    p_.v[i] += (h / p_.mass[i]) * p_.f[i];
    p_.w[i] += (h / p_.inertia[i]) * p_.t[i];
  }
  if (bodies_) bodies_->second_half(p_, dt, settings_.gravity);
  time_ += dt;
  ++steps_;
  check_stability();
}

void World::check_stability() const {
  const long n = long(p_.size());
  double worst = 0;
  long at = -1;
  bool bad = false;
  for (long i = 0; i < n; ++i) {
    const double travel = p_.v[i].norm() * dt_ / p_.radius[i];
    if (!std::isfinite(travel) || !p_.x[i].allFinite()) { bad = true; at = i; break; }
    if (travel > worst) { worst = travel; at = i; }
  }
  if (bad || worst > settings_.max_step_travel) {
    std::ostringstream m;
    m << "simulation stopped at step " << steps_ << " (t = " << time_ << " s): particle " << p_.id[at];
    if (bad) m << " has a non-finite position or velocity";
    else
      m << " moved " << worst << " of its radius in one step (limit " << settings_.max_step_travel
        << "): the time step " << dt_ << " s is too large for this contact stiffness, or energy is "
        << "being injected";
    throw SimulationError(m.str());
  }
}

double World::kinetic_energy() const {
  double e = 0;
  for (std::size_t i = 0; i < p_.size(); ++i)
    if (p_.body[i] < 0) e += 0.5 * p_.mass[i] * p_.v[i].squaredNorm() + 0.5 * p_.inertia[i] * p_.w[i].squaredNorm();
  if (bodies_) e += bodies_->kinetic_energy();
  return e;
}

double World::max_speed() const {
  double v = 0;
  for (const auto& x : p_.v) v = std::max(v, x.norm());
  return v;
}

std::size_t World::memory_bytes() const {
  const std::size_t n = p_.size();
  std::size_t b = n * (5 * sizeof(Vec3) + 3 * sizeof(double) + 3 * sizeof(int) + 8);
  b += nlist_.memory_bytes() + k_self_.capacity() * 8;
  for (const auto& v : thread_f_) b += v.capacity() * sizeof(Vec3) * 2;
  for (const auto& v : thread_c_) b += v.capacity() * sizeof(int);
  for (const auto& h : wall_hist_) b += sizeof(h) + h.capacity() * sizeof(WallContactState);
  return b;
}

std::size_t World::remove_particles_if_not(const std::function<bool(std::size_t)>& keep) {
  const std::size_t n = p_.size();
  std::vector<long> new_index(n, -1);
  std::size_t out = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (p_.body[i] >= 0 || keep(i)) {
      new_index[i] = long(out);
      if (out != i) {
        p_.x[out] = p_.x[i]; p_.v[out] = p_.v[i]; p_.w[out] = p_.w[i];
        p_.f[out] = p_.f[i]; p_.t[out] = p_.t[i];
        p_.radius[out] = p_.radius[i]; p_.mass[out] = p_.mass[i]; p_.inertia[out] = p_.inertia[i];
        p_.material[out] = p_.material[i]; p_.body[out] = p_.body[i];
        p_.contacts[out] = p_.contacts[i]; p_.id[out] = p_.id[i];
        wall_hist_[out] = std::move(wall_hist_[i]);
        if (!k_self_.empty()) k_self_[out] = k_self_[i];
      }
      ++out;
    }
  }
  const std::size_t removed = n - out;
  if (removed) {
    auto cut = [out](auto& v) { v.resize(out); };
    cut(p_.x); cut(p_.v); cut(p_.w); cut(p_.f); cut(p_.t); cut(p_.radius); cut(p_.mass);
    cut(p_.inertia); cut(p_.material); cut(p_.body); cut(p_.contacts); cut(p_.id);
    cut(wall_hist_);
    if (!k_self_.empty()) cut(k_self_);
    nlist_.renumber(new_index);
    if (initialised_) nlist_.build(p_);
  }
  return removed;
}

}  // namespace regolith
