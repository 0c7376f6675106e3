#pragma once
//! @file
//! Whole-or-nothing file output and CSV input.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace terraforce::io {

/// Writes `content` to a temporary file beside `path`, then renames it over `path`: readers
/// never see a half-written file. Creates parent directories. Throws std::runtime_error.
void write_file_atomic(const std::filesystem::path& path, std::string_view content);

/// A numeric CSV table with a header line.
struct CsvTable {
  std::filesystem::path path;
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;  //!< rows[i][j]: row i, column j
  std::vector<int> lines;                 //!< file line of each row (1-based)

  /// Index of column `name`, or -1.
  [[nodiscard]] int column(std::string_view name) const;
  /// Index of a required column; throws ConfigError "FILE: missing column 'name'".
  [[nodiscard]] int require_column(std::string_view name) const;
};

/// Reads a CSV with a header and numeric cells. Errors name the file and line:
/// ragged rows, non-numeric or non-finite cells, an empty table. Throws ConfigError.
CsvTable read_csv(const std::filesystem::path& path);

/// Checks that column `col` increases strictly (times); throws naming file and line.
void require_increasing(const CsvTable& table, int col);

}  // namespace terraforce::io
