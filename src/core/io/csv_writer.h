// Writing CSV fields the way csv_reader.h reads them back: quoting only when needed, numbers in
// shortest round-trip form (std::to_chars, locale-independent), NaN as an empty field.
#pragma once

#include <iosfwd>
#include <string>
#include <string_view>
#include <vector>

namespace lodestone {

// `text` quoted (with "" for ") if it holds the delimiter, a quote, CR/LF, or leading/trailing
// whitespace (which the reader would otherwise trim); unchanged otherwise.
std::string csv_field(std::string_view text, char delimiter = ',');
// Shortest text that reads back to exactly `number`; "" for NaN, "inf"/"-inf" for infinities.
std::string csv_number(double number);
// Writes the already-formatted fields joined by `delimiter`, then "\n".
void write_csv_row(std::ostream& out, const std::vector<std::string>& fields, char delimiter = ',');

}  // namespace lodestone
