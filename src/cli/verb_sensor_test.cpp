// `sensor-test --source URI --samples N [--json]`: the static test of the paper's Section II-A
// (Tables I, III-V): N samples of a sensor at rest, mean and standard deviation of X', Y', Z' and F,
// the sample rate and what the parser rejected, so two runs or two sensors can be compared.
#include <cmath>
#include <cstdio>
#include <string>

#include "cli_source_run.h"
#include "io/json_writer.h"
#include "verbs.h"

namespace lodestone::cli {

namespace {

// Welford's running mean and variance: stable for long runs of nearly equal values.
struct Running {
  std::uint64_t n = 0;
  double mean = 0.0, m2 = 0.0;
  void add(double x) {
    ++n;
    const double d = x - mean;
    mean += d / static_cast<double>(n);
    m2 += d * (x - mean);
  }
  double sd() const { return n > 1 ? std::sqrt(m2 / static_cast<double>(n - 1)) : NAN; }
};

struct Summary {
  Running axis[3], f;
  double t_first = NAN, t_last = NAN;
  double rate_hz() const {
    return f.n > 1 && t_last > t_first ? static_cast<double>(f.n - 1) / (t_last - t_first) : NAN;
  }
};

void write_json(const Summary& s, const SourceRunResult& r, const std::string& uri) {
  JsonWriter w;
  w.begin_object();
  w.key("source").value(uri);
  w.key("source_id").value(r.source_id);
  w.key("samples").value(s.f.n);
  w.key("rate_hz").value(s.rate_hz());
  w.key("duration_s").value(r.elapsed_s);
  w.key("mean_ut").begin_array();
  for (const auto& a : s.axis) w.value(a.mean);
  w.end_array();
  w.key("sd_ut").begin_array();
  for (const auto& a : s.axis) w.value(a.sd());
  w.end_array();
  w.key("f_mean_ut").value(s.f.mean);
  w.key("f_sd_ut").value(s.f.sd());
  w.key("parse_errors").value(r.stats.parse_errors());
  w.key("parse_errors_by_reason").begin_object();
  for (std::size_t k = 0; k < kRejectReasonCount; ++k)
    w.key(reject_reason_name(static_cast<RejectReason>(k))).value(r.stats.parse.rejected[k]);
  w.end_object();
  w.key("gaps").value(r.stats.gaps);
  w.key("dropped").value(r.stats.dropped);
  w.key("bytes").value(r.stats.bytes);
  w.key("protocol").value(r.stats.protocol.toStdString());
  w.end_object();
  std::printf("%s\n", w.str().c_str());
}

void print_text(const Summary& s, const SourceRunResult& r) {
  std::printf("Static test of %s: %llu samples at %.2f Hz (%s)\n", r.source_id.c_str(),
              static_cast<unsigned long long>(s.f.n), s.rate_hz(),
              r.stats.protocol.isEmpty() ? "no parser" : r.stats.protocol.toStdString().c_str());
  std::printf("  component   mean (uT)   sd (uT)\n");
  const char* names[3] = {"X'", "Y'", "Z'"};
  for (int k = 0; k < 3; ++k) std::printf("  %-9s %11.3f %9.3f\n", names[k], s.axis[k].mean, s.axis[k].sd());
  std::printf("  %-9s %11.3f %9.3f\n", "F", s.f.mean, s.f.sd());
  std::printf("  parse errors %llu (%s), gaps %llu (about %llu readings missing)\n",
              static_cast<unsigned long long>(r.stats.parse_errors()), parse_error_summary(r.stats).c_str(),
              static_cast<unsigned long long>(r.stats.gaps), static_cast<unsigned long long>(r.stats.dropped));
}

int run(const Args& args) {
  SourceRunOptions o;
  o.uri = args.get_or("source", "");
  if (o.uri.empty()) throw UsageError("--source URI is required (serial:/dev/ttyUSB0, replay:FILE, sim:demo, ...)");
  const double n = args.number("samples", 100.0);
  if (!(n >= 2) || n != std::floor(n)) throw UsageError("--samples must be a whole number of at least 2");
  o.samples = static_cast<std::uint64_t>(n);
  o.timeout_s = args.number("timeout", 10.0);
  if (!(o.timeout_s > 0)) throw UsageError("--timeout must be positive");
  const bool json = args.flag("json");
  o.progress = !json && !args.flag("quiet");

  Summary s;
  const SourceRunResult r = run_source(o, nullptr, [&](const RawSample& x) {
    for (int k = 0; k < 3; ++k) s.axis[k].add(x.mag[k]);
    s.f.add(x.mag.norm());
    if (std::isnan(s.t_first)) s.t_first = x.t;
    s.t_last = x.t;
  });
  if (s.f.n < o.samples)
    std::fprintf(stderr, "%s: only %llu of %llu samples%s\n", o.uri.c_str(), static_cast<unsigned long long>(s.f.n),
                 static_cast<unsigned long long>(o.samples), r.interrupted ? " (interrupted)" : " (the source ended)");
  if (s.f.n < 2) throw std::runtime_error("fewer than 2 samples: no statistics");
  if (json) write_json(s, r, o.uri);
  else print_text(s, r);
  return 0;
}

Verb sensor_test_verb() {
  VerbSpec s;
  s.name = "sensor-test";
  s.synopsis = "--source URI --samples N [--json]";
  s.summary = "Static sensor test: mean and sd of X', Y', Z' and F over N samples, rate, parse errors.";
  s.options = {
      {"source", "URI", "serial:/dev/ttyUSB0?baud=115200&protocol=motioncal, replay:FILE[?speed=N], sim:demo[?rate=..]"},
      {"samples", "N", "samples to take (default 100)"},
      {"timeout", "S", "fail when no sample arrives within S seconds (default 10)"},
      {"json", "", "print one JSON object"},
      {"quiet", "", "no progress line"},
  };
  return {s, run, 41};
}

const bool registered = register_verb(sensor_test_verb());

}  // namespace

}  // namespace lodestone::cli
