#include "io/recordings.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <utility>

namespace regolith {
namespace fs = std::filesystem;

// ------------------------------------------------------------------------------------------ tables

const char* to_string(RecordingTest t) {
  switch (t) {
    case RecordingTest::AngleOfRepose: return "angle_of_repose";
    case RecordingTest::Triaxial: return "triaxial";
    case RecordingTest::SingleWheel: return "single_wheel";
    case RecordingTest::PlateSinkage: return "plate_sinkage";
    case RecordingTest::DirectShear: return "direct_shear";
  }
  return "unknown";
}

bool parse_recording_test(const std::string& name, RecordingTest& out) {
  for (RecordingTest t : {RecordingTest::AngleOfRepose, RecordingTest::Triaxial, RecordingTest::SingleWheel,
                          RecordingTest::PlateSinkage, RecordingTest::DirectShear}) {
    if (name == to_string(t)) {
      out = t;
      return true;
    }
  }
  return false;
}

namespace {

using Names = std::vector<std::string>;

std::size_t idx(RecordingTest t) { return static_cast<std::size_t>(t); }

const std::vector<Names>& required_table() {
  static const std::vector<Names> t{
      {"gravity_m_s2"},
      {"confining_stress_pa", "gravity_m_s2"},
      {"gravity_m_s2", "normal_load_n", "slip", "wheel_radius_m", "wheel_width_m"},
      {"gravity_m_s2", "plate_shape", "plate_width_m"},
      {"normal_stress_pa", "gravity_m_s2"},
  };
  return t;
}

const std::vector<Names>& known_conditions_table() {
  static const std::vector<Names> t{
      {"gravity_m_s2", "method", "particle_diameter_m", "funnel_outlet_diameter_m", "funnel_height_m",
       "cylinder_diameter_m", "lift_speed_m_s", "plate_diameter_m", "plate", "mass_kg"},
      {"confining_stress_pa", "gravity_m_s2", "sample_height_m", "sample_diameter_m", "porosity",
       "axial_strain_rate_1_s", "particle_diameter_m", "sample_shape", "lateral_boundary"},
      {"gravity_m_s2", "normal_load_n", "slip", "wheel_radius_m", "wheel_width_m", "grouser_count",
       "grouser_height_m", "angular_velocity_rad_s"},
      {"gravity_m_s2", "plate_shape", "plate_width_m", "plate_length_m", "penetration_rate_m_s",
       "bulk_density_kg_m3", "relative_density", "soil", "start_depth_m", "bin_width_m", "bin_length_m",
       "bed_depth_m"},
      {"normal_stress_pa", "gravity_m_s2", "box_diameter_m", "box_side_m", "sample_height_m", "bulk_density_kg_m3",
       "relative_density", "shear_rate_m_s", "soil"},
  };
  return t;
}

const std::vector<Names>& text_conditions_table() {
  static const std::vector<Names> t{
      {"method", "plate"}, {"sample_shape", "lateral_boundary"}, {}, {"plate_shape", "soil"}, {"soil"}};
  return t;
}

const std::vector<Names>& measured_table() {
  static const std::vector<Names> t{
      {"angle_of_repose_deg"},
      {"peak_deviatoric_stress_pa", "axial_strain_at_peak", "residual_deviatoric_stress_pa"},
      {"sinkage_m", "drawbar_pull_n", "driving_torque_nm"},
      {"peak_load_n", "sinkage_at_peak_m"},  // and pressure_at_sinkage_<s>_m_pa (known_observable)
      {"peak_shear_stress_pa", "residual_shear_stress_pa"},
  };
  return t;
}

const std::vector<Names>& series_table() {
  static const std::vector<Names> t{
      {"radius_m", "height_m"},
      {"axial_strain", "deviatoric_stress_pa", "volumetric_strain"},
      {"time_s", "sinkage_m", "slip", "drawbar_pull_n", "driving_torque_nm"},
      {"sinkage_m", "pressure_pa"},
      {"shear_displacement_m", "shear_stress_pa", "normal_displacement_m"},
  };
  return t;
}

// The values a text condition may take (another is kept, with a warning).
const std::vector<std::pair<std::string, Names>> kTextChoices{
    {"method", {"funnel", "cylinder_lift"}},
    {"plate_shape", {"circle", "square", "rectangle"}},
    {"sample_shape", {"cylinder", "cuboid"}},
    {"lateral_boundary", {"membrane", "rigid_platens"}},
};

bool contains(const Names& v, const std::string& s) { return std::find(v.begin(), v.end(), s) != v.end(); }

bool ends_with(const std::string& s, const std::string& suffix);

// A measured name the test knows: its table, or (plate_sinkage) pressure_at_sinkage_<s>_m_pa.
bool known_observable(std::size_t test, const std::string& name) {
  static const std::string kPrefix = "pressure_at_sinkage_", kSuffix = "_m_pa";
  if (test == static_cast<std::size_t>(RecordingTest::PlateSinkage) && name.size() > kPrefix.size() + kSuffix.size() &&
      name.compare(0, kPrefix.size(), kPrefix) == 0 && ends_with(name, kSuffix))
    return true;
  return contains(measured_table()[test], name);
}

std::string join(const Names& v, const std::string& separator = ",") {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? separator : "") + v[i];
  return s;
}

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

bool parse_double(const std::string& text, double& v) {
  const std::string s = trim(text);
  if (s.empty()) return false;
  errno = 0;
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() && errno != ERANGE && std::isfinite(v);
}

std::string num(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

// "" when the sign/range of a named quantity is fine, else what is wrong with it.
std::string range_problem(const std::string& name, double v) {
  if (name == "porosity" && (v < 0.0 || v > 1.0)) return "porosity " + num(v) + " is outside [0, 1]";
  if (v >= 0.0) return "";
  if (ends_with(name, "_std")) return "negative standard deviation " + num(v);
  if (ends_with(name, "_pa")) return "negative stress " + num(v) + " Pa (compression is positive)";
  if (name.find("diameter") != std::string::npos) return "negative diameter " + num(v) + " m";
  if (name.find("radius") != std::string::npos) return "negative radius " + num(v) + " m";
  if (name.find("width") != std::string::npos || ends_with(name, "_height_m")) return "negative length " + num(v) + " m";
  if (name == "mass_kg") return "negative mass " + num(v) + " kg";
  if (name == "gravity_m_s2") return "negative gravity " + num(v) + " m/s^2 (give its magnitude)";
  if (name == "normal_load_n") return "negative normal load " + num(v) + " N";
  if (name == "grouser_count") return "negative grouser count " + num(v);
  return "";
}

// ------------------------------------------------------------------------------------------ YAML helpers

struct Ctx {
  std::string file;
  std::vector<std::string>* warnings;
};

int line_of(const YAML::Node& n, int fallback = 0) {
  if (!n.IsDefined()) return fallback;
  const YAML::Mark m = n.Mark();
  return m.line >= 0 ? m.line + 1 : fallback;
}

[[noreturn]] void fail(const Ctx& c, int line, const std::string& key, const std::string& detail) {
  throw RecordingError(c.file, line, key, detail);
}

void warn(const Ctx& c, int line, const std::string& what) {
  c.warnings->push_back(c.file + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " + what);
}

struct Entry {
  std::string key;
  int line = 0;  // of the key
  YAML::Node value;
};

// The entries of a YAML map, in order; a non-map, a non-scalar key or a duplicate key is an error.
// `prefix` qualifies the keys in errors ("conditions." gives "conditions.slip").
std::vector<Entry> entries(const Ctx& c, const YAML::Node& map, const std::string& what, int fallback_line,
                           const std::string& prefix = "") {
  std::vector<Entry> out;
  if (map.IsNull()) return out;
  if (!map.IsMap()) fail(c, line_of(map, fallback_line), what, "'" + what + "' must be a map of key: value");
  std::map<std::string, int> seen;
  for (auto it = map.begin(); it != map.end(); ++it) {
    Entry e;
    e.line = line_of(it->first, line_of(map, fallback_line));
    if (!it->first.IsScalar()) fail(c, e.line, what, "a key in '" + what + "' is not a plain name");
    e.key = it->first.Scalar();
    e.value = it->second;
    const auto dup = seen.find(e.key);
    if (dup != seen.end())
      fail(c, e.line, prefix + e.key, "duplicate key (first at line " + std::to_string(dup->second) + ")");
    seen[e.key] = e.line;
    out.push_back(e);
  }
  return out;
}

const Entry* find(const std::vector<Entry>& es, const std::string& key) {
  for (const auto& e : es)
    if (e.key == key) return &e;
  return nullptr;
}

int value_line(const Entry& e) { return line_of(e.value, e.line); }

std::string scalar_string(const Ctx& c, const Entry& e, const std::string& key_path) {
  if (!e.value.IsScalar() || trim(e.value.Scalar()).empty())
    fail(c, value_line(e), key_path, "must be a non-empty text value");
  return trim(e.value.Scalar());
}

double number(const Ctx& c, const Entry& e, const std::string& key_path) {
  double v = 0.0;
  if (!e.value.IsScalar() || !parse_double(e.value.Scalar(), v)) {
    const std::string shown = e.value.IsScalar() ? "'" + e.value.Scalar() + "'" : "a non-scalar value";
    fail(c, value_line(e), key_path, "non-numeric value " + shown + " (SI number expected)");
  }
  const std::string p = range_problem(e.key, v);
  if (!p.empty()) fail(c, value_line(e), key_path, p);
  return v;
}

std::string dump(const YAML::Node& n) {
  YAML::Emitter em;
  em << YAML::Flow << n;
  return em.c_str();
}

// ------------------------------------------------------------------------------------------ recordings

Recording parse_recording(const Ctx& c, const YAML::Node& item, std::size_t index, const fs::path& folder) {
  Recording r;
  r.line = line_of(item);
  const std::string where = "recordings[" + std::to_string(index) + "]";
  if (!item.IsMap()) fail(c, r.line, where, "each recording must be a map (id, test, conditions, measured, ...)");
  const std::vector<Entry> es = entries(c, item, where, r.line);

  const Entry* id = find(es, "id");
  if (!id) fail(c, r.line, "id", "missing required key 'id' in " + where);
  r.id = scalar_string(c, *id, "id");
  const std::string rec = "recording '" + r.id + "'";

  const Entry* test = find(es, "test");
  if (!test) fail(c, r.line, "test", "missing required key 'test' in " + rec);
  r.test_name = scalar_string(c, *test, "test");
  if (!parse_recording_test(r.test_name, r.test))
    fail(c, value_line(*test), "test",
         "unknown test type '" + r.test_name + "' in " + rec +
             " (angle_of_repose | triaxial | single_wheel | plate_sinkage | direct_shear)");
  const std::size_t t = idx(r.test);

  // conditions
  const Entry* cond = find(es, "conditions");
  if (!cond) fail(c, r.line, "conditions", "missing required key 'conditions' in " + rec);
  const int cond_line = value_line(*cond);
  for (const Entry& e : entries(c, cond->value, "conditions", cond_line, "conditions.")) {
    const std::string key = "conditions." + e.key;
    const bool known = contains(known_conditions_table()[t], e.key);
    if (contains(text_conditions_table()[t], e.key)) {
      const std::string v = scalar_string(c, e, key);
      for (const auto& [name, allowed] : kTextChoices)
        if (e.key == name && !contains(allowed, v))
          warn(c, value_line(e), rec + ": " + name + " '" + v + "' is not one of " + join(allowed, ", ") + " (kept)");
      r.text_conditions[e.key] = v;
      continue;
    }
    double v = 0.0;
    if (known || (e.value.IsScalar() && parse_double(e.value.Scalar(), v))) {
      r.conditions[e.key] = number(c, e, key);
      if (!known) warn(c, e.line, rec + ": unknown condition '" + e.key + "' for a " + r.test_name + " test (kept)");
    } else if (e.value.IsScalar()) {
      r.text_conditions[e.key] = trim(e.value.Scalar());
      warn(c, e.line, rec + ": unknown text condition '" + e.key + "' (kept)");
    } else {
      r.extra[key] = dump(e.value);
      warn(c, e.line, rec + ": unknown structured condition '" + e.key + "' (kept in extra)");
    }
  }
  for (const std::string& req : required_table()[t])
    if (!r.conditions.count(req) && !r.text_conditions.count(req))
      fail(c, cond_line, "conditions." + req,
           "missing required condition '" + req + "' for a " + r.test_name + " test in " + rec);

  // measured
  const Entry* meas = find(es, "measured");
  if (meas) {
    for (const Entry& e : entries(c, meas->value, "measured", value_line(*meas), "measured.")) {
      const std::string key = "measured." + e.key;
      const double v = number(c, e, key);
      if (ends_with(e.key, "_std") && e.key.size() > 4) {
        r.uncertainty[e.key.substr(0, e.key.size() - 4)] = v;
        continue;
      }
      r.measured[e.key] = v;
      if (!known_observable(t, e.key))
        warn(c, e.line, rec + ": unknown observable '" + e.key + "' for a " + r.test_name + " test (kept)");
    }
    for (const auto& u : r.uncertainty)
      if (!r.measured.count(u.first))
        warn(c, value_line(*meas),
             rec + ": '" + u.first + "_std' has no measured '" + u.first + "' beside it (kept as uncertainty)");
  }

  // series
  if (const Entry* ser = find(es, "series")) {
    r.series_file = scalar_string(c, *ser, "series");
    const fs::path p = folder / r.series_file;
    if (!fs::is_regular_file(p))
      fail(c, value_line(*ser), "series", "series file '" + r.series_file + "' of " + rec + " not found at " + p.string());
    try {
      r.series = load_series_csv(p.string(), series_table()[t], series_allows_empty_cells(r.test));
    } catch (const RecordingError& e) {  // say which manifest entry pointed at the CSV
      throw RecordingError(e.file(), e.line(), e.key(),
                           e.detail() + " (series of " + rec + ", " + c.file + ":" + std::to_string(value_line(*ser)) +
                               ")");
    }
  }

  // bag and topics
  if (const Entry* bag = find(es, "bag")) {
    r.bag = scalar_string(c, *bag, "bag");
    r.bag_path = (folder / r.bag).string();
    if (!fs::exists(r.bag_path)) warn(c, value_line(*bag), rec + ": bag '" + r.bag + "' not found at " + r.bag_path);
  }
  if (const Entry* top = find(es, "topics")) {
    for (const Entry& e : entries(c, top->value, "topics", value_line(*top), "topics.")) {
      r.topics[e.key] = scalar_string(c, e, "topics." + e.key);
      if (!known_observable(t, e.key) && !contains(series_table()[t], e.key))
        warn(c, e.line, rec + ": topic for unknown observable '" + e.key + "' (kept)");
    }
    if (r.bag.empty()) warn(c, value_line(*top), rec + ": topics given without a bag");
  }

  if (r.measured.empty() && r.series_file.empty() && r.bag.empty()) {
    if (meas) fail(c, value_line(*meas), "measured", "'measured' of " + rec + " holds no value (and no series or bag)");
    fail(c, r.line, "measured", "missing required key 'measured' in " + rec + " (or a 'series' or 'bag')");
  }

  static const Names kKnown{"id", "test", "conditions", "measured", "series", "bag", "topics"};
  for (const Entry& e : es) {
    if (contains(kKnown, e.key)) continue;
    r.extra[e.key] = dump(e.value);
    warn(c, e.line, rec + ": unknown key '" + e.key + "' (kept)");
  }
  return r;
}

}  // namespace

const std::vector<std::string>& required_conditions(RecordingTest t) { return required_table()[idx(t)]; }
const std::vector<std::string>& known_conditions(RecordingTest t) { return known_conditions_table()[idx(t)]; }
const std::vector<std::string>& text_conditions(RecordingTest t) { return text_conditions_table()[idx(t)]; }
const std::vector<std::string>& known_measured(RecordingTest t) { return measured_table()[idx(t)]; }
const std::vector<std::string>& series_columns(RecordingTest t) { return series_table()[idx(t)]; }

// ------------------------------------------------------------------------------------------ errors, structs

namespace {
std::string error_text(const std::string& file, int line, const std::string& key, const std::string& detail) {
  std::string s = file;
  if (line > 0) s += ":" + std::to_string(line);
  s += ": ";
  if (!key.empty()) s += "key '" + key + "': ";
  return s + detail;
}
}  // namespace

RecordingError::RecordingError(std::string file, int line, std::string key, std::string detail)
    : std::runtime_error(error_text(file, line, key, detail)),
      file_(std::move(file)),
      line_(line),
      key_(std::move(key)),
      detail_(std::move(detail)) {}

bool RecordingSeries::has_column(const std::string& name) const { return contains(columns, name); }

const std::vector<double>& RecordingSeries::column(const std::string& name) const {
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == name) return data[i];
  throw std::out_of_range("series '" + path + "' has no column '" + name + "'");
}

namespace {
double lookup(const std::map<std::string, double>& m, const std::string& k, const std::string& id, const char* what) {
  const auto it = m.find(k);
  if (it == m.end()) throw std::out_of_range("recording '" + id + "' has no " + what + " '" + k + "'");
  return it->second;
}
}  // namespace

double Recording::condition(const std::string& k) const { return lookup(conditions, k, id, "condition"); }
double Recording::measured_value(const std::string& k) const { return lookup(measured, k, id, "measured value"); }
double Recording::uncertainty_of(const std::string& k) const { return lookup(uncertainty, k, id, "uncertainty"); }

const Recording* RecordingSet::find(const std::string& id) const {
  for (const auto& r : recordings)
    if (r.id == id) return &r;
  return nullptr;
}

std::vector<const Recording*> RecordingSet::of_test(RecordingTest t) const {
  std::vector<const Recording*> out;
  for (const auto& r : recordings)
    if (r.test == t) out.push_back(&r);
  return out;
}

// ------------------------------------------------------------------------------------------ CSV

bool series_allows_empty_cells(RecordingTest t) { return t == RecordingTest::DirectShear; }

RecordingSeries load_series_csv(const std::string& path, const std::vector<std::string>& expected) {
  return load_series_csv(path, expected, false);
}

RecordingSeries load_series_csv(const std::string& path, const std::vector<std::string>& expected,
                                bool allow_empty_cells) {
  std::ifstream in(path);
  if (!in) throw RecordingError(path, 0, "series", "cannot open series CSV");
  const auto split = [](const std::string& line) {
    std::vector<std::string> cells;
    std::string cell;
    std::istringstream ss(line);
    while (std::getline(ss, cell, ',')) cells.push_back(trim(cell));
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    return cells;
  };
  RecordingSeries s;
  s.path = path;
  std::string line;
  int n = 0, header_line = 0;
  while (std::getline(in, line)) {
    ++n;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (trim(line).empty()) continue;
    const std::vector<std::string> cells = split(line);
    if (header_line == 0) {
      header_line = n;
      s.columns = cells;
      std::set<std::string> seen;
      Names unexpected, missing;
      for (const auto& col : cells) {
        if (!seen.insert(col).second) throw RecordingError(path, n, col, "duplicate column '" + col + "'");
        if (!contains(expected, col)) unexpected.push_back(col.empty() ? "(empty)" : col);
      }
      for (const auto& col : expected)
        if (!seen.count(col)) missing.push_back(col);
      if (!unexpected.empty() || !missing.empty()) {
        std::string d = "columns '" + join(cells) + "' do not match the expected header '" + join(expected) + "'";
        if (!missing.empty()) d += "; missing " + join(missing);
        if (!unexpected.empty()) d += "; unexpected " + join(unexpected);
        throw RecordingError(path, n, unexpected.empty() ? missing.front() : unexpected.front(), d);
      }
      s.data.assign(cells.size(), {});
      continue;
    }
    if (cells.size() != s.columns.size())
      throw RecordingError(path, n, "",
                           "row has " + std::to_string(cells.size()) + " cells but the header has " +
                               std::to_string(s.columns.size()));
    for (std::size_t i = 0; i < cells.size(); ++i) {
      double v = 0.0;
      if (allow_empty_cells && cells[i].empty()) {
        s.data[i].push_back(std::numeric_limits<double>::quiet_NaN());
        continue;
      }
      if (!parse_double(cells[i], v))
        throw RecordingError(path, n, s.columns[i], "non-numeric cell '" + cells[i] + "'");
      s.data[i].push_back(v);
    }
  }
  if (header_line == 0) throw RecordingError(path, 0, "", "empty series CSV (no header '" + join(expected) + "')");
  if (s.rows() == 0) throw RecordingError(path, header_line, "", "series CSV has a header but no data rows");
  return s;
}

// ------------------------------------------------------------------------------------------ manifest

RecordingSet load_recording_set(const std::string& folder_or_manifest) {
  fs::path manifest(folder_or_manifest);
  const std::string ext = manifest.extension().string();
  if (fs::is_directory(manifest) || (!fs::exists(manifest) && ext != ".yaml" && ext != ".yml"))
    manifest /= "manifest.yaml";
  RecordingSet set;
  set.manifest_path = manifest.string();
  set.folder = manifest.parent_path().string();
  const fs::path folder = manifest.parent_path();
  Ctx c{set.manifest_path, &set.warnings};
  if (!fs::is_regular_file(manifest)) fail(c, 0, "", "recording-set manifest not found");

  YAML::Node root;
  try {
    root = YAML::LoadFile(set.manifest_path);
  } catch (const YAML::ParserException& e) {
    fail(c, e.mark.line >= 0 ? e.mark.line + 1 : 0, "", "YAML syntax error: " + e.msg);
  } catch (const YAML::BadFile&) {
    fail(c, 0, "", "cannot open manifest");
  }
  if (!root.IsMap()) fail(c, line_of(root, 1), "", "the manifest must be a map with material, source, recordings");

  try {
    const std::vector<Entry> es = entries(c, root, "(top level)", 1);
    const Entry* mat = find(es, "material");
    if (!mat) fail(c, 1, "material", "missing required key 'material'");
    set.material = scalar_string(c, *mat, "material");
    if (const Entry* src = find(es, "source"))
      set.source = scalar_string(c, *src, "source");
    else
      warn(c, 0, "no 'source' given (where the data come from)");

    const Entry* recs = find(es, "recordings");
    if (!recs) fail(c, 1, "recordings", "missing required key 'recordings'");
    if (!recs->value.IsSequence() || recs->value.size() == 0)
      fail(c, value_line(*recs), "recordings", "'recordings' must be a non-empty list");
    std::map<std::string, int> ids;
    for (std::size_t i = 0; i < recs->value.size(); ++i) {
      Recording r = parse_recording(c, recs->value[i], i, folder);
      const auto dup = ids.find(r.id);
      if (dup != ids.end())
        fail(c, r.line, "id", "duplicate id '" + r.id + "' (first at line " + std::to_string(dup->second) + ")");
      ids[r.id] = r.line;
      set.recordings.push_back(std::move(r));
    }

    static const Names kKnown{"material", "source", "recordings"};
    for (const Entry& e : es) {
      if (contains(kKnown, e.key)) continue;
      set.extra[e.key] = dump(e.value);
      warn(c, e.line, "unknown top-level key '" + e.key + "' (kept)");
    }
  } catch (const YAML::Exception& e) {
    // Anything yaml-cpp itself rejects while walking the tree: report with its position.
    fail(c, e.mark.line >= 0 ? e.mark.line + 1 : 0, "", std::string("YAML error: ") + e.msg);
  }
  return set;
}

}  // namespace regolith
