// libFuzzer target for the JSON reader (parse_json: floor_info.json and the room outlines in the
// project file). A document it accepts must write back (JsonWriter) and read again to the same
// value: numbers bit for bit, strings as the writer spells them (it replaces invalid UTF-8, which
// the reader passes through, with U+FFFD).
#include "io/json_reader.h"
#include "io/json_writer.h"
#include "io_fuzz_harness.h"

namespace {

using namespace lodestone;

void write(JsonWriter& w, const JsonValue& v) {
  if (v.is_null()) w.null();
  else if (const auto b = v.boolean()) w.value(*b);
  else if (const auto d = v.number()) w.value(*d);
  else if (const std::string* s = v.string()) w.value(*s);
  else if (const JsonValue::Array* a = v.array()) {
    w.begin_array();
    for (const JsonValue& item : *a) write(w, item);
    w.end_array();
  } else {
    w.begin_object();
    for (const JsonMember& m : *v.object()) {
      w.key(m.key);
      write(w, m.value);
    }
    w.end_object();
  }
}

bool same(const JsonValue& a, const JsonValue& b) {
  if (a.is_null() || b.is_null()) return a.is_null() && b.is_null();
  if (a.boolean() || b.boolean()) return a.boolean() == b.boolean();
  if (a.number() || b.number()) return a.number() && b.number() && fuzz::same_bits(*a.number(), *b.number());
  if (a.string() || b.string()) return a.string() && b.string() && json_quote(*a.string()) == json_quote(*b.string());
  if (a.array() || b.array()) {
    if (!a.array() || !b.array() || a.array()->size() != b.array()->size()) return false;
    for (std::size_t i = 0; i < a.array()->size(); ++i)
      if (!same((*a.array())[i], (*b.array())[i])) return false;
    return true;
  }
  if (a.object()->size() != b.object()->size()) return false;
  for (std::size_t i = 0; i < a.object()->size(); ++i) {
    const JsonMember &x = (*a.object())[i], &y = (*b.object())[i];
    if (json_quote(x.key) != json_quote(y.key) || !same(x.value, y.value)) return false;
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto value = fuzz::read_or_reject([&] { return parse_json(fuzz::text_of(data, size), "fuzz.json"); });
  if (!value) return 0;
  JsonWriter w;
  write(w, *value);
  fuzz::check(w.complete(), "written document complete");
  fuzz::check(same(parse_json(w.str(), "written.json"), *value), "round trip: same value");
  return 0;
}
