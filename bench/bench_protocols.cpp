// Parser throughput: every line protocol on 10^4 realistic lines (target >= 10^6 lines/s
// on one core), the binary protocols per packet, and baselines measured in the same run: the same
// lines parsed with std::istringstream + std::getline + std::stod, as a straightforward parser would.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "protocols/checksums.h"
#include "protocols/labelled_xyz_parser.h"
#include "protocols/mag_scale.h"
#include "protocols/motioncal_parser.h"
#include "protocols/numeric_line_parser.h"
#include "protocols/shimmer3_parser.h"
#include "protocols/thingy52_decoder.h"
#include "protocols/vectornav_parser.h"

using namespace lodestone;

namespace {

constexpr int kLines = 10000;

struct Reading {
  double ax, ay, az, gx, gy, gz, mx, my, mz;
};

std::vector<Reading> readings() {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> n(0.0, 1.0);
  std::vector<Reading> r(kLines);
  for (auto& x : r)
    x = {0.1 * n(rng), 0.1 * n(rng), 9.81 + 0.05 * n(rng), 0.02 * n(rng), 0.02 * n(rng), 0.02 * n(rng),
         20.5 + 3 * n(rng), -5.1 + 3 * n(rng), 44.3 + 3 * n(rng)};
  return r;
}

template <class... A>
std::string fmt(const char* f, A... a) {
  char buf[256];
  const int n = std::snprintf(buf, sizeof buf, f, a...);
  return std::string(buf, static_cast<size_t>(n));
}

std::string raw_int_stream() {
  std::string s;
  for (const Reading& r : readings())
    s += fmt("Raw:%d,%d,%d,%d,%d,%d,%d,%d,%d\r\n", int(r.ax * 8192 / 9.8), int(r.ay * 8192 / 9.8), int(r.az * 8192 / 9.8),
             int(r.gx * 57.29578 * 16), int(r.gy * 57.29578 * 16), int(r.gz * 57.29578 * 16), int(r.mx * 10),
             int(r.my * 10), int(r.mz * 10));
  return s;
}

std::string uni_stream() {
  std::string s;
  for (const Reading& r : readings())
    s += fmt("Uni:%.2f,%.2f,%.2f,%.4f,%.4f,%.4f,%.2f,%.2f,%.2f\r\n", r.ax, r.ay, r.az, r.gx, r.gy, r.gz, r.mx, r.my, r.mz);
  return s;
}

std::string raw_float_stream() {
  std::string s;
  for (const Reading& r : readings())
    s += fmt("Raw: %.4f, %.4f, %.4f, %.4f, %.4f, %.4f, %.4f, %.4f, %.4f\r\n", r.ax, r.ay, r.az, r.gx * 57.29578,
             r.gy * 57.29578, r.gz * 57.29578, r.mx, r.my, r.mz);
  return s;
}

std::string csv_stream() {
  std::string s;
  for (const Reading& r : readings()) s += fmt("%.3f,%.3f,%.3f\n", r.mx, r.my, r.mz);
  return s;
}

std::string labelled_stream() {
  std::string s;
  for (const Reading& r : readings()) s += fmt("X: %.2f  Y: %.2f  Z: %.2f  uT\r\n", r.mx, r.my, r.mz);
  return s;
}

std::string vectornav_stream() {
  std::string s;
  for (const Reading& r : readings()) {
    const std::string p = fmt("VNYMR,%+08.3f,%+08.3f,%+08.3f,%+07.4f,%+07.4f,%+07.4f,%+07.3f,%+07.3f,%+07.3f,%+07.3f,%+07.3f,%+07.3f",
                              10.0 + r.gx, r.ax, r.ay, r.mx / 100, r.my / 100, r.mz / 100, r.ax, r.ay, -r.az, r.gx, r.gy, r.gz);
    s += fmt("$%s*%02X\r\n", p.c_str(), nmea_xor_checksum(p));
  }
  return s;
}

std::string shimmer_stream() {
  auto be = [](std::string& s, int v) {
    s += static_cast<char>((v >> 8) & 0xFF);
    s += static_cast<char>(v & 0xFF);
  };
  std::string s = std::string("\x02\x80\x02\x00\x00\x20\x00\x06\x01\x0A\x0B\x0C\x07\x09\x08", 15);
  int ticks = 0;
  for (const Reading& r : readings()) {
    s += '\0';
    s += static_cast<char>(ticks & 0xFF);
    s += static_cast<char>((ticks >> 8) & 0xFF);
    be(s, int(r.gx * 1000));
    be(s, int(r.gy * 1000));
    be(s, int(r.gz * 1000));
    be(s, int(r.mx * 11));
    be(s, int(r.mz * 9.8));
    be(s, int(r.my * 11));
    ticks = (ticks + 640) & 0xFFFF;
  }
  return s;
}

std::span<const std::uint8_t> as_bytes(const std::string& s) {
  return {reinterpret_cast<const std::uint8_t*>(s.data()), s.size()};
}

// Feeds the whole stream per iteration (as a replay would) or in serial-sized chunks.
void run_parser(benchmark::State& state, StreamParser& p, const std::string& stream, size_t chunk, int items) {
  ParseOutput out;
  out.samples.reserve(kLines);
  double t = 0;
  for (auto _ : state) {
    out.clear();
    if (chunk == 0) {
      p.feed(as_bytes(stream), t, out);
    } else {
      for (size_t i = 0; i < stream.size(); i += chunk)
        p.feed(as_bytes(stream).subspan(i, std::min(chunk, stream.size() - i)), t, out);
    }
    t += 1;
    benchmark::DoNotOptimize(out.samples.data());
  }
  if (out.samples.size() != static_cast<size_t>(kLines)) state.SkipWithError("not every line parsed");
  state.SetItemsProcessed(state.iterations() * items);
  state.SetBytesProcessed(state.iterations() * static_cast<int64_t>(stream.size()));
}

void BM_MotionCalRawInt(benchmark::State& state) {
  const std::string s = raw_int_stream();
  MotionCalParser p;
  run_parser(state, p, s, static_cast<size_t>(state.range(0)), kLines);
}
BENCHMARK(BM_MotionCalRawInt)->Arg(0)->Arg(64);

void BM_MotionCalRawFloat(benchmark::State& state) {
  const std::string s = raw_float_stream();
  MotionCalParser p;
  run_parser(state, p, s, 0, kLines);
}
BENCHMARK(BM_MotionCalRawFloat);

void BM_MotionCalUni(benchmark::State& state) {
  const std::string s = uni_stream();
  MotionCalParser p;
  run_parser(state, p, s, static_cast<size_t>(state.range(0)), kLines);
}
BENCHMARK(BM_MotionCalUni)->Arg(0)->Arg(64);

void BM_NumericCsv(benchmark::State& state) {
  const std::string s = csv_stream();
  NumericLineParser p;
  run_parser(state, p, s, 0, kLines);
}
BENCHMARK(BM_NumericCsv);

void BM_LabelledXyz(benchmark::State& state) {
  const std::string s = labelled_stream();
  LabelledXyzParser p;
  run_parser(state, p, s, 0, kLines);
}
BENCHMARK(BM_LabelledXyz);

void BM_VectorNavYmr(benchmark::State& state) {
  const std::string s = vectornav_stream();
  VectorNavParser p;
  run_parser(state, p, s, static_cast<size_t>(state.range(0)), kLines);
}
BENCHMARK(BM_VectorNavYmr)->Arg(0)->Arg(64);

void BM_Shimmer3Packets(benchmark::State& state) {
  const std::string s = shimmer_stream();
  Shimmer3Options o;
  Shimmer3Parser probe(o);
  ParseOutput first;
  probe.feed(as_bytes(s), 0.0, first);  // the inquiry at the front sets the layout for the copy below
  o.known_layout = probe.inquiry();
  Shimmer3Parser p(o);
  run_parser(state, p, s.substr(15), 0, kLines);
}
BENCHMARK(BM_Shimmer3Packets);

void BM_Thingy52Notifications(benchmark::State& state) {
  std::vector<std::string> notes;
  for (const Reading& r : readings()) {
    std::string n;
    for (double v : {r.ax * 104, r.ay * 104, r.az * 104, r.gx * 1833, r.gy * 1833, r.gz * 1833, r.mx * 16, r.my * 16, r.mz * 16}) {
      const int x = static_cast<int>(v);
      n += static_cast<char>(x & 0xFF);
      n += static_cast<char>((x >> 8) & 0xFF);
    }
    notes.push_back(n);
  }
  Thingy52RawDecoder d;
  ParseOutput out;
  out.samples.reserve(kLines);
  for (auto _ : state) {
    out.clear();
    for (const std::string& n : notes) d.feed(as_bytes(n), 0.0, out);
    benchmark::DoNotOptimize(out.samples.data());
  }
  state.SetItemsProcessed(state.iterations() * kLines);
}
BENCHMARK(BM_Thingy52Notifications);

// Baseline: the textbook parser. getline per line, prefix check, getline per comma-separated
// token, std::stod per token, the same unit conversion and the same RawSample out.
void baseline(benchmark::State& state, const std::string& stream, size_t prefix, bool counts) {
  std::vector<RawSample> out;
  out.reserve(kLines);
  for (auto _ : state) {
    out.clear();
    std::istringstream in(stream);
    std::string line;
    while (std::getline(in, line)) {
      if (!line.empty() && line.back() == '\r') line.pop_back();
      if (line.size() < prefix) continue;
      std::istringstream fields(line.substr(prefix));
      std::string tok;
      double v[9];
      int n = 0;
      try {
        while (n < 9 && std::getline(fields, tok, ',')) v[n++] = std::stod(tok);
      } catch (const std::exception&) {
        continue;
      }
      if (n != 9) continue;
      RawSample s;
      const double a = counts ? 9.8 / 8192 : 1.0, g = counts ? kRadPerDeg / 16 : 1.0, m = counts ? 0.1 : 1.0;
      s.accel = Vec3(v[0] * a, v[1] * a, v[2] * a);
      s.gyro = Vec3(v[3] * g, v[4] * g, v[5] * g);
      s.mag = Vec3(v[6] * m, v[7] * m, v[8] * m);
      out.push_back(s);
    }
    benchmark::DoNotOptimize(out.data());
  }
  if (out.size() != static_cast<size_t>(kLines)) state.SkipWithError("baseline did not parse every line");
  state.SetItemsProcessed(state.iterations() * kLines);
}

void BM_Baseline_IstreamStod_RawInt(benchmark::State& state) { baseline(state, raw_int_stream(), 4, true); }
BENCHMARK(BM_Baseline_IstreamStod_RawInt);
void BM_Baseline_IstreamStod_Uni(benchmark::State& state) { baseline(state, uni_stream(), 4, false); }
BENCHMARK(BM_Baseline_IstreamStod_Uni);

}  // namespace

BENCHMARK_MAIN();
