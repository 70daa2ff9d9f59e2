#include "contact/contact_model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "base/types.hpp"

namespace regolith {
namespace {

const SubModelInfo& lookup(Slot slot, const std::string& name) {
  std::string choices;
  for (const auto& row : sub_model_registry()) {
    if (row.slot != slot) continue;
    if (name == row.name) return row;
    choices += (choices.empty() ? "" : ", ") + std::string(row.name);
  }
  throw std::invalid_argument(std::string("contact.") + slot_name(slot) + ": unknown model '" +
                              name + "' (choices: " + choices + ")");
}

}  // namespace

ContactModel::ContactModel(const ContactModelSpec& spec) : spec_(spec) {
  const SubModelInfo* rows[] = {
      &lookup(Slot::Normal, spec.normal),         &lookup(Slot::Damping, spec.damping),
      &lookup(Slot::Tangential, spec.tangential), &lookup(Slot::Rolling, spec.rolling),
      &lookup(Slot::Adhesion, spec.adhesion),     &lookup(Slot::Bond, spec.bond)};
  normal = NormalModel(rows[0]->code);
  damping = DampingModel(rows[1]->code);
  tangential = TangentialModel(rows[2]->code);
  rolling = RollingModel(rows[3]->code);
  adhesion = AdhesionModel(rows[4]->code);
  bond = BondModel(rows[5]->code);
  for (const auto* row : rows) {
    if (row->requires_normal && spec.normal != row->requires_normal)
      throw std::invalid_argument(std::string("contact.") + slot_name(row->slot) + ": '" +
                                  row->name + "' works only with normal model '" +
                                  row->requires_normal + "', not '" + spec.normal + "'");
  }
  // History blocks in slot order; each sub-model declares its own size in the registry.
  int off = 0;
  auto place = [&off](int size) { int at = size > 0 ? off : -1; off += size; return at; };
  layout_.normal = place(rows[0]->history);
  layout_.tangential = place(rows[2]->history);
  layout_.rolling = place(rows[3]->history);
  layout_.adhesion = place(rows[4]->history);
  layout_.bond = place(rows[5]->history);
  layout_.stride = off;
  if (off > 32) throw std::logic_error("contact history: more than 32 doubles per contact");
  auto odd = [this](int at, int size) {
    for (int c = 0; c < size && at >= 0; ++c) layout_.odd |= 1u << (at + c);
  };
  odd(layout_.tangential, rows[2]->history);
  odd(layout_.rolling, rows[3]->history);
}

void ContactModel::prepare(const MaterialTable& materials) {
  materials.validate();
  nmat_ = materials.size();
  pairs_.assign(std::size_t(nmat_) * nmat_, PairCoeffs{});
  max_adhesive_distance_ = 0;
  max_work_ = 0;
  min_e_star_ = 1e300;
  for (int a = 0; a < nmat_; ++a) {
    for (int b = 0; b < nmat_; ++b) {
      const Material& ma = materials.material(a);
      const Material& mb = materials.material(b);
      const Interaction& x = materials.interaction(a, b);
      PairCoeffs p;
      const double na = ma.poisson_ratio, nb = mb.poisson_ratio;
      p.e_star = 1.0 / ((1 - na * na) / ma.youngs_modulus + (1 - nb * nb) / mb.youngs_modulus);
      const double ga = ma.youngs_modulus / (2 * (1 + na)), gb = mb.youngs_modulus / (2 * (1 + nb));
      p.g_star = 1.0 / ((2 - na) / ga + (2 - nb) / gb);
      p.e1 = ma.youngs_modulus;
      p.e2 = mb.youngs_modulus;
      const double e = x.restitution;
      switch (damping) {
        case DampingModel::None: p.damping = 0; break;
        case DampingModel::Restitution:
          p.damping = normal == NormalModel::Hertz ? hertz_damping_from_restitution(e)
                                                   : 2 * linear_damping_ratio_from_restitution(e);
          break;
        case DampingModel::Seed001:  // eq. 12 with eq. 14: C_H = 2 (sqrt5/2) eta sqrt(m* K_H)
          p.damping = std::sqrt(5.0) * linear_damping_ratio_from_restitution(e);
          break;
      }
      p.unload_ratio = damping == DampingModel::None ? 1.0 : 1.0 / (e * e);
      p.lambda = x.hysteretic_lambda;
      p.friction = x.friction;
      p.tangential_ratio = x.tangential_stiffness_ratio;
      const double le = std::log(e);
      p.tangential_damping = e < 1 ? le / std::sqrt(le * le + kPi * kPi) : 0.0;  // eq. 16
      p.md_smax_factor = x.friction / ((1 - na) / (2 - na) + (1 - nb) / (2 - nb));
      p.rolling_friction = x.rolling_friction;
      p.work_of_adhesion = 2 * x.surface_energy;
      p.adhesive_distance = x.adhesive_distance;
      p.adhesive_fraction = x.adhesive_force_fraction;
      pairs_[a * nmat_ + b] = p;
      max_adhesive_distance_ = std::max(max_adhesive_distance_, p.adhesive_distance);
      max_work_ = std::max(max_work_, p.work_of_adhesion);
      min_e_star_ = std::min(min_e_star_, p.e_star);
    }
  }
}

double ContactModel::max_interaction_gap(double r_max) const {
  switch (adhesion) {
    case AdhesionModel::None: return 0.0;
    case AdhesionModel::DistanceFraction:
    case AdhesionModel::WeightFraction: return max_adhesive_distance_;
    case AdhesionModel::Jkr: {
      // JKR necks until delta_c = a_c^2/R - sqrt(2 pi w a_c / E*), a_c^3/2 = R/4 sqrt(2 pi w/E*).
      if (max_work_ <= 0) return 0.0;
      const double R = r_max, q = std::sqrt(2 * kPi * max_work_ / min_e_star_);
      const double ac = std::pow(R / 4 * q, 2.0 / 3.0);
      return -(ac * ac / R - q * std::sqrt(ac));
    }
  }
  return 0.0;
}

}  // namespace regolith
