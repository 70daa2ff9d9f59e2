// One single-wheel rig run from a configuration (bullet_single_wheel_run.hpp): the configuration's
// YAML, the run on a loaded bed, the result file and the progress lines.
#include "coupling/bullet_single_wheel_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "io/atomic_file.hpp"
#include "io/config_file.hpp"
#include "io/progress_line.hpp"
#include "io/vtk.hpp"
#include "io/yaml_section.hpp"
#include "terrain/bed.hpp"
#include "terrain/bed_window.hpp"
#include "world/world.hpp"

namespace regolith {

namespace {

[[noreturn]] void bad(const std::string& field, const std::string& what) {
  throw std::invalid_argument(field + ": " + what);
}

bool valid_tag(const std::string& t) {
  if (t.empty() || t.size() > 100) return false;
  for (char ch : t) {
    const bool ok = (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') || ch == '_' ||
                    ch == '.' || ch == '+' || ch == '-';
    if (!ok) return false;
  }
  return t != "." && t != "..";
}

const char* const kSampleColumns[] = {"time_s", "phase", "x_m", "z_m", "sinkage_m", "omega_rad_s",
                                      "carriage_speed_m_s", "slip", "drawbar_pull_n", "ground_fx_n",
                                      "normal_load_n", "driving_torque_nm", "ground_torque_nm", "contacts",
                                      "patch_grains", "patch_length_m", "patch_width_m", "entry_angle_rad",
                                      "exit_angle_rad"};
constexpr std::size_t kSampleColumnCount = sizeof kSampleColumns / sizeof kSampleColumns[0];

struct StatsField {
  const char* key;
  WindowStats RigSteady::*member;
};
const StatsField kStats[] = {{"sinkage_m", &RigSteady::sinkage},
                             {"slip", &RigSteady::slip},
                             {"drawbar_pull_n", &RigSteady::drawbar_pull},
                             {"ground_fx_n", &RigSteady::ground_fx},
                             {"normal_load_n", &RigSteady::normal_load},
                             {"driving_torque_nm", &RigSteady::driving_torque},
                             {"ground_torque_nm", &RigSteady::ground_torque},
                             {"contacts", &RigSteady::contacts},
                             {"entry_angle_rad", &RigSteady::entry_angle},
                             {"exit_angle_rad", &RigSteady::exit_angle},
                             {"patch_length_m", &RigSteady::patch_length}};

std::string t(double v) { return number_text(v); }

}  // namespace

std::string single_wheel_tag(double s) {
  char b[32];
  std::snprintf(b, sizeof b, "slip_%+.2f", s);
  std::string out = b;
  for (char& c : out)
    if (c == '.') c = '_';
    else if (c == '+') c = 'p';
    else if (c == '-') c = 'm';
  return out;
}

double single_wheel_load(const RigSettings& s, double g) {
  return s.normal_load > 0 ? s.normal_load : (s.geometry.wheel_mass + s.geometry.mount_mass) * g;
}

// ---------------------------------------------------------------- configuration

void SingleWheelRunConfig::validate() const {
  if (bed.empty()) bad("bed", "the saved bed's YAML is required");
  if (threads < 0 || threads > 256) bad("threads", "must be in [0, 256] (0: the bed's)");
  if (!(std::isfinite(vtk_every) && vtk_every >= 0)) bad("vtk_every", "must be a finite number >= 0 (s)");
  if (!valid_tag(tag)) bad("tag", "'" + tag + "' must be 1-100 of the characters A-Z a-z 0-9 _ . + -");
  try {
    rig.validate();
  } catch (const std::invalid_argument& e) {
    bad("rig", e.what());
  }
}

std::string SingleWheelRunConfig::to_yaml() const {
  const RigGeometry& g = rig.geometry;
  YAML::Emitter e;
  e << YAML::BeginMap;
  e << YAML::Key << "bed" << YAML::Value << bed;
  e << YAML::Key << "threads" << YAML::Value << threads;
  e << YAML::Key << "vtk_every" << YAML::Value << t(vtk_every);
  e << YAML::Key << "output_dir" << YAML::Value << output_dir;
  e << YAML::Key << "tag" << YAML::Value << tag;
  e << YAML::Key << "working_dir" << YAML::Value << working_dir;
  e << YAML::Key << "rig" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "slip" << YAML::Value << t(rig.slip);
  e << YAML::Key << "normal_load" << YAML::Value << t(rig.normal_load);
  e << YAML::Key << "angular_velocity" << YAML::Value << t(rig.angular_velocity);
  e << YAML::Key << "coupling_period" << YAML::Value << t(rig.coupling_period);
  e << YAML::Key << "start_x" << YAML::Value << t(rig.start_x);
  e << YAML::Key << "start_gap" << YAML::Value << t(rig.start_gap);
  e << YAML::Key << "sink_time" << YAML::Value << t(rig.sink_time);
  e << YAML::Key << "ramp_time" << YAML::Value << t(rig.ramp_time);
  e << YAML::Key << "drive_time" << YAML::Value << t(rig.drive_time);
  e << YAML::Key << "steady_fraction" << YAML::Value << t(rig.steady_fraction);
  e << YAML::Key << "sample_interval" << YAML::Value << t(rig.sample_interval);
  e << YAML::Key << "floor_margin" << YAML::Value << t(rig.floor_margin);
  e << YAML::Key << "geometry" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "wheel_radius" << YAML::Value << t(g.wheel_radius);
  e << YAML::Key << "wheel_width" << YAML::Value << t(g.wheel_width);
  e << YAML::Key << "wheel_mass" << YAML::Value << t(g.wheel_mass);
  e << YAML::Key << "mount_mass" << YAML::Value << t(g.mount_mass);
  e << YAML::Key << "carriage_mass" << YAML::Value << t(g.carriage_mass);
  e << YAML::Key << "max_wheel_torque" << YAML::Value << t(g.max_wheel_torque);
  e << YAML::Key << "max_carriage_force" << YAML::Value << t(g.max_carriage_force);
  e << YAML::Key << "vertical_travel" << YAML::Value << t(g.vertical_travel);
  e << YAML::Key << "vertical_damping" << YAML::Value << t(g.vertical_damping);
  e << YAML::EndMap;
  e << YAML::Key << "grousers" << YAML::Value << YAML::Flow << YAML::BeginMap;
  e << YAML::Key << "count" << YAML::Value << rig.grousers.count;
  e << YAML::Key << "height" << YAML::Value << t(rig.grousers.height);
  e << YAML::Key << "thickness" << YAML::Value << t(rig.grousers.thickness);
  e << YAML::EndMap;
  e << YAML::EndMap;
  e << YAML::EndMap;
  return e.c_str();
}

SingleWheelRunConfig SingleWheelRunConfig::from_yaml(const YAML::Node& root, const std::string& file) {
  SingleWheelRunConfig c;
  if (!root.IsMap()) throw std::invalid_argument((file.empty() ? "" : file + ": ") + "a single-wheel run configuration must be a map");
  YamlSection top(root, "", file);
  top.str("bed", c.bed);
  top.integer("threads", c.threads);
  top.num("vtk_every", c.vtk_every);
  top.str("output_dir", c.output_dir);
  top.str("tag", c.tag);
  top.str("working_dir", c.working_dir);
  {
    YamlSection s = top.sub("rig");
    RigSettings& r = c.rig;
    s.num("slip", r.slip);
    s.num("normal_load", r.normal_load);
    s.num("angular_velocity", r.angular_velocity);
    s.num("coupling_period", r.coupling_period);
    s.num("start_x", r.start_x);
    s.num("start_gap", r.start_gap);
    s.num("sink_time", r.sink_time);
    s.num("ramp_time", r.ramp_time);
    s.num("drive_time", r.drive_time);
    s.num("steady_fraction", r.steady_fraction);
    s.num("sample_interval", r.sample_interval);
    s.num("floor_margin", r.floor_margin);
    {
      YamlSection gs = s.sub("geometry");
      RigGeometry& g = r.geometry;
      gs.num("wheel_radius", g.wheel_radius);
      gs.num("wheel_width", g.wheel_width);
      gs.num("wheel_mass", g.wheel_mass);
      gs.num("mount_mass", g.mount_mass);
      gs.num("carriage_mass", g.carriage_mass);
      gs.num("max_wheel_torque", g.max_wheel_torque);
      gs.num("max_carriage_force", g.max_carriage_force);
      gs.num("vertical_travel", g.vertical_travel);
      gs.num("vertical_damping", g.vertical_damping);
      gs.finish();
    }
    {
      YamlSection gs = s.sub("grousers");
      gs.integer("count", r.grousers.count);
      gs.num("height", r.grousers.height);
      gs.num("thickness", r.grousers.thickness);
      gs.finish();
    }
    s.finish();
  }
  top.finish();
  validate_in_file(c, file);
  return c;
}

SingleWheelRunConfig SingleWheelRunConfig::load(const std::string& path) { return from_yaml(load_yaml_file(path), path); }

// ---------------------------------------------------------------- the run

SingleWheelRunResult run_single_wheel(const SingleWheelRunConfig& c, const SingleWheelProgressFn& progress) {
  SingleWheelRunResult r;
  r.bed = c.bed;
  r.tag = c.tag;
  r.set_slip = c.rig.slip;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    c.validate();
    auto bed = Bed::load(c.bed);
    if (c.threads > 0) bed->world().settings().threads = c.threads;
    RigSettings s = c.rig;
    s.gravity = bed->world().settings().gravity;
    r.gravity = -s.gravity.z();
    r.grains = bed->world().particles().size();
    r.normal_load_set = single_wheel_load(s, r.gravity);
    r.wheel_radius = s.geometry.wheel_radius;
    r.wheel_width = s.geometry.wheel_width;
    r.grouser_count = s.grousers.count;
    r.grouser_height = s.grousers.height;
    r.angular_velocity = s.angular_velocity;
    r.coupling_period = s.coupling_period;
    r.dem_dt = bed->world().dt();
    DrivenBodies bodies(bed->world());
    DrivenBodiesGround ground(bodies, bed->wall_material());
    // A long drive on a recycled bed: the window follows the wheel, and sinkage is measured
    // against the surface the window lays down: the template slab's, repeated, until the window
    // has surveyed the settled ground (BedWindow::survey) ahead of the wheel.
    std::unique_ptr<BedWindow> window;
    HeightMap surface = bed->initial_height_map();
    if (bed->description().recycling.enabled) {
      window = std::make_unique<BedWindow>(*bed);
      const double x0 = s.start_position();
      const double v = carriage_speed_for_slip(s.slip, s.angular_velocity, s.geometry.wheel_radius);
      surface = window->extended_surface(surface, x0 + std::abs(v) * (s.ramp_time + s.drive_time) + bed->length());
      r.recycled = true;
    }
    SingleWheelRig rig(ground, s, surface, 0.0);
    rig.set_contact_source(&bed->world(), &bodies.wall(ground.body_index(0)));
    r.max_grains = bed->world().particles().size();
    std::unique_ptr<VtkSeries> vtk;
    if (c.vtk_every > 0 && !c.output_dir.empty()) vtk = std::make_unique<VtkSeries>(c.output_dir + "/vtk_" + c.tag);
    double next_vtk = 0;
    const auto on_sample = [&](const RigSample& x, double f) {
      if (vtk && x.time >= next_vtk - 1e-12) {
        vtk->write(bed->world());
        next_vtk += c.vtk_every;
      }
      if (progress) {
        SingleWheelProgress p;
        p.phase = x.phase;
        p.time = x.time;
        p.sinkage = x.sinkage;
        p.drawbar_pull = x.drawbar_pull;
        p.normal_load = x.normal_load;
        p.driving_torque = x.driving_torque;
        p.contacts = x.contacts;
        p.fraction_done = f;
        progress(p);
      }
    };
    while (rig.advance_sample()) {
      if (window) {
        window->follow(rig.samples().back().x);
        if (window->survey(surface)) rig.set_surface(surface);
        r.max_grains = std::max(r.max_grains, bed->world().particles().size());
      }
      on_sample(rig.samples().back(), rig.cosim().time() / rig.total_time());
    }
    r.steady = rig.steady();
    if (window) {
      r.window_shifts = window->shifts();
      r.window_removed = window->removed();
      r.window_inserted = window->inserted();
    }
    r.samples = rig.samples();
    r.simulated_seconds = rig.cosim().time();
    r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const CoSimTiming& tm = rig.cosim().timing();
    if (r.wall_seconds > 0) {
      r.share_dem = tm.ground_s / r.wall_seconds;
      r.share_bullet = tm.bullet_s / r.wall_seconds;
      r.share_exchange = tm.exchange_s / r.wall_seconds;
    }
    r.ok = r.steady.ok;
    r.error = r.steady.ok ? "" : r.steady.failure;
  } catch (const std::exception& e) {
    r.ok = false;
    r.error = e.what();
    r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  return r;
}

// ---------------------------------------------------------------- result file

void emit_recycling(YAML::Emitter& e, const SingleWheelRunResult& r) {
  if (!r.recycled) return;
  e << YAML::Key << "recycling" << YAML::Value << YAML::BeginMap << YAML::Key << "shifts" << YAML::Value
    << r.window_shifts << YAML::Key << "removed" << YAML::Value << r.window_removed << YAML::Key << "inserted"
    << YAML::Value << r.window_inserted << YAML::Key << "max_grains" << YAML::Value << r.max_grains
    << YAML::EndMap;
}

std::string single_wheel_result_yaml(const SingleWheelRunResult& r) {
  YAML::Emitter e;
  e << YAML::Comment("A single-wheel rig run (regolith_wheel); steady = means and std over the steady window's samples");
  e << YAML::BeginMap;
  e << YAML::Key << "result" << YAML::Value << "single_wheel";
  e << YAML::Key << "ok" << YAML::Value << r.ok;
  e << YAML::Key << "error" << YAML::Value << r.error;
  e << YAML::Key << "bed" << YAML::Value << r.bed;
  e << YAML::Key << "tag" << YAML::Value << r.tag;
  e << YAML::Key << "grains" << YAML::Value << r.grains;
  emit_recycling(e, r);
  e << YAML::Key << "gravity_m_s2" << YAML::Value << t(r.gravity);
  e << YAML::Key << "set_slip" << YAML::Value << t(r.set_slip);
  e << YAML::Key << "normal_load_set_n" << YAML::Value << t(r.normal_load_set);
  e << YAML::Key << "wheel_radius_m" << YAML::Value << t(r.wheel_radius);
  e << YAML::Key << "wheel_width_m" << YAML::Value << t(r.wheel_width);
  e << YAML::Key << "grouser_count" << YAML::Value << r.grouser_count;
  e << YAML::Key << "grouser_height_m" << YAML::Value << t(r.grouser_height);
  e << YAML::Key << "angular_velocity_rad_s" << YAML::Value << t(r.angular_velocity);
  e << YAML::Key << "coupling_period_s" << YAML::Value << t(r.coupling_period);
  e << YAML::Key << "dem_dt_s" << YAML::Value << t(r.dem_dt);
  e << YAML::Key << "steady" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "ok" << YAML::Value << r.steady.ok;
  e << YAML::Key << "failure" << YAML::Value << r.steady.failure;
  e << YAML::Key << "window_s" << YAML::Value << YAML::Flow << YAML::BeginSeq << t(r.steady.window_start)
    << t(r.steady.window_end) << YAML::EndSeq;
  e << YAML::Key << "travel_m" << YAML::Value << t(r.steady.travel);
  for (const StatsField& f : kStats) {
    const WindowStats& s = r.steady.*f.member;
    e << YAML::Key << f.key << YAML::Value << YAML::Flow << YAML::BeginSeq << t(s.mean) << t(s.std) << s.n
      << YAML::EndSeq;
  }
  e << YAML::EndMap;
  e << YAML::Key << "simulated_seconds" << YAML::Value << t(r.simulated_seconds);
  e << YAML::Key << "wall_seconds" << YAML::Value << t(r.wall_seconds);
  e << YAML::Key << "wall_shares" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "ground_dem"
    << YAML::Value << t(r.share_dem) << YAML::Key << "bullet" << YAML::Value << t(r.share_bullet) << YAML::Key
    << "exchange" << YAML::Value << t(r.share_exchange) << YAML::EndMap;
  e << YAML::Key << "sample_columns" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (const char* col : kSampleColumns) e << col;
  e << YAML::EndSeq;
  e << YAML::Key << "samples" << YAML::Value << YAML::BeginSeq;
  for (const RigSample& a : r.samples) {
    e << YAML::Flow << YAML::BeginSeq << t(a.time) << a.phase << t(a.x) << t(a.z) << t(a.sinkage) << t(a.omega)
      << t(a.carriage_speed) << t(a.slip) << t(a.drawbar_pull) << t(a.ground_fx) << t(a.normal_load)
      << t(a.driving_torque) << t(a.ground_torque) << t(a.contacts) << a.patch.grains << t(a.patch.length)
      << t(a.patch.width) << t(a.patch.entry_angle) << t(a.patch.exit_angle) << YAML::EndSeq;
  }
  e << YAML::EndSeq;
  e << YAML::Key << "sample_count" << YAML::Value << r.samples.size();  // last: a cut file lacks it
  e << YAML::EndMap;
  return e.c_str();
}

void write_single_wheel_result_yaml(const SingleWheelRunResult& r, const std::string& path) {
  write_file_atomically(path, single_wheel_result_yaml(r), "single-wheel result");
}

SingleWheelRunResult read_single_wheel_result_yaml(const std::string& path) {
  SingleWheelRunResult r;
  auto fail = [&](const std::string& why) -> void {
    throw std::runtime_error(path + ": not a complete single-wheel result: " + why);
  };
  try {
    const YAML::Node n = YAML::LoadFile(path);
    if (!n.IsMap()) fail("not a map");
    if (!n["result"] || n["result"].as<std::string>() != "single_wheel") fail("no 'result: single_wheel'");
    for (const char* k : {"ok", "set_slip", "steady", "samples", "sample_count", "wall_seconds"})
      if (!n[k]) fail(std::string("no '") + k + "'");
    auto d = [&](const char* k, double& v) {
      if (n[k]) v = n[k].as<double>();
    };
    r.ok = n["ok"].as<bool>();
    if (n["error"]) r.error = n["error"].as<std::string>();
    if (n["bed"]) r.bed = n["bed"].as<std::string>();
    if (n["tag"]) r.tag = n["tag"].as<std::string>();
    if (n["grains"]) r.grains = n["grains"].as<std::size_t>();
    d("gravity_m_s2", r.gravity);
    d("set_slip", r.set_slip);
    d("normal_load_set_n", r.normal_load_set);
    d("wheel_radius_m", r.wheel_radius);
    d("wheel_width_m", r.wheel_width);
    if (n["grouser_count"]) r.grouser_count = n["grouser_count"].as<int>();
    d("grouser_height_m", r.grouser_height);
    d("angular_velocity_rad_s", r.angular_velocity);
    d("coupling_period_s", r.coupling_period);
    d("dem_dt_s", r.dem_dt);
    d("simulated_seconds", r.simulated_seconds);
    d("wall_seconds", r.wall_seconds);
    if (const YAML::Node w = n["wall_shares"]) {
      r.share_dem = w["ground_dem"].as<double>();
      r.share_bullet = w["bullet"].as<double>();
      r.share_exchange = w["exchange"].as<double>();
    }
    const YAML::Node st = n["steady"];
    r.steady.ok = st["ok"].as<bool>();
    if (st["failure"]) r.steady.failure = st["failure"].as<std::string>();
    if (const YAML::Node w = st["window_s"]) {
      if (!w.IsSequence() || w.size() != 2) fail("steady.window_s is not [start, end]");
      r.steady.window_start = w[0].as<double>();
      r.steady.window_end = w[1].as<double>();
    }
    if (st["travel_m"]) r.steady.travel = st["travel_m"].as<double>();
    for (const StatsField& f : kStats) {
      const YAML::Node s = st[f.key];
      if (!s || !s.IsSequence() || s.size() != 3) fail(std::string("steady.") + f.key + " is not [mean, std, n]");
      WindowStats& w = r.steady.*f.member;
      w.mean = s[0].as<double>();
      w.std = s[1].as<double>();
      w.n = s[2].as<std::size_t>();
    }
    const YAML::Node rows = n["samples"];
    if (!rows.IsSequence()) fail("samples is not a list");
    for (const YAML::Node& row : rows) {
      if (!row.IsSequence() || row.size() != kSampleColumnCount)
        fail("a sample row does not have " + std::to_string(kSampleColumnCount) + " columns");
      RigSample a;
      std::size_t k = 0;
      auto x = [&]() { return row[k++].as<double>(); };
      a.time = x();
      a.phase = row[k++].as<std::string>();
      a.x = x();
      a.z = x();
      a.sinkage = x();
      a.omega = x();
      a.carriage_speed = x();
      a.slip = x();
      a.drawbar_pull = x();
      a.ground_fx = x();
      a.normal_load = x();
      a.driving_torque = x();
      a.ground_torque = x();
      a.contacts = x();
      a.patch.grains = row[k++].as<std::size_t>();
      a.patch.length = x();
      a.patch.width = x();
      a.patch.entry_angle = x();
      a.patch.exit_angle = x();
      r.samples.push_back(std::move(a));
    }
    if (n["sample_count"].as<std::size_t>() != r.samples.size())
      fail("sample_count " + n["sample_count"].as<std::string>() + " but " + std::to_string(r.samples.size()) +
           " samples");
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(path + ": malformed single-wheel result: " + e.what());
  }
  return r;
}

// ---------------------------------------------------------------- progress lines

std::string format_single_wheel_progress_line(const SingleWheelProgress& p) {
  std::ostringstream s;
  s.precision(9);
  s << "PROGRESS phase=" << p.phase << " t=" << p.time << " sinkage=" << p.sinkage << " dp=" << p.drawbar_pull
    << " load=" << p.normal_load << " torque=" << p.driving_torque << " contacts=" << p.contacts
    << " fraction=" << p.fraction_done;
  return s.str();
}

bool parse_single_wheel_progress_line(const std::string& line, SingleWheelProgress& out) {
  SingleWheelProgress p;
  if (!read_progress_line(line, p.phase,
                          {{"t", &p.time}, {"sinkage", &p.sinkage}, {"dp", &p.drawbar_pull}, {"load", &p.normal_load},
                           {"torque", &p.driving_torque}, {"contacts", &p.contacts}, {"fraction", &p.fraction_done}}))
    return false;
  out = p;
  return true;
}

}  // namespace regolith
