#pragma once
/// The CSV files of an episode record (metrics.csv, trajectory.csv, collisions.csv, ...): a
/// header and rows as wide as it, cells read by column name, numbers with errors that name the
/// file, row and column. One reader for everything that reads records back (report, view).
#include <filesystem>
#include <string>
#include <vector>

namespace foresight::io {

struct RecordCsv {
  std::string file;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::vector<int> line;  ///< each row's line number in the file (the header is line 1)

  /// The index of column `name`; throws std::invalid_argument naming the file if there is none.
  size_t column(const std::string& name) const;
  /// The cell as a number ("nan" is NaN); else std::invalid_argument naming file, row, column.
  double number(size_t row, size_t col) const;
};

/// Reads `path` (empty lines skipped); throws std::invalid_argument naming the file for an empty
/// file or a row whose width differs from the header's.
RecordCsv readRecordCsv(const std::filesystem::path& path);

}  // namespace foresight::io
