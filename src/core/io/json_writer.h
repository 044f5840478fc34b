// A small streaming JSON writer (RFC 8259) for exports and the CLI's --json output: commas and
// nesting are tracked for the caller, strings are escaped, NaN/inf become null.
#pragma once

#include <concepts>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace lodestone {

// Usage:  JsonWriter w;  w.begin_object().key("n").value(3).key("xs").begin_array()
//             .value(1.5).null().end_array().end_object();   w.str() == R"({"n":3,"xs":[1.5,null]})"
// Misuse (a value where a key is due, unbalanced end_*) is a programming error: std::logic_error.
class JsonWriter {
 public:
  // indent = 0: compact, one line; > 0: pretty-printed with that many spaces per level.
  explicit JsonWriter(int indent = 0) : indent_(indent) {}

  JsonWriter& begin_object();
  JsonWriter& end_object();
  JsonWriter& begin_array();
  JsonWriter& end_array();
  JsonWriter& key(std::string_view name);

  JsonWriter& value(std::string_view text);
  JsonWriter& value(const std::string& text) { return value(std::string_view(text)); }
  JsonWriter& value(const char* text) { return value(std::string_view(text)); }
  JsonWriter& value(double number);            // NaN and +-inf are written as null
  JsonWriter& value(bool flag);
  JsonWriter& value(std::nullptr_t) { return null(); }
  template <std::integral T>
    requires(!std::same_as<T, bool> && !std::same_as<T, char>)
  JsonWriter& value(T number) {
    if constexpr (std::signed_integral<T>) return integer(static_cast<std::int64_t>(number));
    else return unsigned_integer(static_cast<std::uint64_t>(number));
  }
  JsonWriter& null();

  // True once exactly one top-level value has been written and every container is closed.
  bool complete() const { return has_root_ && stack_.empty(); }
  const std::string& str() const { return out_; }

 private:
  enum class Frame { Object, Array };
  JsonWriter& integer(std::int64_t number);
  JsonWriter& unsigned_integer(std::uint64_t number);
  void before_value();
  void open(Frame frame, char bracket);
  void close(Frame frame, char bracket);
  void newline_indent();

  std::string out_;
  std::vector<Frame> stack_;
  std::vector<bool> first_in_frame_;
  int indent_ = 0;
  bool has_root_ = false;
  bool key_pending_ = false;  // inside an object, a key was written and its value is due
};

// `text` as a quoted JSON string: ", \ and control characters escaped, valid UTF-8 passed through,
// invalid UTF-8 bytes replaced by U+FFFD (so the output is always valid JSON).
std::string json_quote(std::string_view text);
// Shortest text that reads back to the same double; "null" for NaN and infinities.
std::string json_number(double number);

}  // namespace lodestone
