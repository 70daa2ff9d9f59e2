#include "material/material.hpp"

#include <cmath>
#include <stdexcept>

namespace regolith {
namespace {
void require(bool ok, const std::string& where, const std::string& key, const std::string& what) {
  if (!ok) throw std::invalid_argument(where + "." + key + ": " + what);
}
bool finite(double x) { return std::isfinite(x); }
}  // namespace

void Material::validate(const std::string& where) const {
  require(finite(density) && density > 0, where, "density", "must be a positive number (kg/m^3)");
  require(finite(youngs_modulus) && youngs_modulus > 0, where, "youngs_modulus",
          "must be a positive number (Pa)");
  require(finite(poisson_ratio) && poisson_ratio > -1.0 && poisson_ratio <= 0.5, where,
          "poisson_ratio", "must lie in (-1, 0.5]");
}

void Interaction::validate(const std::string& where) const {
  require(finite(restitution) && restitution > 0 && restitution <= 1, where, "restitution",
          "must lie in (0, 1]");
  require(finite(friction) && friction >= 0, where, "friction", "must be >= 0");
  require(finite(rolling_friction) && rolling_friction >= 0, where, "rolling_friction",
          "must be >= 0");
  require(finite(tangential_stiffness_ratio) && tangential_stiffness_ratio > 0, where,
          "tangential_stiffness_ratio", "must be > 0");
  require(finite(hysteretic_lambda) && hysteretic_lambda >= 0 && hysteretic_lambda <= 1, where,
          "hysteretic_lambda", "must lie in [0, 1]");
  require(finite(surface_energy) && surface_energy >= 0, where, "surface_energy", "must be >= 0");
  require(finite(adhesive_distance) && adhesive_distance >= 0, where, "adhesive_distance",
          "must be >= 0");
  require(finite(adhesive_force_fraction) && adhesive_force_fraction >= 0, where,
          "adhesive_force_fraction", "must be >= 0");
}

int MaterialTable::add(const Material& m) {
  m.validate("materials." + m.name);
  if (find(m.name) >= 0) throw std::invalid_argument("materials." + m.name + ": duplicate name");
  materials_.push_back(m);
  return size() - 1;
}

int MaterialTable::find(const std::string& name) const {
  for (int i = 0; i < size(); ++i)
    if (materials_[i].name == name) return i;
  return -1;
}

void MaterialTable::set_interaction(int a, int b, const Interaction& x) {
  if (a < 0 || b < 0 || a >= size() || b >= size())
    throw std::invalid_argument("interactions: material index out of range");
  x.validate("interactions." + materials_[a].name + "-" + materials_[b].name);
  if (a > b) std::swap(a, b);
  for (auto& o : overrides_)
    if (o.first == std::make_pair(a, b)) { o.second = x; return; }
  overrides_.push_back({{a, b}, x});
}

const Interaction& MaterialTable::interaction(int a, int b) const {
  if (a > b) std::swap(a, b);
  for (const auto& o : overrides_)
    if (o.first == std::make_pair(a, b)) return o.second;
  return default_;
}

void MaterialTable::validate() const {
  if (materials_.empty()) throw std::invalid_argument("materials: at least one material is needed");
  for (const auto& m : materials_) m.validate("materials." + m.name);
  default_.validate("interactions.default");
}

}  // namespace regolith
