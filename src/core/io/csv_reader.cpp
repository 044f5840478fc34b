// The CSV state machine and number parsing. Parsing is whole-file (inputs are at most a few MB)
// so every error can name the exact line; std::from_chars keeps numbers locale-independent.
#include "io/csv_reader.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <limits>

#include "io/file_access.h"
#include "io/io_error.h"

namespace lodestone {

namespace {

[[noreturn]] void bad(const std::string& source, std::size_t line, const std::string& what) {
  throw IoError(IoError::Kind::BadFormat, source + ":" + std::to_string(line) + ": " + what);
}

std::string_view trim(std::string_view s, char delimiter) {
  const auto is_space = [&](char c) { return c == ' ' || (c == '\t' && delimiter != '\t'); };
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
  return s;
}

bool iequals(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
         });
}

// Splits the text into records. A record is a list of fields plus the line it started on.
class Splitter {
 public:
  Splitter(std::string_view text, char delimiter, const std::string& source)
      : s_(text), d_(delimiter), source_(source) {}

  // Next record; false at the end of input. Blank lines are skipped.
  bool next(CsvRow& row) {
    for (;;) {
      if (pos_ >= s_.size()) return false;
      row.fields.clear();
      row.line = line_;
      if (read_record(row.fields)) return true;
    }
  }

 private:
  // Reads one physical record; returns false if it was a blank line.
  bool read_record(std::vector<std::string>& fields) {
    std::string field;
    bool quoted = false;      // the current field started with a quote
    bool any_content = false; // the record has at least one character besides the line end
    for (;;) {
      if (pos_ >= s_.size()) {
        finish_field(fields, field, quoted);
        return any_content;
      }
      const char c = s_[pos_];
      if (c == '"' && trim(field, d_).empty() && !quoted) {
        any_content = true;
        field.clear();
        quoted = true;
        read_quoted(field);
        continue;
      }
      if (c == d_) {
        any_content = true;
        ++pos_;
        finish_field(fields, field, quoted);
        continue;
      }
      if (c == '\r' || c == '\n') {
        consume_line_end();
        finish_field(fields, field, quoted);
        return any_content;
      }
      if (quoted) {
        if (c == ' ' || c == '\t') { ++pos_; continue; }  // padding after a closing quote
        bad(source_, line_, "unexpected character after a closing quote");
      }
      if (c != ' ' && c != '\t') any_content = true;  // a whitespace-only line counts as blank
      field += c;
      ++pos_;
    }
  }

  void read_quoted(std::string& field) {
    const std::size_t start_line = line_;
    ++pos_;  // opening quote
    for (;;) {
      if (pos_ >= s_.size()) bad(source_, start_line, "quoted field is never closed");
      const char c = s_[pos_];
      if (c == '"') {
        if (pos_ + 1 < s_.size() && s_[pos_ + 1] == '"') {
          field += '"';
          pos_ += 2;
          continue;
        }
        ++pos_;
        return;
      }
      if (c == '\r' || c == '\n') {
        // Keep the line break as written (CRLF stays CRLF) but count it once.
        if (c == '\r' && pos_ + 1 < s_.size() && s_[pos_ + 1] == '\n') {
          field += "\r\n";
          pos_ += 2;
        } else {
          field += c;
          ++pos_;
        }
        ++line_;
        continue;
      }
      field += c;
      ++pos_;
    }
  }

  void consume_line_end() {
    if (s_[pos_] == '\r' && pos_ + 1 < s_.size() && s_[pos_ + 1] == '\n') ++pos_;
    ++pos_;
    ++line_;
  }

  void finish_field(std::vector<std::string>& fields, std::string& field, bool& quoted) {
    fields.push_back(quoted ? std::move(field) : std::string(trim(field, d_)));
    field.clear();
    quoted = false;
  }

  std::string_view s_;
  char d_;
  const std::string& source_;
  std::size_t pos_ = 0;
  std::size_t line_ = 1;
};

}  // namespace

char detect_delimiter(std::string_view header_line) {
  std::size_t comma = 0, tab = 0, semicolon = 0;
  bool in_quotes = false;
  for (const char c : header_line) {
    if (c == '"') in_quotes = !in_quotes;
    if (in_quotes) continue;
    if (c == '\n' || c == '\r') break;
    comma += c == ',';
    tab += c == '\t';
    semicolon += c == ';';
  }
  if (tab > comma && tab >= semicolon) return '\t';
  if (semicolon > comma && semicolon > tab) return ';';
  return ',';
}

std::optional<double> parse_number(std::string_view text) {
  text = trim(text, '\0');
  if (text.empty()) return std::nullopt;
  bool negative = false;
  std::string_view body = text;
  if (body.front() == '+' || body.front() == '-') {
    negative = body.front() == '-';
    body.remove_prefix(1);
  }
  if (iequals(body, "nan")) return std::numeric_limits<double>::quiet_NaN();
  if (iequals(body, "inf") || iequals(body, "infinity"))
    return negative ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
  if (body.empty() || body.front() == '+' || body.front() == '-') return std::nullopt;
  double v = 0.0;
  const auto res = std::from_chars(body.data(), body.data() + body.size(), v);
  if (res.ptr != body.data() + body.size()) return std::nullopt;
  if (res.ec == std::errc::result_out_of_range) {
    // from_chars leaves v untouched on both overflow and underflow; tell them apart by the text:
    // a negative exponent (or a "0.000..." mantissa) underflows to zero, anything else overflows.
    const std::size_t e = body.find_first_of("eE");
    const bool underflow = e != std::string_view::npos ? (e + 1 < body.size() && body[e + 1] == '-')
                                                       : (body.front() == '0' || body.front() == '.');
    if (!underflow) return std::nullopt;
    v = 0.0;
  } else if (res.ec != std::errc()) {
    return std::nullopt;
  }
  return negative ? -v : v;
}

std::optional<std::size_t> CsvTable::column(std::string_view name) const {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return i;
  return std::nullopt;
}

std::string CsvTable::where(const CsvRow& row) const { return source + ":" + std::to_string(row.line); }

std::optional<double> CsvTable::optional_number(const CsvRow& row, std::size_t col) const {
  const std::string_view field = col < row.fields.size() ? std::string_view(row.fields[col]) : std::string_view();
  if (trim(field, '\0').empty()) return std::nullopt;
  const std::optional<double> v = parse_number(field);
  if (!v) {
    throw IoError(IoError::Kind::BadFormat, where(row) + ": column '" + header.at(col) + "': '" +
                                                std::string(field) + "' is not a number");
  }
  return v;
}

double CsvTable::number(const CsvRow& row, std::size_t col) const {
  const std::optional<double> v = optional_number(row, col);
  if (!v) throw IoError(IoError::Kind::BadFormat, where(row) + ": column '" + header.at(col) + "' is empty");
  return *v;
}

CsvTable parse_csv(std::string_view text, std::string source, const CsvOptions& options) {
  CsvTable table;
  table.source = std::move(source);
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);  // UTF-8 BOM (Excel writes one)
  table.delimiter = options.delimiter != 0 ? options.delimiter : detect_delimiter(text);

  Splitter split(text, table.delimiter, table.source);
  CsvRow header_row;
  if (!split.next(header_row))
    throw IoError(IoError::Kind::BadFormat, table.source + ": is empty (expected a header row)");
  for (std::string& name : header_row.fields) {
    if (name.empty()) bad(table.source, header_row.line, "empty column name in the header row");
    if (table.has_column(name)) bad(table.source, header_row.line, "column '" + name + "' appears twice");
    table.header.push_back(std::move(name));
  }

  CsvRow row;
  while (split.next(row)) {
    if (options.require_same_width && row.fields.size() != table.header.size()) {
      bad(table.source, row.line, std::to_string(row.fields.size()) + " fields, but the header has " +
                                      std::to_string(table.header.size()));
    }
    table.rows.push_back(std::move(row));
    row = CsvRow{};
  }
  return table;
}

CsvTable read_csv(const std::filesystem::path& path, const CsvOptions& options) {
  return parse_csv(read_text_file(path), display_path(path), options);
}

}  // namespace lodestone
