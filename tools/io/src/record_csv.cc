#include "foresight/io/record_csv.h"

#include <algorithm>
#include <charconv>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "foresight/common/atomic_file.h"

namespace foresight::io {
namespace {

std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) out.push_back(cell);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

}  // namespace

size_t RecordCsv::column(const std::string& name) const {
  const auto it = std::find(header.begin(), header.end(), name);
  if (it == header.end()) throw std::invalid_argument(file + ": no column '" + name + "'");
  return size_t(it - header.begin());
}

double RecordCsv::number(size_t row, size_t col) const {
  const std::string& cell = rows[row][col];
  if (cell == "nan") return std::numeric_limits<double>::quiet_NaN();
  double v = 0.0;
  const char* end = cell.data() + cell.size();
  const auto r = std::from_chars(cell.data(), end, v);
  if (cell.empty() || r.ec != std::errc() || r.ptr != end) {
    throw std::invalid_argument(file + ": row " + std::to_string(line[row]) + ", column " +
                                header[col] + ": '" + cell + "' is not a number");
  }
  return v;
}

RecordCsv readRecordCsv(const std::filesystem::path& path) {
  RecordCsv c;
  c.file = path.string();
  std::istringstream in(readInputFile(path));
  std::string text;
  if (!std::getline(in, text) || text.empty()) throw std::invalid_argument(c.file + ": empty");
  c.header = cells(text);
  for (int n = 2; std::getline(in, text); ++n) {
    if (text.empty()) continue;
    c.rows.push_back(cells(text));
    c.line.push_back(n);
    if (c.rows.back().size() != c.header.size()) {
      throw std::invalid_argument(c.file + ": row " + std::to_string(n) + " has " +
                                  std::to_string(c.rows.back().size()) + " fields, the header " +
                                  std::to_string(c.header.size()));
    }
  }
  return c;
}

}  // namespace foresight::io
