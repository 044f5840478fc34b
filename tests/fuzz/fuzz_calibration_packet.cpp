// libFuzzer target for the MotionCal calibration packet: a packet that parses must rebuild to
// exactly the same 68 bytes (the builder and the device-side check agree on every layout detail).
#include <algorithm>

#include "fuzz_harness.h"
#include "protocols/motioncal_calibration_packet.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace lodestone;
  const std::span<const std::uint8_t> in(data, size);
  const auto c = parse_motioncal_calibration_packet(in);
  if (!c) return 0;
  const auto rebuilt = build_motioncal_calibration_packet(*c);
  fuzz::check(std::equal(rebuilt.begin(), rebuilt.end(), in.begin(), in.end()), "build(parse(p)) == p");
  return 0;
}
