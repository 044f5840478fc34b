// A small robust CSV/TSV reader: header row, RFC 4180 quoting (quoted fields may hold delimiters,
// quotes and line breaks), CR/LF/CRLF line ends, UTF-8 BOM, delimiter auto-detect (, tab ;).
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace lodestone {

struct CsvOptions {
  char delimiter = 0;              // 0 = detect from the header line among ',', '\t', ';'
  bool require_same_width = true;  // a row with a different field count than the header is an error
};

struct CsvRow {
  std::size_t line = 0;            // 1-based physical line where the row starts
  std::vector<std::string> fields;
};

struct CsvTable {
  std::string source;              // file name (or label) used in messages
  char delimiter = ',';
  std::vector<std::string> header; // trimmed names
  std::vector<CsvRow> rows;        // blank lines are skipped

  std::optional<std::size_t> column(std::string_view name) const;  // exact name match
  bool has_column(std::string_view name) const { return column(name).has_value(); }
  // "<source>:<line>" for messages about a row.
  std::string where(const CsvRow& row) const;
  // The number in row[column] (trimmed; "nan"/"inf" are parsed, finiteness is the caller's call).
  // Empty or non-numeric: IoError BadFormat "<source>:<line>: column '<name>': ...".
  double number(const CsvRow& row, std::size_t column) const;
  // Like number(), but an empty field gives nullopt.
  std::optional<double> optional_number(const CsvRow& row, std::size_t column) const;
};

// Unquoted fields are trimmed of spaces (and tabs unless tab is the delimiter); quoted fields are
// kept exactly. Throws IoError BadFormat with the line number on malformed quoting, a missing or
// duplicate header name, or (with require_same_width) a row of the wrong width.
CsvTable parse_csv(std::string_view text, std::string source, const CsvOptions& options = {});
CsvTable read_csv(const std::filesystem::path& path, const CsvOptions& options = {});

// The most frequent of ',', '\t', ';' outside quotes in `header_line` (',' when none occurs).
char detect_delimiter(std::string_view header_line);

// Strict whole-string number parse (surrounding spaces allowed, leading '+' allowed, "nan",
// "inf", "infinity" in any case); nullopt for anything else. Locale-independent.
std::optional<double> parse_number(std::string_view text);

}  // namespace lodestone
