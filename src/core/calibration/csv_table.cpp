#include "calibration/csv_table.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace regolith::calibration {

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) cells.push_back(trim(cell));
  if (!line.empty() && line.back() == ',') cells.push_back("");
  return cells;
}

}  // namespace

std::size_t CsvTable::column_index(const std::string& name) const {
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == name) return i;
  throw std::invalid_argument("CsvTable: no column named '" + name + "'");
}

Eigen::VectorXd CsvTable::column(const std::string& name) const {
  return values.col(static_cast<Eigen::Index>(column_index(name)));
}

Eigen::MatrixXd CsvTable::columns_of(const std::vector<std::string>& names) const {
  Eigen::MatrixXd m(values.rows(), static_cast<Eigen::Index>(names.size()));
  for (std::size_t i = 0; i < names.size(); ++i) m.col(static_cast<Eigen::Index>(i)) = column(names[i]);
  return m;
}

CsvTable parse_csv_table(const std::string& text, const std::string& source) {
  CsvTable t;
  std::vector<std::vector<double>> rows;
  std::istringstream in(text);
  std::string line;
  int line_no = 0;
  bool have_header = false;
  while (std::getline(in, line)) {
    ++line_no;
    const std::string trimmed = trim(line);
    if (trimmed.empty() || trimmed[0] == '#') continue;
    const std::vector<std::string> cells = split(trimmed);
    if (!have_header) {
      for (std::size_t c = 0; c < cells.size(); ++c) {
        if (cells[c].empty())
          throw std::invalid_argument(source + ":" + std::to_string(line_no) + ": header column " +
                                      std::to_string(c + 1) + " is empty");
        for (std::size_t d = 0; d < c; ++d)
          if (cells[d] == cells[c])
            throw std::invalid_argument(source + ":" + std::to_string(line_no) + ": header column '" + cells[c] +
                                        "' repeats");
      }
      t.columns = cells;
      have_header = true;
      continue;
    }
    if (cells.size() != t.columns.size())
      throw std::invalid_argument(source + ":" + std::to_string(line_no) + ": " + std::to_string(cells.size()) +
                                  " cells, header has " + std::to_string(t.columns.size()));
    std::vector<double> row;
    for (std::size_t c = 0; c < cells.size(); ++c) {
      const char* begin = cells[c].c_str();
      char* end = nullptr;
      errno = 0;
      const double v = std::strtod(begin, &end);
      if (cells[c].empty() || end != begin + cells[c].size() || errno == ERANGE || !std::isfinite(v))
        throw std::invalid_argument(source + ":" + std::to_string(line_no) + ": column '" + t.columns[c] +
                                    "': '" + cells[c] + "' is not a finite number");
      row.push_back(v);
    }
    rows.push_back(std::move(row));
  }
  if (!have_header) throw std::invalid_argument(source + ": no header line");
  t.values.resize(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(t.columns.size()));
  for (std::size_t r = 0; r < rows.size(); ++r)
    for (std::size_t c = 0; c < rows[r].size(); ++c)
      t.values(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = rows[r][c];
  return t;
}

CsvTable read_csv_table(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw std::runtime_error("read_csv_table: cannot open '" + path + "'");
  std::ostringstream text;
  text << f.rdbuf();
  return parse_csv_table(text.str(), path);
}

}  // namespace regolith::calibration
