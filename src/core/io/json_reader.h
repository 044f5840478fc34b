// A small strict JSON parser (RFC 8259) for the few JSON inputs core/io reads: the competition's
// floor_info.json and the room outlines stored in the project file. Errors carry line:column.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

namespace lodestone {

struct JsonMember;

class JsonValue {
 public:
  using Array = std::vector<JsonValue>;
  using Object = std::vector<JsonMember>;  // in document order; duplicate keys are kept

  JsonValue() = default;  // null
  explicit JsonValue(bool b);
  explicit JsonValue(double d);
  explicit JsonValue(std::string s);
  explicit JsonValue(Array a);
  explicit JsonValue(Object o);

  bool is_null() const { return std::holds_alternative<std::monostate>(v_); }
  // Typed access: nullopt / nullptr when the value has another type.
  std::optional<bool> boolean() const;
  std::optional<double> number() const;
  const std::string* string() const { return std::get_if<std::string>(&v_); }
  const Array* array() const { return std::get_if<Array>(&v_); }
  const Object* object() const { return std::get_if<Object>(&v_); }
  // The first member named `key`, or nullptr (also when this is not an object).
  const JsonValue* find(std::string_view key) const;

 private:
  std::variant<std::monostate, bool, double, std::string, Array, Object> v_;
};

struct JsonMember {
  std::string key;
  JsonValue value;
};

// Defined where JsonMember is complete: building the variant instantiates every alternative's
// destructor, which clang (with libstdc++) refuses for a vector of an incomplete type.
inline JsonValue::JsonValue(bool b) : v_(b) {}
inline JsonValue::JsonValue(double d) : v_(d) {}
inline JsonValue::JsonValue(std::string s) : v_(std::move(s)) {}
inline JsonValue::JsonValue(Array a) : v_(std::move(a)) {}
inline JsonValue::JsonValue(Object o) : v_(std::move(o)) {}

// Parses one JSON document (surrounding whitespace and a UTF-8 BOM allowed). Throws IoError
// BadFormat "<source>:<line>:<column>: <what>" on any syntax error; nesting is limited to 256 levels.
JsonValue parse_json(std::string_view text, std::string_view source);

}  // namespace lodestone
