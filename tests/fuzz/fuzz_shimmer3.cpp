// libFuzzer target for Shimmer3Parser, with and without a layout known in advance, and with 2- or
// 3-byte timestamps (the first byte picks), so data packets are reachable without an inquiry.
#include "fuzz_harness.h"
#include "protocols/shimmer3_parser.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace lodestone;
  if (size < 2) return 0;
  Shimmer3Options o;
  o.timestamp_bytes = data[0] & 1 ? 3 : 2;
  if (data[0] & 2) o.known_layout = Shimmer3Inquiry{640, {0, 0, 0x20, 0}, 1, {0x0A, 0x0B, 0x0C, 0x07, 0x09, 0x08}};
  o.use_device_calibration = (data[0] & 4) == 0;
  return fuzz::fuzz_stream(data + 1, size - 1, [&] { return std::make_unique<Shimmer3Parser>(o); });
}
