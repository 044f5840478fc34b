// libFuzzer target for the walk CSV reader with its column map, as `import --walk` and the replay
// source call it (parse_walk_columns on the --columns text, then parse_walk_csv; read_walk_csv is
// this after reading the file). The first byte picks the map: none (standard names or the
// detected Kok-Solin header), the Kok-Solin preset, a fixed custom map, or the input's own first
// line as the --columns text.
#include "io/walk_csv.h"
#include "io_fuzz_harness.h"

namespace {

using namespace lodestone;

void check_walk(const Walk& w, const WalkCsvOptions& o) {
  fuzz::check(w.poses.size() == w.samples.size(), "one pose per sample");
  fuzz::check(w.rooms.empty() || w.rooms.size() == w.samples.size(), "rooms empty or one per sample");
  for (std::size_t i = 0; i < w.samples.size(); ++i) {
    const RawSample& s = w.samples[i];
    fuzz::check(std::isfinite(s.t) && fuzz::finite(s.mag) && s.mag.norm() <= o.max_field_ut, "finite, plausible sample");
    fuzz::check(i == 0 || s.t >= w.samples[i - 1].t, "time in order");
    fuzz::check(std::isfinite(w.poses[i].x) && std::isfinite(w.poses[i].y), "finite pose");
    fuzz::check(!s.accel || fuzz::finite(*s.accel), "finite accel");
    fuzz::check(!s.gyro || fuzz::finite(*s.gyro), "finite gyro");
    fuzz::check(!s.orientation || fuzz::unit_quaternion(*s.orientation), "unit quaternion");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  std::string_view text = fuzz::text_of(data + 1, size - 1);
  std::optional<std::string_view> spec;
  switch (data[0] % 4) {
    case 0: break;
    case 1: spec = kKokSolinColumnSpec; break;
    case 2: spec = "t=time, x=px, y=py, mx=bx, my=by, mz=bz, qw=w, qx=i, qy=j, qz=k, room=where, mount_yaw_deg=-30"; break;
    default: {
      const std::size_t nl = text.find('\n');
      spec = text.substr(0, nl);
      text = nl == std::string_view::npos ? std::string_view() : text.substr(nl + 1);
    }
  }
  WalkCsvOptions options;
  options.name = "fuzz";
  if (spec) {
    const auto columns = fuzz::read_or_reject([&] { return parse_walk_columns(*spec); });
    if (!columns) return 0;
    fuzz::check(std::isfinite(columns->mount_yaw_deg), "finite mount yaw");
    options.columns = *columns;
  }
  const auto walk = fuzz::read_or_reject([&] { return parse_walk_csv(text, "fuzz.csv", options); });
  if (walk) check_walk(*walk, options);
  return 0;
}
