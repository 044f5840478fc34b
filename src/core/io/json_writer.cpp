// The JSON writer: nesting/comma bookkeeping, string escaping with UTF-8 validation, and
// locale-independent number formatting (std::to_chars, so a German locale never writes "1,5").
#include "io/json_writer.h"

#include <charconv>
#include <cmath>
#include <stdexcept>

namespace lodestone {

namespace {

// Length of the valid UTF-8 sequence starting at s[i], or 0 if it is not valid (overlong forms,
// surrogates and code points above U+10FFFF are rejected, per RFC 3629).
std::size_t utf8_sequence_length(std::string_view s, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = byte(i);
  std::size_t len = 0;
  std::uint32_t cp = 0;
  if (c >= 0xC2 && c <= 0xDF) { len = 2; cp = c & 0x1F; }
  else if (c >= 0xE0 && c <= 0xEF) { len = 3; cp = c & 0x0F; }
  else if (c >= 0xF0 && c <= 0xF4) { len = 4; cp = c & 0x07; }
  else return 0;
  if (i + len > s.size()) return 0;
  for (std::size_t k = 1; k < len; ++k) {
    if ((byte(i + k) & 0xC0) != 0x80) return 0;
    cp = (cp << 6) | (byte(i + k) & 0x3F);
  }
  if (len == 3 && (cp < 0x800 || (cp >= 0xD800 && cp <= 0xDFFF))) return 0;
  if (len == 4 && (cp < 0x10000 || cp > 0x10FFFF)) return 0;
  return len;
}

}  // namespace

std::string json_quote(std::string_view text) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string out;
  out.reserve(text.size() + 2);
  out += '"';
  for (std::size_t i = 0; i < text.size();) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c >= 0x80) {
      const std::size_t len = utf8_sequence_length(text, i);
      if (len == 0) {
        out += "\xEF\xBF\xBD";  // U+FFFD REPLACEMENT CHARACTER
        ++i;
      } else {
        out.append(text.substr(i, len));
        i += len;
      }
      continue;
    }
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\b': out += "\\b"; break;
      case '\f': out += "\\f"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      default:
        if (c < 0x20) {
          out += "\\u00";
          out += kHex[c >> 4];
          out += kHex[c & 0xF];
        } else {
          out += static_cast<char>(c);
        }
    }
    ++i;
  }
  out += '"';
  return out;
}

std::string json_number(double number) {
  if (!std::isfinite(number)) return "null";
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, number);
  return std::string(buf, res.ptr);
}

void JsonWriter::newline_indent() {
  if (indent_ <= 0) return;
  out_ += '\n';
  out_.append(stack_.size() * static_cast<std::size_t>(indent_), ' ');
}

void JsonWriter::before_value() {
  if (stack_.empty()) {
    if (has_root_) throw std::logic_error("JsonWriter: a second top-level value");
    has_root_ = true;
    return;
  }
  if (stack_.back() == Frame::Object) {
    if (!key_pending_) throw std::logic_error("JsonWriter: value inside an object without a key");
    key_pending_ = false;
    return;
  }
  if (!first_in_frame_.back()) out_ += ',';
  first_in_frame_.back() = false;
  newline_indent();
}

JsonWriter& JsonWriter::key(std::string_view name) {
  if (stack_.empty() || stack_.back() != Frame::Object || key_pending_)
    throw std::logic_error("JsonWriter: key outside an object or twice in a row");
  if (!first_in_frame_.back()) out_ += ',';
  first_in_frame_.back() = false;
  newline_indent();
  out_ += json_quote(name);
  out_ += indent_ > 0 ? ": " : ":";
  key_pending_ = true;
  return *this;
}

void JsonWriter::open(Frame frame, char bracket) {
  before_value();
  out_ += bracket;
  stack_.push_back(frame);
  first_in_frame_.push_back(true);
}

void JsonWriter::close(Frame frame, char bracket) {
  if (stack_.empty() || stack_.back() != frame || key_pending_)
    throw std::logic_error("JsonWriter: unbalanced end_object/end_array");
  const bool empty = first_in_frame_.back();
  stack_.pop_back();
  first_in_frame_.pop_back();
  if (!empty) newline_indent();
  out_ += bracket;
}

JsonWriter& JsonWriter::begin_object() { open(Frame::Object, '{'); return *this; }
JsonWriter& JsonWriter::end_object() { close(Frame::Object, '}'); return *this; }
JsonWriter& JsonWriter::begin_array() { open(Frame::Array, '['); return *this; }
JsonWriter& JsonWriter::end_array() { close(Frame::Array, ']'); return *this; }

JsonWriter& JsonWriter::value(std::string_view text) {
  before_value();
  out_ += json_quote(text);
  return *this;
}

JsonWriter& JsonWriter::value(double number) {
  before_value();
  out_ += json_number(number);
  return *this;
}

JsonWriter& JsonWriter::value(bool flag) {
  before_value();
  out_ += flag ? "true" : "false";
  return *this;
}

JsonWriter& JsonWriter::null() {
  before_value();
  out_ += "null";
  return *this;
}

JsonWriter& JsonWriter::integer(std::int64_t number) {
  before_value();
  out_ += std::to_string(number);
  return *this;
}

JsonWriter& JsonWriter::unsigned_integer(std::uint64_t number) {
  before_value();
  out_ += std::to_string(number);
  return *this;
}

}  // namespace lodestone
