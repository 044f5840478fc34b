// libFuzzer target for GattValuesDecoder: the first byte picks the value type, count and index
// map; the rest is a sequence of notifications.
#include "fuzz_harness.h"
#include "protocols/gatt_values_decoder.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace lodestone;
  if (size < 2) return 0;
  GattValuesOptions o;
  o.type = static_cast<GattValueType>(data[0] % 4);
  o.count = 3 + (data[0] >> 2) % 8;
  o.mag_index = {o.count - 1, 0, 1};
  if (data[0] & 0x80) o.accel_index = {std::array<int, 3>{0, 1, 2}};
  o.mag_scale = data[0] & 0x40 ? MagScale{MagUnit::Milligauss, 1.0} : MagScale{MagUnit::Counts, 0.01};
  return fuzz::fuzz_packets(data + 1, size - 1, [&] { return std::make_unique<GattValuesDecoder>(o); });
}
