// libFuzzer target for the raw-log reader (parse_raw_log: read_raw_log, which `calibrate` and
// replay use, is this after reading the file), lenient and strict as the first byte picks. Every
// sample must be finite and plausible, and write back (format_raw_log_line) to the same values.
#include "io/raw_log.h"
#include "io_fuzz_harness.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace lodestone;
  if (size == 0) return 0;
  RawLogReadOptions options;
  options.strict = (data[0] & 1) != 0;
  const std::string_view text = fuzz::text_of(data + 1, size - 1);
  const auto log = fuzz::read_or_reject([&] { return parse_raw_log(text, "fuzz.log", options); });
  if (!log) return 0;
  fuzz::check(!options.strict || log->bad_lines.empty(), "strict reads skip nothing");
  std::string written = "t,mx,my,mz,ax,ay,az\n";
  for (std::size_t i = 0; i < log->samples.size(); ++i) {
    const RawSample& s = log->samples[i];
    fuzz::check(std::isfinite(s.t) && fuzz::finite(s.mag) && s.mag.norm() <= options.max_field_ut, "plausible sample");
    fuzz::check(i == 0 || s.t >= log->samples[i - 1].t, "time in order");
    fuzz::check((!s.accel || fuzz::finite(*s.accel)) && (!s.gyro || fuzz::finite(*s.gyro)), "finite accel, gyro");
    written += format_raw_log_line(s) + "\n";
  }
  for (std::size_t i = 1; i < log->bad_lines.size(); ++i)
    fuzz::check(log->bad_lines[i].line > log->bad_lines[i - 1].line, "bad lines in order");
  // The writer's format (t, mag, accel; no gyro) reads back bit for bit.
  const RawLog again = parse_raw_log(written, "written.log", RawLogReadOptions{.strict = true});
  fuzz::check(again.samples.size() == log->samples.size(), "round trip: same samples");
  for (std::size_t i = 0; i < again.samples.size(); ++i) {
    const RawSample &a = log->samples[i], &b = again.samples[i];
    fuzz::check(fuzz::same_bits(a.t, b.t) && fuzz::same_vec(a.mag, b.mag) && fuzz::same_vec(a.accel, b.accel),
                "round trip: same values");
  }
  return 0;
}
