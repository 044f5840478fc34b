// Number and field scanning for the text protocols.
// std::from_chars is locale-independent (a German locale must not turn "1.5" into 1) and fast.
#include "protocols/number_scan.h"

#include <charconv>
#include <cmath>
#include <cstring>
#include <system_error>

namespace lodestone {

std::string_view trim(std::string_view s) {
  std::size_t b = 0, e = s.size();
  while (b < e && (s[b] == ' ' || s[b] == '\t')) ++b;
  while (e > b && (s[e - 1] == ' ' || s[e - 1] == '\t')) --e;
  return s.substr(b, e - b);
}

ScannedNumber scan_number(std::string_view text) {
  const std::string_view s = trim(text);
  ScannedNumber r;
  if (s.empty()) return r;
  const char* b = s.data();
  const char* const e = b + s.size();
  if (*b == '+') {
    ++b;
    if (b == e || *b == '+' || *b == '-') return r;
  }
  const char* p = b;
  if (p != e && *p == '-') ++p;
  bool digits_only = p != e;
  for (const char* q = p; q != e; ++q) {
    if (*q < '0' || *q > '9') {
      digits_only = false;
      break;
    }
  }
  if (e - p == 3 && std::memcmp(p, "ovf", 3) == 0) {  // Arduino Print for |x| > 4294967040
    r.status = NumberStatus::OutOfRange;
    return r;
  }
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(b, e, v);
  if (ec == std::errc::result_out_of_range && ptr == e) {
    r.status = NumberStatus::OutOfRange;
    return r;
  }
  if (ec != std::errc() || ptr != e) return r;
  if (!std::isfinite(v)) {
    r.status = NumberStatus::NanOrInf;
    return r;
  }
  r.value = v;
  r.status = NumberStatus::Ok;
  r.integer = digits_only;
  return r;
}

std::size_t split_fields(std::string_view line, char sep, std::span<std::string_view> fields) {
  std::size_t n = 0;
  std::size_t start = 0;
  while (true) {
    const std::size_t pos = line.find(sep, start);
    const std::size_t end = pos == std::string_view::npos ? line.size() : pos;
    if (n < fields.size()) fields[n] = trim(line.substr(start, end - start));
    ++n;
    if (pos == std::string_view::npos) break;
    start = pos + 1;
  }
  return n;
}

std::size_t split_whitespace(std::string_view line, std::span<std::string_view> fields) {
  std::size_t n = 0;
  std::size_t i = 0;
  const std::size_t size = line.size();
  while (true) {
    while (i < size && (line[i] == ' ' || line[i] == '\t')) ++i;
    if (i == size) break;
    const std::size_t start = i;
    while (i < size && line[i] != ' ' && line[i] != '\t') ++i;
    if (n < fields.size()) fields[n] = line.substr(start, i - start);
    ++n;
  }
  return n;
}

std::optional<RejectReason> reject_reason_of(NumberStatus s) {
  switch (s) {
    case NumberStatus::Ok: return std::nullopt;
    case NumberStatus::Bad: return RejectReason::BadNumber;
    case NumberStatus::NanOrInf: return RejectReason::NanOrInf;
    case NumberStatus::OutOfRange: return RejectReason::OutOfRange;
  }
  return RejectReason::BadNumber;
}

std::optional<RejectReason> scan_numbers(std::span<const std::string_view> fields, std::span<double> values,
                                         std::size_t* integers) {
  std::size_t ints = 0;
  for (std::size_t i = 0; i < fields.size() && i < values.size(); ++i) {
    const ScannedNumber n = scan_number(fields[i]);
    if (n.status != NumberStatus::Ok) return reject_reason_of(n.status);
    values[i] = n.value;
    ints += n.integer ? 1 : 0;
  }
  if (integers) *integers = ints;
  return std::nullopt;
}

char detect_separator(std::string_view line) {
  if (line.find(',') != std::string_view::npos) return ',';
  if (line.find(';') != std::string_view::npos) return ';';
  return ' ';
}

}  // namespace lodestone
