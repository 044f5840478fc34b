// Static test results to and from JSON.
#include "diagnostics/static_test_json.h"

#include <cmath>
#include <limits>
#include <ostream>

#include "io/file_access.h"
#include "io/io_error.h"
#include "io/json_reader.h"
#include "io/json_writer.h"

namespace lodestone::diagnostics {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void write_triple(JsonWriter& w, const StaticTestResult& r, double ComponentSummary::*field) {
  w.begin_array();
  for (Component c : {Component::Xs, Component::Ys, Component::Zs}) w.value(r[c].*field);
  w.end_array();
}

[[noreturn]] void bad(std::string_view source, const std::string& what) {
  throw IoError(IoError::Kind::BadFormat, std::string(source) + ": " + what);
}

const JsonValue& member(const JsonValue& obj, std::string_view key, std::string_view source) {
  const JsonValue* v = obj.find(key);
  if (!v) bad(source, "missing \"" + std::string(key) + "\"");
  return *v;
}

double number_or_nan(const JsonValue& v, std::string_view key, std::string_view source) {
  if (v.is_null()) return kNaN;  // NaN (a standard deviation of one sample) is written as null
  const auto d = v.number();
  if (!d) bad(source, "\"" + std::string(key) + "\" is not a number");
  return *d;
}

std::uint64_t count(const JsonValue& v, std::string_view key, std::string_view source) {
  const auto d = v.number();
  if (!d || *d < 0.0 || *d != std::floor(*d) || *d > 9.0e15) bad(source, "\"" + std::string(key) + "\" is not a count");
  return static_cast<std::uint64_t>(*d);
}

std::string text(const JsonValue& obj, std::string_view key) {
  const JsonValue* v = obj.find(key);
  return v && v->string() ? *v->string() : std::string();
}

}  // namespace

std::string static_test_to_json(const StaticTestResult& r, int indent) {
  JsonWriter w(indent);
  w.begin_object();
  w.key("format").value(kStaticTestFormat).key("version").value(kStaticTestVersion);
  w.key("label").value(r.label).key("source").value(r.source_id).key("created_utc").value(r.created_utc);
  w.key("samples").value(r.samples).key("rejected").value(r.rejected);
  w.key("t_first_s").value(r.t_first).key("t_last_s").value(r.t_last);
  w.key("duration_s").value(r.duration_s()).key("rate_hz").value(r.rate_hz());
  w.key("mean_ut");
  write_triple(w, r, &ComponentSummary::mean_ut);
  w.key("sd_ut");
  write_triple(w, r, &ComponentSummary::sd_ut);
  w.key("f_mean_ut").value(r[Component::F].mean_ut).key("f_sd_ut").value(r[Component::F].sd_ut);
  w.key("parse_errors");
  if (r.parse_errors) w.value(*r.parse_errors);
  else w.null();
  w.key("components").begin_object();
  for (int i = 0; i < kComponentCount; ++i) {
    const auto c = static_cast<Component>(i);
    const ComponentSummary& s = r[c];
    if (!s.valid()) continue;
    w.key(component_key(c)).begin_object();
    w.key("n").value(s.n).key("mean_ut").value(s.mean_ut).key("sd_ut").value(s.sd_ut);
    w.key("min_ut").value(s.min_ut).key("max_ut").value(s.max_ut);
    w.end_object();
  }
  w.end_object();
  w.end_object();
  return w.str();
}

StaticTestResult static_test_from_json(std::string_view text_in, std::string_view source) {
  const JsonValue doc = parse_json(text_in, source);
  if (!doc.object()) bad(source, "not a JSON object");
  const JsonValue* format = doc.find("format");
  if (!format || !format->string() || *format->string() != kStaticTestFormat)
    bad(source, "not a Lodestone static test (no \"format\": \"lodestone-static-test\")");
  const auto version = member(doc, "version", source).number();
  if (!version) bad(source, "\"version\" is not a number");
  if (*version > kStaticTestVersion)
    throw IoError(IoError::Kind::NewerVersion,
                  std::string(source) + ": written by a newer Lodestone (static test version " +
                      std::to_string(static_cast<long long>(*version)) + ", this one reads " +
                      std::to_string(kStaticTestVersion) + ")");

  StaticTestResult r;
  r.label = text(doc, "label");
  r.source_id = text(doc, "source");
  r.created_utc = text(doc, "created_utc");
  r.samples = count(member(doc, "samples", source), "samples", source);
  if (const JsonValue* v = doc.find("rejected")) r.rejected = count(*v, "rejected", source);
  r.t_first = number_or_nan(member(doc, "t_first_s", source), "t_first_s", source);
  r.t_last = number_or_nan(member(doc, "t_last_s", source), "t_last_s", source);
  if (const JsonValue* v = doc.find("parse_errors"); v && !v->is_null()) r.parse_errors = count(*v, "parse_errors", source);

  const JsonValue& comps = member(doc, "components", source);
  if (!comps.object()) bad(source, "\"components\" is not an object");
  for (const JsonMember& m : *comps.object()) {
    const auto c = component_from_key(m.key);
    if (!c) bad(source, "unknown component \"" + m.key + "\"");
    if (!m.value.object()) bad(source, "component \"" + m.key + "\" is not an object");
    ComponentSummary& s = r.components[static_cast<int>(*c)];
    s.n = count(member(m.value, "n", source), "n", source);
    s.mean_ut = number_or_nan(member(m.value, "mean_ut", source), "mean_ut", source);
    s.sd_ut = number_or_nan(member(m.value, "sd_ut", source), "sd_ut", source);
    s.min_ut = number_or_nan(member(m.value, "min_ut", source), "min_ut", source);
    s.max_ut = number_or_nan(member(m.value, "max_ut", source), "max_ut", source);
    if (s.n > r.samples) bad(source, "component \"" + m.key + "\" has more values than the test has samples");
  }
  if (r.samples > 0 && !r[Component::F].valid()) bad(source, "the test has samples but no F summary");
  return r;
}

void save_static_test(const std::filesystem::path& path, const StaticTestResult& r) {
  const std::string json = static_test_to_json(r, 2);
  write_file_atomically(path, [&](std::ostream& out) { out << json << '\n'; });
}

StaticTestResult load_static_test(const std::filesystem::path& path) {
  return static_test_from_json(read_text_file(path), display_path(path));
}

}  // namespace lodestone::diagnostics
