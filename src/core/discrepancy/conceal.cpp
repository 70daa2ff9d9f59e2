// Concealed-data generator (see conceal.hpp).
#include "discrepancy/conceal.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <sstream>
#include <stdexcept>

#include "discrepancy/analysis.hpp"
#include "discrepancy/candidates.hpp"
#include "io/atomic_file.hpp"
#include "io/yaml_section.hpp"

namespace regolith::discrepancy {
namespace fs = std::filesystem;
namespace {

// Portable normal deviates (splitmix64 + Box-Muller): the same noise on every standard library.
struct Normal {
  std::uint64_t s;
  double uniform() {
    std::uint64_t z = (s += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    z ^= z >> 31;
    return (double(z >> 11) + 0.5) / 9007199254740992.0;
  }
  double operator()() {
    const double u1 = uniform(), u2 = uniform();
    return std::sqrt(-2 * std::log(u1)) * std::cos(6.283185307179586 * u2);
  }
};

std::string n(double v) { return number_text(v); }

// The mechanisms a concealed set switches on: none, one candidate, or a pair "a+b" (strength for
// a, second for b). `unavailable` says why a candidate cannot be switched on over the set's base
// ("" = it can).
struct Switched {
  const Candidate* candidate;
  double strength;
};
std::vector<Switched> switched_on(const std::string& mechanism, double strength, double second,
                                  const std::function<std::string(const Candidate&)>& unavailable) {
  if (mechanism == "none") return {};
  std::vector<std::string> names;
  const std::size_t plus = mechanism.find('+');
  if (plus == std::string::npos) names = {mechanism};
  else names = {mechanism.substr(0, plus), mechanism.substr(plus + 1)};
  if (names.size() == 2 && (names[0] == names[1] || names[1].find('+') != std::string::npos))
    throw std::invalid_argument("mechanism: '" + mechanism + "': a pair names two different candidates, 'a+b'");
  std::vector<Switched> out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    const Candidate* c = find_candidate(names[i]);
    if (!c) throw std::invalid_argument("mechanism: unknown '" + names[i] + "'; known: none, " + candidate_names());
    const std::string why = unavailable(*c);
    if (!why.empty()) throw std::invalid_argument("mechanism: " + names[i] + " cannot be switched on: " + why);
    out.push_back({c, i == 0 ? strength : second});
  }
  return out;
}

// A YAML single-quoted scalar (a parameter's description holds commas).
std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("''") : std::string(1, c);
  return q + "'";
}

// The label's lines for what was switched on: mechanism, strength, parameter (a pair: both
// strengths and parameters too).
std::string key_lines(const std::string& mechanism, const std::vector<Switched>& on) {
  std::ostringstream k;
  k << "mechanism: " << mechanism << "\nstrength: " << n(on.empty() ? 0.0 : on.front().strength) << "\n"
    << "parameter: " << (on.empty() ? std::string("-") : on.front().candidate->parameter) << "\n";
  if (on.size() > 1) {
    k << "strengths: [" << n(on[0].strength) << ", " << n(on[1].strength) << "]\n"
      << "parameters: [" << quoted(on[0].candidate->parameter) << ", " << quoted(on[1].candidate->parameter) << "]\n";
  }
  return k.str();
}

}  // namespace

ConcealResult generate_concealed_triaxial(const ConcealOptions& o) {
  if (o.folder.empty()) throw std::invalid_argument("folder: empty");
  if (o.confining_stresses.size() < 4)
    throw std::invalid_argument("confining_stresses: " + std::to_string(o.confining_stresses.size()) +
                                " given; a concealed triaxial set needs at least 4");
  if (!(o.relative_noise >= 0) || !(o.strain_noise >= 0)) throw std::invalid_argument("noise: must be >= 0");
  const std::vector<Switched> on = switched_on(o.mechanism, o.strength, o.second_strength,
                                               [&](const Candidate& c) { return c.unavailable(o.base); });
  std::vector<TriaxialConfig> configs;
  for (double s : o.confining_stresses) {
    TriaxialConfig c = o.base;
    c.set_parameter("confining_stress", s);
    for (const Switched& x : on) x.candidate->apply_triaxial(c, x.strength);
    c.output_dir.clear();
    c.validate();
    configs.push_back(c);
  }
  const calibration::TriaxialBatchRunner runner = o.runner ? o.runner : threaded_triaxial_runner(o.max_processes);
  ConcealResult res;
  res.runs = runner(configs, {});
  for (std::size_t i = 0; i < res.runs.size(); ++i)
    if (!res.runs[i].ok)
      throw std::runtime_error("concealed run at " + n(o.confining_stresses[i]) + " Pa failed: " + res.runs[i].error);
  fs::create_directories(o.folder);
  Normal noise{o.noise_seed};
  double d50 = 0;
  try {
    d50 = o.base.size_distribution().d50();
  } catch (const std::exception&) {
    d50 = 0.5 * (o.base.d_min + o.base.d_max);
  }
  std::ostringstream m;
  m << "material: " << o.material << "\n"
    << "source: synthetic laboratory (triaxial rig), " << o.confining_stresses.size() << " confining stresses\n"
    << "recordings:\n";
  for (std::size_t i = 0; i < res.runs.size(); ++i) {
    const TriaxialResult& r = res.runs[i];
    const std::string id = "triax-" + std::to_string(i + 1);
    const double rel = o.relative_noise;
    const double peak = r.peak_deviatoric_stress * (1 + rel * noise());
    const double resid = r.residual_deviatoric_stress * (1 + rel * noise());
    const double eps = std::max(1e-4, r.axial_strain_at_peak + o.strain_noise * noise());
    m << "  - id: " << id << "\n    test: triaxial\n"
      << "    conditions: {confining_stress_pa: " << n(o.confining_stresses[i]) << ", gravity_m_s2: " << n(o.base.gravity)
      << ", sample_height_m: " << n(o.base.height) << ", sample_diameter_m: " << n(o.base.diameter)
      << ", porosity: " << n(o.base.porosity) << ", particle_diameter_m: " << n(d50) << "}\n"
      << "    measured: {peak_deviatoric_stress_pa: " << n(peak) << ", peak_deviatoric_stress_pa_std: " << n(rel * std::fabs(peak))
      << ", residual_deviatoric_stress_pa: " << n(resid)
      << ", residual_deviatoric_stress_pa_std: " << n(rel * std::fabs(resid)) << ", axial_strain_at_peak: " << n(eps)
      << ", axial_strain_at_peak_std: " << n(std::max(o.strain_noise, 1e-4)) << "}\n"
      << "    series: " << id << ".csv\n";
    std::ostringstream csv;
    csv << "axial_strain,deviatoric_stress_pa,volumetric_strain\n";
    const double sq = rel * r.peak_deviatoric_stress;
    for (const TriaxialPoint& p : r.curve)
      csv << n(p.axial_strain) << "," << n(p.deviatoric_stress + sq * noise()) << ","
          << n(p.volumetric_strain + 0.2 * o.strain_noise * noise()) << "\n";
    write_file_atomically((fs::path(o.folder) / (id + ".csv")).string(), csv.str(), "concealed series");
  }
  res.manifest = (fs::path(o.folder) / "manifest.yaml").string();
  write_file_atomically(res.manifest, m.str(), "concealed manifest");
  res.key_file = o.key_file.empty() ? fs::path(o.folder).lexically_normal().string() + ".key.yaml" : o.key_file;
  std::ostringstream k;
  k << "# The label of a concealed recording set: what made it. The analysis never reads this file.\n"
    << "set: " << o.folder << "\n" << key_lines(o.mechanism, on)
    << "friction: " << n(o.base.particle_particle.friction) << "\nseed: " << o.base.seed << "\nnoise_seed: " << o.noise_seed
    << "\nrelative_noise: " << n(o.relative_noise) << "\nstrain_noise: " << n(o.strain_noise) << "\n"
    << "particles: " << res.runs.front().particles << "\n";
  write_file_atomically(res.key_file, k.str(), "concealed key");
  return res;
}

AorConcealResult generate_concealed_aor(const AorConcealOptions& o) {
  if (o.folder.empty()) throw std::invalid_argument("folder: empty");
  auto distinct = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return std::size_t(std::unique(v.begin(), v.end()) - v.begin());
  };
  const std::vector<double> sizes = o.grain_sizes.empty() ? std::vector<double>{o.base.d50, 1.5 * o.base.d50} : o.grain_sizes;
  if (distinct(o.gravities) < 3)
    throw std::invalid_argument("gravities: " + std::to_string(distinct(o.gravities)) +
                                " distinct given; a concealed angle-of-repose set needs at least 3");
  if (distinct(sizes) < 2)
    throw std::invalid_argument("grain_sizes: " + std::to_string(distinct(sizes)) +
                                " distinct given; a concealed angle-of-repose set needs at least 2");
  for (std::size_t i = 0; i < o.gravities.size(); ++i)
    if (!(o.gravities[i] > 0)) throw std::invalid_argument("gravities[" + std::to_string(i) + "]: must be > 0");
  for (std::size_t i = 0; i < sizes.size(); ++i)
    if (!(sizes[i] > 0)) throw std::invalid_argument("grain_sizes[" + std::to_string(i) + "]: must be > 0");
  if (!(o.angle_noise_deg >= 0)) throw std::invalid_argument("angle_noise_deg: must be >= 0");
  const std::vector<Switched> on =
      switched_on(o.mechanism, o.strength, o.second_strength, [&](const Candidate& c) {
        return c.aor_unavailable ? c.aor_unavailable(o.base) : std::string("not available in the angle-of-repose protocol");
      });
  std::vector<AorConfig> configs;
  for (double g : o.gravities)
    for (double d : sizes) {
      AorConfig c = o.base;
      c.set_parameter("gravity", g);
      c.set_parameter("d50", d);
      if (o.scale_apparatus) {
        const double f = d / o.base.d50;
        for (double* x : {&c.funnel_outlet_diameter, &c.funnel_top_diameter, &c.funnel_cone_height, &c.funnel_cylinder_height,
                          &c.funnel_height, &c.plate_diameter, &c.cylinder_diameter, &c.cylinder_height})
          *x *= f;
        c.lift_speed *= std::sqrt(f);
      }
      for (const Switched& x : on) x.candidate->apply_aor(c, x.strength);
      c.output_dir.clear();
      try {
        c.validate();
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument("the pile at gravity " + n(g) + " m/s^2, d50 " + n(d) + " m cannot be simulated: " + e.what());
      }
      configs.push_back(c);
    }
  const calibration::AorBatchRunner runner = o.runner ? o.runner : threaded_aor_runner(o.max_processes);
  AorConcealResult res;
  res.runs = runner(configs, {});
  for (std::size_t i = 0; i < res.runs.size(); ++i)
    if (!res.runs[i].ok || !std::isfinite(res.runs[i].angle_deg))
      throw std::runtime_error("concealed pile at gravity " + n(configs[i].gravity) + " m/s^2, d50 " + n(configs[i].d50) +
                               " m failed: " + res.runs[i].error);
  fs::create_directories(o.folder);
  Normal noise{o.noise_seed};
  std::ostringstream m;
  m << "material: " << o.material << "\n"
    << "source: synthetic laboratory (" << o.base.method << " angle of repose), " << o.gravities.size() << " gravities x "
    << sizes.size() << " grain sizes\n"
    << "recordings:\n";
  for (std::size_t i = 0; i < res.runs.size(); ++i) {
    const AorConfig& c = configs[i];
    const std::string id = "aor-" + std::to_string(i + 1);
    const double angle = res.runs[i].angle_deg + o.angle_noise_deg * noise();
    m << "  - id: " << id << "\n    test: angle_of_repose\n"
      << "    conditions: {gravity_m_s2: " << n(c.gravity) << ", particle_diameter_m: " << n(c.d50) << ", method: " << c.method
      << ", plate_diameter_m: " << n(c.plate_diameter);
    if (c.method == "cylinder_lift")
      m << ", cylinder_diameter_m: " << n(c.cylinder_diameter) << ", lift_speed_m_s: " << n(c.lift_speed);
    else
      m << ", funnel_outlet_diameter_m: " << n(c.funnel_outlet_diameter) << ", funnel_height_m: " << n(c.funnel_height);
    m << "}\n    measured: {angle_of_repose_deg: " << n(angle);
    if (o.angle_noise_deg > 0) m << ", angle_of_repose_deg_std: " << n(o.angle_noise_deg);
    m << "}\n";
  }
  res.manifest = (fs::path(o.folder) / "manifest.yaml").string();
  write_file_atomically(res.manifest, m.str(), "concealed manifest");
  res.key_file = o.key_file.empty() ? fs::path(o.folder).lexically_normal().string() + ".key.yaml" : o.key_file;
  std::ostringstream k;
  k << "# The label of a concealed recording set: what made it. The analysis never reads this file.\n"
    << "set: " << o.folder << "\ntest: angle_of_repose\n" << key_lines(o.mechanism, on)
    << "friction: " << n(o.base.particle_particle.friction) << "\nseed: " << o.base.seed << "\nnoise_seed: " << o.noise_seed
    << "\nangle_noise_deg: " << n(o.angle_noise_deg) << "\nparticles: " << o.base.particles << "\nangles_deg: [";
  for (std::size_t i = 0; i < res.runs.size(); ++i) k << (i ? ", " : "") << n(res.runs[i].angle_deg);
  k << "]\n";
  write_file_atomically(res.key_file, k.str(), "concealed key");
  return res;
}

}  // namespace regolith::discrepancy
