#include "terraforce/io/files.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "terraforce/core/error.hpp"

namespace terraforce::io {

namespace fs = std::filesystem;

void write_file_atomic(const fs::path& path, std::string_view content) {
  if (path.has_parent_path()) fs::create_directories(path.parent_path());
  const fs::path tmp = path.string() + fmt::format(".tmp{}", ::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(fmt::format("{}: cannot open for writing", tmp.string()));
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.flush();
    if (!out) {
      out.close();
      fs::remove(tmp);
      throw std::runtime_error(fmt::format("{}: write failed", path.string()));
    }
  }
  fs::rename(tmp, path);
}

namespace {
std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> cells;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    cells.push_back(trim(line.substr(start, comma - start)));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return cells;
}
}  // namespace

int CsvTable::column(std::string_view name) const {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return static_cast<int>(i);
  return -1;
}

int CsvTable::require_column(std::string_view name) const {
  const int c = column(name);
  if (c < 0) {
    std::string have;
    for (const auto& h : header) have += (have.empty() ? "" : ",") + h;
    throw ConfigError(
        fmt::format("{}:1: missing column '{}' (header is '{}')", path.string(), name, have));
  }
  return c;
}

CsvTable read_csv(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(fmt::format("{}: cannot open", path.string()));
  CsvTable t;
  t.path = path;
  std::string line;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    const std::string_view l = trim(line);
    if (l.empty() || l.front() == '#') continue;
    if (t.header.empty()) {
      for (auto c : split(l)) {
        if (c.empty())
          throw ConfigError(fmt::format("{}:{}: empty column name", path.string(), lineno));
        for (const auto& h : t.header)
          if (h == c)
            throw ConfigError(fmt::format("{}:{}: duplicate column '{}'", path.string(), lineno, c));
        t.header.emplace_back(c);
      }
      continue;
    }
    const auto cells = split(l);
    if (cells.size() != t.header.size())
      throw ConfigError(fmt::format("{}:{}: {} cells, header has {} columns", path.string(), lineno,
                                    cells.size(), t.header.size()));
    std::vector<double> row(cells.size());
    for (std::size_t j = 0; j < cells.size(); ++j) {
      const std::string_view c = cells[j];
      const char* first = c.data();
      const char* last = c.data() + c.size();
      if (!c.empty() && *first == '+') ++first;
      auto [ptr, ec] = std::from_chars(first, last, row[j]);
      if (c.empty() || ec != std::errc{} || ptr != last)
        throw ConfigError(fmt::format("{}:{}: column '{}': '{}' is not a number", path.string(),
                                      lineno, t.header[j], c));
      if (!std::isfinite(row[j]))
        throw ConfigError(fmt::format("{}:{}: column '{}': '{}' is not finite", path.string(),
                                      lineno, t.header[j], c));
    }
    t.rows.push_back(std::move(row));
    t.lines.push_back(lineno);
  }
  if (t.header.empty())
    throw ConfigError(fmt::format("{}: empty file, expected a header", path.string()));
  if (t.rows.empty()) throw ConfigError(fmt::format("{}: no data rows", path.string()));
  return t;
}

void require_increasing(const CsvTable& t, int col) {
  for (std::size_t i = 1; i < t.rows.size(); ++i) {
    const auto c = static_cast<std::size_t>(col);
    if (!(t.rows[i][c] > t.rows[i - 1][c]))
      throw ConfigError(fmt::format("{}:{}: column '{}' must increase strictly ({} after {})",
                                    t.path.string(), t.lines[i], t.header[c], t.rows[i][c],
                                    t.rows[i - 1][c]));
  }
}

}  // namespace terraforce::io
