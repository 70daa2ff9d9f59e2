// Recording sets: measured data of one material under several conditions
// (data/recordings/FORMAT.md). A set is a folder with a manifest.yaml and optional CSV series and
// rosbags beside it. ROS-free: bags and topics are kept as strings, not opened.
#pragma once

#include <cstddef>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace regolith {

enum class RecordingTest { AngleOfRepose, Triaxial, SingleWheel, PlateSinkage, DirectShear };

/// "angle_of_repose", "triaxial", "single_wheel", "plate_sinkage", "direct_shear".
const char* to_string(RecordingTest t);
/// Parses the manifest spelling; false for an unknown test type.
bool parse_recording_test(const std::string& name, RecordingTest& out);

/// Per test (FORMAT.md table): conditions that must be present, all known conditions (numeric and
/// text), the known text-valued conditions, the known measured scalars, the series CSV columns.
const std::vector<std::string>& required_conditions(RecordingTest t);
const std::vector<std::string>& known_conditions(RecordingTest t);
const std::vector<std::string>& text_conditions(RecordingTest t);
const std::vector<std::string>& known_measured(RecordingTest t);
const std::vector<std::string>& series_columns(RecordingTest t);

/// Any problem with a recording set. what() reads "FILE:LINE: key 'KEY': DETAIL" (LINE and KEY are
/// left out when unknown).
class RecordingError : public std::runtime_error {
 public:
  RecordingError(std::string file, int line, std::string key, std::string detail);
  const std::string& file() const { return file_; }
  int line() const { return line_; }  ///< 1-based; 0 when not known
  const std::string& key() const { return key_; }
  const std::string& detail() const { return detail_; }

 private:
  std::string file_;
  int line_;
  std::string key_;
  std::string detail_;
};

/// A CSV series: named numeric columns of equal length.
struct RecordingSeries {
  std::string path;                       ///< the file read
  std::vector<std::string> columns;       ///< in file order
  std::vector<std::vector<double>> data;  ///< data[c][row], same order as `columns`
  std::size_t rows() const { return data.empty() ? 0 : data.front().size(); }
  bool has_column(const std::string& name) const;
  /// Throws std::out_of_range naming the column when absent.
  const std::vector<double>& column(const std::string& name) const;
};

struct Recording {
  std::string id;
  RecordingTest test = RecordingTest::AngleOfRepose;
  std::string test_name;                             ///< as written
  std::map<std::string, double> conditions;          ///< numeric conditions (SI)
  std::map<std::string, std::string> text_conditions;  ///< string-valued ones, e.g. method: funnel
  std::map<std::string, double> measured;            ///< measured scalars, without the *_std entries
  std::map<std::string, double> uncertainty;         ///< one-sigma of measured[name], from name_std
  std::string series_file;                           ///< as written in the manifest ("" = none)
  std::optional<RecordingSeries> series;             ///< loaded and checked
  std::string bag;                                   ///< as written ("" = none)
  std::string bag_path;                              ///< resolved against the set's folder
  std::map<std::string, std::string> topics;         ///< observable -> topic
  std::map<std::string, std::string> extra;          ///< unknown keys -> their YAML text (kept)
  int line = 0;                                      ///< manifest line where the recording starts

  bool has_condition(const std::string& k) const { return conditions.count(k) != 0; }
  bool has_measured(const std::string& k) const { return measured.count(k) != 0; }
  bool has_uncertainty(const std::string& k) const { return uncertainty.count(k) != 0; }
  /// Throw std::out_of_range naming the recording and the key when absent.
  double condition(const std::string& k) const;
  double measured_value(const std::string& k) const;
  double uncertainty_of(const std::string& k) const;
};

struct RecordingSet {
  std::string folder;         ///< folder of the manifest
  std::string manifest_path;  ///< the manifest read
  std::string material;
  std::string source;
  std::vector<Recording> recordings;  ///< manifest order
  std::map<std::string, std::string> extra;  ///< unknown top-level keys -> their YAML text (kept)
  /// Unknown keys, values outside a known list, missing optional parts: "FILE:LINE: ..." each.
  std::vector<std::string> warnings;

  const Recording* find(const std::string& id) const;  ///< nullptr when absent
  std::vector<const Recording*> of_test(RecordingTest t) const;
};

/// Load a set from its folder (reads FOLDER/manifest.yaml) or from a manifest file. Series CSVs and
/// bags are resolved against the manifest's folder; series are loaded and checked. Throws
/// RecordingError naming file, line and key for: unreadable file or YAML syntax error, missing
/// required key (material, recordings, id, test, conditions, the test's required conditions, and one
/// of measured / series / bag), non-numeric value, negative stress (*_pa), diameter, radius, length,
/// mass, gravity or standard deviation, porosity outside [0, 1], unknown test type, duplicate id or
/// duplicate key, a series CSV that is missing, has columns other than the test's, or has a
/// non-numeric cell or a short/long row (then the CSV file and its line).
RecordingSet load_recording_set(const std::string& folder_or_manifest);

/// Read a CSV series whose header must hold exactly `expected_columns` (in any order, no duplicates).
/// Blank lines are skipped; CRLF is accepted. Throws RecordingError(csv file, line, column, ...).
RecordingSeries load_series_csv(const std::string& path, const std::vector<std::string>& expected_columns);
/// The same; with allow_empty_cells an empty cell reads as NaN (FORMAT.md's direct_shear series
/// leave a cell empty where that quantity was not read at that displacement).
RecordingSeries load_series_csv(const std::string& path, const std::vector<std::string>& expected_columns,
                                bool allow_empty_cells);
/// Whether the test's series may hold empty cells (direct_shear).
bool series_allows_empty_cells(RecordingTest t);

}  // namespace regolith
