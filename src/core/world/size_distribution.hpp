#pragma once
// Particle size distributions (diameters, metres) and a seeded sampler.
//
// A distribution is declared on a number basis (fraction of particles) or a mass basis (fraction
// of solid mass, as sieve curves are). The sampler always draws particles, so a mass-basis
// declaration is converted to its number density n(d) ~ m(d) / d^3 exactly (per table bin).
// The sampler maps std::mt19937_64 words to [0, 1) itself and inverts the number CDF, so a seed
// gives the same diameters with every standard library (std::*_distribution do not).
//
// YAML (one map; lengths in `units`, default m):
//   type: monodisperse | uniform | normal | lognormal | discrete | sieve
//   units: m | mm | um
//   monodisperse: diameter
//   uniform:      min, max, basis (number | mass; mass = uniform mass fraction per diameter)
//   normal:       mean, std, min, max (truncation; default mean -/+ 3 std, min kept > 0)
//   lognormal:    median, and sigma (std of ln d) or geometric_std (= exp(sigma)),
//                 min, max (default median /* geometric_std^3), basis (number | mass; the median
//                 is the median on that basis, the Hatch-Choate shift converts)
//   discrete:     diameters [..], fractions [..] (normalised here), basis (number | mass)
//   sieve:        diameters [..] increasing, passing [..] cumulative fraction passing, from 0 at
//                 the first to 1 at the last (or passing_percent [..] 0..100), basis (default mass),
//                 interpolation: log (default, passing linear in ln d) | linear
#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace YAML {
class Node;
}

namespace regolith {

enum class SizeBasis { Number, Mass };

class SizeDistribution {
 public:
  enum class Kind { Monodisperse, Uniform, Normal, Lognormal, Discrete, Sieve };

  // Factories validate and throw std::invalid_argument naming the field ("<where>.<key>: ...").
  static SizeDistribution monodisperse(double d);
  static SizeDistribution uniform(double dmin, double dmax, SizeBasis basis = SizeBasis::Number);
  static SizeDistribution normal(double mean, double sd, double dmin, double dmax);
  static SizeDistribution lognormal(double median, double sigma_ln, double dmin, double dmax,
                                    SizeBasis basis = SizeBasis::Number);
  static SizeDistribution discrete(const std::vector<double>& d, const std::vector<double>& fraction,
                                   SizeBasis basis = SizeBasis::Number);
  static SizeDistribution sieve(const std::vector<double>& d, const std::vector<double>& passing,
                                SizeBasis basis = SizeBasis::Mass, bool log_interpolation = true);
  static SizeDistribution from_yaml(const YAML::Node& node, const std::string& where = "size_distribution");
  // from_yaml of a YAML text (a configuration keeps its size distribution as text); text that
  // does not parse is "<where>: not valid YAML: ...".
  static SizeDistribution from_yaml_text(const std::string& text, const std::string& where);

  Kind kind() const { return kind_; }
  SizeBasis basis() const { return basis_; }  // as declared

  // One diameter from the generator (consumes exactly one 64-bit word).
  double sample(std::mt19937_64& rng) const { return quantile(unit(rng())); }
  std::vector<double> sample(std::size_t n, std::uint64_t seed) const;
  // [0,1) from a 64-bit word: the top 53 bits, centred in their interval (never 0 or 1).
  static double unit(std::uint64_t word) { return (double(word >> 11) + 0.5) * 0x1.0p-53; }

  double quantile(double u, SizeBasis b = SizeBasis::Number) const;  // inverse CDF on basis b
  double cdf(double d, SizeBasis b = SizeBasis::Number) const;
  // Median diameter on the declared basis (d50 of a sieve curve is the mass median).
  double d50() const { return quantile(0.5, basis_); }
  double d50(SizeBasis b) const { return quantile(0.5, b); }
  // Mean diameter: number mean (D[1,0]) or mass-weighted mean (D[4,3]).
  double mean(SizeBasis b = SizeBasis::Number) const;
  double moment(int k) const;  // E[d^k] over the number distribution, k = 0..6
  double min() const { return lo_; }
  double max() const { return hi_; }
  std::string describe() const;

 private:
  // Number distribution as weighted pieces: an atom (lo == hi) or a power-law density ~ d^p on
  // [lo, hi]; normal and lognormal are analytic. All number CDFs are then exact and invertible.
  struct Piece {
    double lo, hi, weight, p;
  };
  double partial_moment(int k, double d) const;  // int_{min}^{d} x^k n(x) dx, n normalised
  double quantile_number(double u) const;

  Kind kind_ = Kind::Monodisperse;
  SizeBasis basis_ = SizeBasis::Number;
  double lo_ = 0, hi_ = 0;
  double mu_ = 0, sigma_ = 0;   // normal: mean, sd of d; lognormal: of ln d (number basis)
  double za_ = 0, zb_ = 0, zmass_ = 0;  // standardised truncation bounds, their Phi mass
  std::vector<Piece> pieces_;   // Monodisperse, Uniform, Discrete, Sieve
  std::vector<double> cum_;     // cumulative piece weights (size pieces_ + 1)
};

// Standard normal CDF and its inverse (own implementation: refined rational approximation).
double normal_cdf(double z);
double normal_quantile(double u);

}  // namespace regolith
