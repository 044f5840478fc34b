// CSV field quoting and number formatting for the Lodestone CSV writers; the inverse of
// csv_reader.cpp, so everything written here reads back unchanged.
#include "io/csv_writer.h"

#include <charconv>
#include <cmath>
#include <ostream>

namespace lodestone {

std::string csv_field(std::string_view text, char delimiter) {
  const bool edge_space = !text.empty() && (text.front() == ' ' || text.front() == '\t' ||
                                            text.back() == ' ' || text.back() == '\t');
  const bool needs_quotes = edge_space || text.find_first_of(std::string{'"', '\r', '\n', delimiter}) != std::string_view::npos;
  if (!needs_quotes) return std::string(text);
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  out += '"';
  return out;
}

std::string csv_number(double number) {
  if (std::isnan(number)) return {};
  if (std::isinf(number)) return number > 0 ? "inf" : "-inf";
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, number);
  return std::string(buf, res.ptr);
}

void write_csv_row(std::ostream& out, const std::vector<std::string>& fields, char delimiter) {
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (i > 0) out << delimiter;
    out << fields[i];
  }
  out << '\n';
}

}  // namespace lodestone
