// Fast, locale-free number and field scanning for the text protocols (std::from_chars underneath),
// reporting why a field is not a usable number rather than just failing.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <optional>
#include <string_view>

#include "protocols/parse_stats.h"

namespace lodestone {

enum class NumberStatus : std::uint8_t { Ok, Bad, NanOrInf, OutOfRange };

struct ScannedNumber {
  double value = 0.0;
  NumberStatus status = NumberStatus::Bad;
  bool integer = false;  // written as [+-]digits, with no point or exponent
};

// Spaces and tabs at both ends removed.
std::string_view trim(std::string_view s);

// The whole of `text` (after trimming) as a decimal number: optional sign ('+' too: VectorNav
// prints it), digits, fraction, exponent. "nan"/"inf" give NanOrInf; Arduino's "ovf" and numbers
// beyond double give OutOfRange; anything else that is not entirely a number gives Bad.
ScannedNumber scan_number(std::string_view text);

// Splits at `sep`, trimming each field, and stores at most fields.size() of them. Returns how many
// fields the line has (which may exceed fields.size()). An empty line has one empty field.
std::size_t split_fields(std::string_view line, char sep, std::span<std::string_view> fields);

// Splits at runs of spaces and tabs, ignoring leading and trailing ones; returns the field count.
std::size_t split_whitespace(std::string_view line, std::span<std::string_view> fields);

// The reject reason for a field that did not scan (Bad -> BadNumber, ...); nullopt for Ok.
std::optional<RejectReason> reject_reason_of(NumberStatus s);

// Scans fields[i] into values[i] for every i; stops at the first field that is not a number and
// returns its reason. `integers` (optional) counts the fields written as integers.
std::optional<RejectReason> scan_numbers(std::span<const std::string_view> fields, std::span<double> values,
                                         std::size_t* integers = nullptr);

// Which separator a numeric line uses when the user chose "auto": ',' if present, else ';', else
// whitespace (returned as ' ').
char detect_separator(std::string_view line);

}  // namespace lodestone
