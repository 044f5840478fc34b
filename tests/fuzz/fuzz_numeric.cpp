// libFuzzer target for NumericLineParser with a column map and unit that vary with the input: the
// first byte picks them, so explicit separators and accel/gyro columns are exercised too.
#include "fuzz_harness.h"
#include "protocols/numeric_line_parser.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace lodestone;
  if (size < 2) return 0;
  const std::uint8_t cfg = data[0];
  NumericLineOptions o;
  o.separator = static_cast<FieldSeparator>(cfg % 5);
  o.mag_columns = {cfg & 0x08 ? 3 : 0, 1, 2};
  if (cfg & 0x10) o.accel_columns = {std::array<int, 3>{4, 5, 6}};
  if (cfg & 0x20) o.gyro_columns = {std::array<int, 3>{7, 8, 63}};
  o.mag_scale = cfg & 0x40 ? MagScale{MagUnit::Gauss, 1.0} : MagScale{MagUnit::Counts, 0.25};
  return fuzz::fuzz_stream(data + 1, size - 1, [&] { return std::make_unique<NumericLineParser>(o); });
}
