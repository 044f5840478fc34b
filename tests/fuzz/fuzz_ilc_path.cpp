// libFuzzer target for one Indoor Location Competition path file (parse_ilc_path: read_ilc_path,
// which `import --walk x.txt` and the walk verbs use, is this after reading the file).
#include "io/ilc_import.h"
#include "io_fuzz_harness.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace lodestone;
  IlcPathInfo info;
  const auto walk = fuzz::read_or_reject([&] { return parse_ilc_path(fuzz::text_of(data, size), "fuzz.txt", "fuzz", &info); });
  if (!walk) return 0;
  fuzz::check(walk->samples.size() == info.magnetic && walk->waypoints.size() == info.waypoints, "counts match");
  for (std::size_t i = 0; i < walk->samples.size(); ++i) {
    const RawSample& s = walk->samples[i];
    fuzz::check(std::isfinite(s.t) && fuzz::finite(s.mag), "finite sample");
    fuzz::check(i == 0 || s.t >= walk->samples[i - 1].t, "samples in time order");
    fuzz::check(!s.orientation || fuzz::unit_quaternion(*s.orientation), "unit quaternion");
  }
  for (std::size_t i = 1; i < walk->waypoints.size(); ++i)
    fuzz::check(walk->waypoints[i].t >= walk->waypoints[i - 1].t, "waypoints in time order");
  return 0;
}
