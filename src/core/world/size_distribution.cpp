#include "world/size_distribution.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <set>
#include <sstream>
#include <stdexcept>

namespace regolith {
namespace {

constexpr double kSqrt2 = 1.41421356237309504880;
constexpr double kInvSqrt2Pi = 0.39894228040143267794;

[[noreturn]] void fail(const std::string& where, const std::string& key, const std::string& what) {
  throw std::invalid_argument(where + "." + key + ": " + what);
}
void require(bool ok, const std::string& where, const std::string& key, const std::string& what) {
  if (!ok) fail(where, key, what);
}
bool positive(double x) { return std::isfinite(x) && x > 0; }

// int_a^b x^e dx
double power_integral(double e, double a, double b) {
  if (b <= a) return 0.0;
  if (std::fabs(e + 1) < 1e-12) return std::log(b / a);
  return (std::pow(b, e + 1) - std::pow(a, e + 1)) / (e + 1);
}
// x in [a, b] with int_a^x t^e dt = u * int_a^b t^e dt
double power_inverse(double e, double a, double b, double u) {
  if (b <= a) return a;
  double x;
  if (std::fabs(e + 1) < 1e-12) {
    x = a * std::pow(b / a, u);
  } else {
    const double q = e + 1, aq = std::pow(a, q), bq = std::pow(b, q);
    x = std::pow(aq + u * (bq - aq), 1.0 / q);
  }
  return std::min(std::max(x, a), b);
}
double normal_pdf(double z) { return kInvSqrt2Pi * std::exp(-0.5 * z * z); }

}  // namespace

double normal_cdf(double z) { return 0.5 * std::erfc(-z / kSqrt2); }

double normal_quantile(double u) {
  if (!(u > 0 && u < 1)) {
    if (u == 0) return -HUGE_VAL;
    if (u == 1) return HUGE_VAL;
    throw std::invalid_argument("normal_quantile: u must lie in [0, 1]");
  }
  // Rational start (Acklam's form), then Halley steps on Phi(x) - u: the steps, not the start,
  // set the accuracy, so the result is good to a few ulp wherever erfc is.
  static const double a[] = {-3.969683028665376e+01, 2.209460984245205e+02, -2.759285104469687e+02,
                             1.383577518672690e+02,  -3.066479806614716e+01, 2.506628277459239e+00};
  static const double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                             6.680131188771972e+01,  -1.328068155288572e+01};
  static const double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                             -2.549732539343734e+00, 4.374664141464968e+00,  2.938163982698783e+00};
  static const double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                             3.754408661907416e+00};
  const double lo = 0.02425;
  double x;
  if (u < lo || u > 1 - lo) {
    const double q = std::sqrt(-2 * std::log(u < lo ? u : 1 - u));
    x = (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
    if (u > 1 - lo) x = -x;
  } else {
    const double q = u - 0.5, r = q * q;
    x = (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
        (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1);
  }
  for (int it = 0; it < 3; ++it) {
    // Work on the smaller tail so the residual keeps its relative precision.
    const double e = x < 0 ? normal_cdf(x) - u : (1 - u) - normal_cdf(-x);
    const double g = e / normal_pdf(x);
    x -= g / (1 + 0.5 * x * g);
  }
  return x;
}

// ------------------------------------------------------------------------------- factories
SizeDistribution SizeDistribution::monodisperse(double d) {
  require(positive(d), "monodisperse", "diameter", "must be a positive number (m)");
  SizeDistribution s;
  s.kind_ = Kind::Monodisperse;
  s.lo_ = s.hi_ = d;
  s.pieces_ = {{d, d, 1.0, 0.0}};
  s.cum_ = {0.0, 1.0};
  return s;
}

SizeDistribution SizeDistribution::uniform(double dmin, double dmax, SizeBasis basis) {
  require(positive(dmin), "uniform", "min", "must be a positive number (m)");
  require(positive(dmax) && dmax > dmin, "uniform", "max", "must be a number > min");
  SizeDistribution s;
  s.kind_ = Kind::Uniform;
  s.basis_ = basis;
  s.lo_ = dmin;
  s.hi_ = dmax;
  // Uniform mass per unit diameter means a number density ~ d^-3.
  s.pieces_ = {{dmin, dmax, 1.0, basis == SizeBasis::Mass ? -3.0 : 0.0}};
  s.cum_ = {0.0, 1.0};
  return s;
}

SizeDistribution SizeDistribution::normal(double mean, double sd, double dmin, double dmax) {
  require(positive(mean), "normal", "mean", "must be a positive number (m)");
  require(positive(sd), "normal", "std", "must be a positive number (m)");
  require(positive(dmin), "normal", "min", "must be a positive number (m); diameters are > 0");
  require(std::isfinite(dmax) && dmax > dmin, "normal", "max", "must be a number > min");
  SizeDistribution s;
  s.kind_ = Kind::Normal;
  s.lo_ = dmin;
  s.hi_ = dmax;
  s.mu_ = mean;
  s.sigma_ = sd;
  s.za_ = (dmin - mean) / sd;
  s.zb_ = (dmax - mean) / sd;
  s.zmass_ = normal_cdf(s.zb_) - normal_cdf(s.za_);
  require(s.zmass_ > 1e-12, "normal", "min", "the truncation [min, max] holds no probability");
  return s;
}

SizeDistribution SizeDistribution::lognormal(double median, double sigma_ln, double dmin, double dmax,
                                             SizeBasis basis) {
  require(positive(median), "lognormal", "median", "must be a positive number (m)");
  require(positive(sigma_ln), "lognormal", "sigma", "must be a positive number (std of ln d)");
  require(positive(dmin), "lognormal", "min", "must be a positive number (m)");
  require(std::isfinite(dmax) && dmax > dmin, "lognormal", "max", "must be a number > min");
  SizeDistribution s;
  s.kind_ = Kind::Lognormal;
  s.basis_ = basis;
  s.lo_ = dmin;
  s.hi_ = dmax;
  s.sigma_ = sigma_ln;
  // Hatch-Choate: the mass distribution of a number-lognormal is lognormal with mu + 3 sigma^2.
  s.mu_ = std::log(median) - (basis == SizeBasis::Mass ? 3 * sigma_ln * sigma_ln : 0.0);
  s.za_ = (std::log(dmin) - s.mu_) / sigma_ln;
  s.zb_ = (std::log(dmax) - s.mu_) / sigma_ln;
  s.zmass_ = normal_cdf(s.zb_) - normal_cdf(s.za_);
  require(s.zmass_ > 1e-12, "lognormal", "min", "the truncation [min, max] holds no probability");
  return s;
}

SizeDistribution SizeDistribution::discrete(const std::vector<double>& d, const std::vector<double>& f,
                                            SizeBasis basis) {
  require(!d.empty(), "discrete", "diameters", "must list at least one diameter");
  require(f.size() == d.size(), "discrete", "fractions", "must have one entry per diameter");
  std::vector<std::size_t> order(d.size());
  std::iota(order.begin(), order.end(), 0);
  double total = 0;
  for (std::size_t i = 0; i < d.size(); ++i) {
    require(positive(d[i]), "discrete", "diameters", "must be positive numbers (m)");
    require(std::isfinite(f[i]) && f[i] >= 0, "discrete", "fractions", "must be numbers >= 0");
  }
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return d[a] < d[b]; });
  SizeDistribution s;
  s.kind_ = Kind::Discrete;
  s.basis_ = basis;
  for (std::size_t i : order) {
    // A mass fraction f at diameter d is f / d^3 particles (up to a common factor).
    const double w = basis == SizeBasis::Mass ? f[i] / (d[i] * d[i] * d[i]) : f[i];
    if (w > 0) s.pieces_.push_back({d[i], d[i], w, 0.0});
    total += w;
  }
  require(total > 0, "discrete", "fractions", "must not all be zero");
  s.cum_ = {0.0};
  for (auto& p : s.pieces_) {
    p.weight /= total;
    s.cum_.push_back(s.cum_.back() + p.weight);
  }
  s.cum_.back() = 1.0;
  s.lo_ = s.pieces_.front().lo;
  s.hi_ = s.pieces_.back().hi;
  return s;
}

SizeDistribution SizeDistribution::sieve(const std::vector<double>& d, const std::vector<double>& P,
                                         SizeBasis basis, bool log_interp) {
  require(d.size() >= 2, "sieve", "diameters", "must list at least two sieve sizes");
  require(P.size() == d.size(), "sieve", "passing", "must have one entry per diameter");
  for (std::size_t i = 0; i < d.size(); ++i) {
    require(positive(d[i]), "sieve", "diameters", "must be positive numbers (m)");
    require(i == 0 || d[i] > d[i - 1], "sieve", "diameters", "must increase strictly");
    require(std::isfinite(P[i]) && P[i] >= 0 && P[i] <= 1 + 1e-9, "sieve", "passing",
            "must be fractions in [0, 1]");
    require(i == 0 || P[i] >= P[i - 1], "sieve", "passing", "must not decrease (cumulative)");
  }
  require(std::fabs(P.front()) < 1e-9, "sieve", "passing",
          "must start at 0 (the smallest diameter is the smallest particle)");
  require(std::fabs(P.back() - 1) < 1e-9, "sieve", "passing", "must end at 1 (all material passes)");
  SizeDistribution s;
  s.kind_ = Kind::Sieve;
  s.basis_ = basis;
  // Within a bin the declared-basis density is constant in d (linear) or in ln d (log).
  const double pd = log_interp ? -1.0 : 0.0;
  const double pn = basis == SizeBasis::Mass ? pd - 3 : pd;
  double total = 0;
  for (std::size_t i = 0; i + 1 < d.size(); ++i) {
    const double dp = P[i + 1] - P[i];
    if (dp <= 0) continue;
    double w = dp;
    if (basis == SizeBasis::Mass)
      w *= power_integral(pn, d[i], d[i + 1]) / power_integral(pd, d[i], d[i + 1]);
    s.pieces_.push_back({d[i], d[i + 1], w, pn});
    total += w;
  }
  s.cum_ = {0.0};
  for (auto& p : s.pieces_) {
    p.weight /= total;
    s.cum_.push_back(s.cum_.back() + p.weight);
  }
  s.cum_.back() = 1.0;
  s.lo_ = s.pieces_.front().lo;
  s.hi_ = s.pieces_.back().hi;
  return s;
}

// ------------------------------------------------------------------------------- yaml
SizeDistribution SizeDistribution::from_yaml_text(const std::string& text, const std::string& where) {
  YAML::Node n;
  try {
    n = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(where + ": not valid YAML: " + e.what());
  }
  return from_yaml(n, where);
}

SizeDistribution SizeDistribution::from_yaml(const YAML::Node& n, const std::string& where) {
  if (!n || !n.IsMap()) throw std::invalid_argument(where + ": must be a map with a 'type'");
  const std::string type = n["type"] ? n["type"].as<std::string>() : "";
  static const std::map<std::string, std::set<std::string>> keys = {
      {"monodisperse", {"diameter"}},
      {"uniform", {"min", "max", "basis"}},
      {"normal", {"mean", "std", "min", "max"}},
      {"lognormal", {"median", "sigma", "geometric_std", "min", "max", "basis"}},
      {"discrete", {"diameters", "fractions", "basis"}},
      {"sieve", {"diameters", "passing", "passing_percent", "basis", "interpolation"}}};
  auto it = keys.find(type);
  if (it == keys.end())
    fail(where, "type", "'" + type + "' is not one of monodisperse, uniform, normal, lognormal, discrete, sieve");
  for (const auto& kv : n) {
    const std::string k = kv.first.as<std::string>();
    if (k != "type" && k != "units" && !it->second.count(k))
      fail(where, k, "is not a key of a " + type + " distribution");
  }
  double unit = 1.0;
  if (n["units"]) {
    const std::string u = n["units"].as<std::string>();
    if (u == "m") unit = 1.0;
    else if (u == "mm") unit = 1e-3;
    else if (u == "um") unit = 1e-6;
    else fail(where, "units", "'" + u + "' is not one of m, mm, um");
  }
  auto num = [&](const char* key, bool length) -> double {
    if (!n[key]) fail(where, key, "is required for a " + type + " distribution");
    double v;
    try {
      v = n[key].as<double>();
    } catch (const YAML::Exception&) {
      fail(where, key, "must be a number");
    }
    return length ? v * unit : v;
  };
  auto opt = [&](const char* key, double dflt) { return n[key] ? num(key, true) : dflt; };
  auto list = [&](const char* key, double scale) {
    if (!n[key] || !n[key].IsSequence()) fail(where, key, "must be a list of numbers");
    std::vector<double> v;
    try {
      for (const auto& x : n[key]) v.push_back(x.as<double>() * scale);
    } catch (const YAML::Exception&) {
      fail(where, key, "must be a list of numbers");
    }
    return v;
  };
  auto basis = [&](SizeBasis dflt) {
    if (!n["basis"]) return dflt;
    const std::string b = n["basis"].as<std::string>();
    if (b == "number") return SizeBasis::Number;
    if (b == "mass") return SizeBasis::Mass;
    fail(where, "basis", "'" + b + "' is not one of number, mass");
  };
  // Re-prefix the factories' messages with the caller's location.
  auto wrap = [&](auto&& make) -> SizeDistribution {
    try {
      return make();
    } catch (const std::invalid_argument& e) {
      std::string m = e.what();
      const auto dot = m.find('.');
      throw std::invalid_argument(where + m.substr(dot == std::string::npos ? 0 : dot));
    }
  };
  if (type == "monodisperse") return wrap([&] { return monodisperse(num("diameter", true)); });
  if (type == "uniform")
    return wrap([&] { return uniform(num("min", true), num("max", true), basis(SizeBasis::Number)); });
  if (type == "normal") {
    const double m = num("mean", true), sd = num("std", true);
    if (!n["min"] && !(m - 3 * sd > 0))
      fail(where, "min", "mean - 3 std is not positive; give the truncation min explicitly");
    return wrap([&] { return normal(m, sd, opt("min", m - 3 * sd), opt("max", m + 3 * sd)); });
  }
  if (type == "lognormal") {
    const double med = num("median", true);
    double s;
    if (n["sigma"] && n["geometric_std"]) fail(where, "sigma", "give sigma or geometric_std, not both");
    if (n["geometric_std"]) {
      const double g = num("geometric_std", false);
      require(std::isfinite(g) && g > 1, where, "geometric_std", "must be a number > 1");
      s = std::log(g);
    } else {
      s = num("sigma", false);
    }
    const double spread = std::isfinite(s) && s > 0 ? std::exp(3 * s) : 1.0;
    return wrap([&] { return lognormal(med, s, opt("min", med / spread), opt("max", med * spread), basis(SizeBasis::Number)); });
  }
  if (type == "discrete")
    return wrap([&] { return discrete(list("diameters", unit), list("fractions", 1.0), basis(SizeBasis::Number)); });
  // sieve
  if (n["passing"] && n["passing_percent"]) fail(where, "passing", "give passing or passing_percent, not both");
  bool log_interp = true;
  if (n["interpolation"]) {
    const std::string i = n["interpolation"].as<std::string>();
    if (i == "linear") log_interp = false;
    else if (i != "log") fail(where, "interpolation", "'" + i + "' is not one of log, linear");
  }
  const std::vector<double> P = n["passing_percent"] ? list("passing_percent", 0.01) : list("passing", 1.0);
  return wrap([&] { return sieve(list("diameters", unit), P, basis(SizeBasis::Mass), log_interp); });
}

// ------------------------------------------------------------------------------- queries
std::vector<double> SizeDistribution::sample(std::size_t n, std::uint64_t seed) const {
  std::mt19937_64 rng(seed);
  std::vector<double> d(n);
  for (auto& x : d) x = sample(rng);
  return d;
}

double SizeDistribution::partial_moment(int k, double d) const {
  if (d < lo_) return 0.0;
  d = std::min(d, hi_);
  switch (kind_) {
    case Kind::Normal: {
      // x = mu + sigma z; int z^j phi(z) over [za, z] by the recursion
      // J_j = -[z^{j-1} phi]_{za}^{z} + (j - 1) J_{j-2}.
      const double z = (d - mu_) / sigma_, a = za_;
      double J[8];
      J[0] = normal_cdf(z) - normal_cdf(a);
      J[1] = normal_pdf(a) - normal_pdf(z);
      for (int j = 2; j <= k; ++j)
        J[j] = std::pow(a, j - 1) * normal_pdf(a) - std::pow(z, j - 1) * normal_pdf(z) + (j - 1) * J[j - 2];
      double s = 0, binom = 1;
      for (int j = 0; j <= k; ++j) {
        s += binom * std::pow(mu_, k - j) * std::pow(sigma_, j) * J[j];
        binom = binom * (k - j) / (j + 1);
      }
      return s / zmass_;
    }
    case Kind::Lognormal: {
      const double z = (std::log(d) - mu_) / sigma_;
      return std::exp(k * mu_ + 0.5 * k * k * sigma_ * sigma_) *
             (normal_cdf(z - k * sigma_) - normal_cdf(za_ - k * sigma_)) / zmass_;
    }
    default: {
      double s = 0;
      for (const auto& p : pieces_) {
        if (p.lo >= d && !(p.lo == p.hi && p.lo == d)) break;
        if (p.lo == p.hi) {
          s += p.weight * std::pow(p.lo, k);
        } else {
          s += p.weight * power_integral(p.p + k, p.lo, std::min(d, p.hi)) / power_integral(p.p, p.lo, p.hi);
        }
      }
      return s;
    }
  }
}

double SizeDistribution::moment(int k) const {
  if (k < 0 || k > 6) throw std::invalid_argument("SizeDistribution::moment: k must lie in 0..6");
  return partial_moment(k, hi_);
}

double SizeDistribution::mean(SizeBasis b) const {
  return b == SizeBasis::Number ? moment(1) : moment(4) / moment(3);
}

double SizeDistribution::cdf(double d, SizeBasis b) const {
  if (d < lo_) return 0.0;
  if (d >= hi_) return 1.0;
  const int k = b == SizeBasis::Number ? 0 : 3;
  return partial_moment(k, d) / moment(k);
}

double SizeDistribution::quantile_number(double u) const {
  switch (kind_) {
    case Kind::Normal:
      return std::min(std::max(mu_ + sigma_ * normal_quantile(normal_cdf(za_) + u * zmass_), lo_), hi_);
    case Kind::Lognormal:
      return std::min(std::max(std::exp(mu_ + sigma_ * normal_quantile(normal_cdf(za_) + u * zmass_)), lo_), hi_);
    default: {
      const auto it = std::upper_bound(cum_.begin(), cum_.end(), u);
      std::size_t i = std::size_t(std::max<long>(0, long(it - cum_.begin()) - 1));
      i = std::min(i, pieces_.size() - 1);
      const Piece& p = pieces_[i];
      if (p.lo == p.hi) return p.lo;
      const double v = std::min(std::max((u - cum_[i]) / p.weight, 0.0), 1.0);
      return power_inverse(p.p, p.lo, p.hi, v);
    }
  }
}

double SizeDistribution::quantile(double u, SizeBasis b) const {
  if (!(u >= 0 && u <= 1)) throw std::invalid_argument("SizeDistribution::quantile: u must lie in [0, 1]");
  if (b == SizeBasis::Number) return quantile_number(u);
  switch (kind_) {
    case Kind::Lognormal: {
      // The mass distribution is lognormal(mu + 3 sigma^2) on the same truncation.
      const double m = mu_ + 3 * sigma_ * sigma_;
      const double a = normal_cdf((std::log(lo_) - m) / sigma_), bb = normal_cdf((std::log(hi_) - m) / sigma_);
      return std::min(std::max(std::exp(m + sigma_ * normal_quantile(a + u * (bb - a))), lo_), hi_);
    }
    case Kind::Normal: {
      // Monotone mass CDF: bisection to the last bit of the interval.
      const double target = u * moment(3);
      double a = lo_, c = hi_;
      for (int it = 0; it < 200 && c - a > 1e-15 * c; ++it) {
        const double m = 0.5 * (a + c);
        (partial_moment(3, m) < target ? a : c) = m;
      }
      return 0.5 * (a + c);
    }
    default: {
      // Mass weights per piece, then the power-law inverse with exponent p + 3.
      std::vector<double> w;
      double total = 0;
      for (const auto& p : pieces_) {
        const double m = p.lo == p.hi ? p.weight * p.lo * p.lo * p.lo
                                      : p.weight * power_integral(p.p + 3, p.lo, p.hi) / power_integral(p.p, p.lo, p.hi);
        w.push_back(m);
        total += m;
      }
      double acc = 0;
      for (std::size_t i = 0; i < pieces_.size(); ++i) {
        const double f = w[i] / total;
        if (acc + f >= u || i + 1 == pieces_.size()) {
          const Piece& p = pieces_[i];
          if (p.lo == p.hi) return p.lo;
          return power_inverse(p.p + 3, p.lo, p.hi, std::min(std::max((u - acc) / f, 0.0), 1.0));
        }
        acc += f;
      }
      return hi_;
    }
  }
}

std::string SizeDistribution::describe() const {
  std::ostringstream s;
  s.precision(6);
  const char* b = basis_ == SizeBasis::Mass ? "mass" : "number";
  switch (kind_) {
    case Kind::Monodisperse: s << "monodisperse(d=" << lo_ << " m)"; break;
    case Kind::Uniform: s << "uniform(" << lo_ << ".." << hi_ << " m, " << b << ")"; break;
    case Kind::Normal: s << "normal(mean=" << mu_ << ", std=" << sigma_ << ", " << lo_ << ".." << hi_ << " m)"; break;
    case Kind::Lognormal:
      s << "lognormal(number median=" << std::exp(mu_) << " m, sigma=" << sigma_ << ", " << lo_ << ".." << hi_
        << " m, declared " << b << ")";
      break;
    case Kind::Discrete: s << "discrete(" << pieces_.size() << " sizes, " << b << ")"; break;
    case Kind::Sieve: s << "sieve(" << pieces_.size() << " bins, " << lo_ << ".." << hi_ << " m, " << b << ")"; break;
  }
  return s.str();
}

}  // namespace regolith
