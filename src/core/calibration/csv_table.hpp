#pragma once
// Numeric tables of runs (one header line of column names, then one run per line), e.g. the
// seed 001 Table 7 transcription in test/data/calibration/. Calibration campaigns exchange run
// plans and results in this form, so the reader lives with the calibration code.
#include <Eigen/Core>
#include <string>
#include <vector>

namespace regolith::calibration {

struct CsvTable {
  std::vector<std::string> columns;
  Eigen::MatrixXd values;  // rows = data lines, columns = header columns

  std::size_t column_index(const std::string& name) const;  // throws std::invalid_argument
  Eigen::VectorXd column(const std::string& name) const;
  Eigen::MatrixXd columns_of(const std::vector<std::string>& names) const;
};

// Comma-separated; blank lines and lines starting with '#' are skipped; surrounding spaces are
// trimmed. Throws std::runtime_error if the file cannot be opened and std::invalid_argument for
// a malformed line (naming the line number and column).
CsvTable read_csv_table(const std::string& path);
CsvTable parse_csv_table(const std::string& text, const std::string& source = "<string>");

}  // namespace regolith::calibration
