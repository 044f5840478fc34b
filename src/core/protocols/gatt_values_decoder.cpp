// The generic GATT value decoder. Values are assembled byte by byte, so the payload may be
// unaligned and the host may be of either byte order.
#include "protocols/gatt_values_decoder.h"

#include <bit>
#include <cmath>
#include <stdexcept>

#include "protocols/ble_uuids.h"

namespace lodestone {

std::size_t gatt_value_bytes(GattValueType t) {
  switch (t) {
    case GattValueType::Float32: return 4;
    case GattValueType::Int16: return 2;
    case GattValueType::Uint16: return 2;
    case GattValueType::Int32: return 4;
  }
  return 4;
}

GattValuesOptions science_journal_magnetometer_options() {
  GattValuesOptions o;
  o.service_uuid = std::string(ble::kScienceJournalService);
  o.characteristic_uuid = std::string(ble::kScienceJournalMagnetometer);
  return o;
}

namespace {

void check_index(const std::array<int, 3>& idx, int count) {
  for (int i : idx)
    if (i < 0 || i >= count)
      throw std::invalid_argument("GATT value index " + std::to_string(i) + " outside 0.." + std::to_string(count - 1));
}

double value_at(const std::uint8_t* p, GattValueType t) {
  switch (t) {
    case GattValueType::Float32: {
      const std::uint32_t bits = static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8) |
                                 (static_cast<std::uint32_t>(p[2]) << 16) | (static_cast<std::uint32_t>(p[3]) << 24);
      return std::bit_cast<float>(bits);
    }
    case GattValueType::Int16: return static_cast<std::int16_t>(p[0] | (p[1] << 8));
    case GattValueType::Uint16: return static_cast<std::uint16_t>(p[0] | (p[1] << 8));
    case GattValueType::Int32:
      return static_cast<std::int32_t>(static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8) |
                                       (static_cast<std::uint32_t>(p[2]) << 16) |
                                       (static_cast<std::uint32_t>(p[3]) << 24));
  }
  return 0.0;
}

}  // namespace

GattValuesDecoder::GattValuesDecoder(GattValuesOptions options) : options_(std::move(options)) {
  if (options_.count < 1 || options_.count > GattValuesOptions::kMaxValues)
    throw std::invalid_argument("GATT value count " + std::to_string(options_.count) + " outside 1.." +
                                std::to_string(GattValuesOptions::kMaxValues));
  check_index(options_.mag_index, options_.count);
  if (options_.accel_index) check_index(*options_.accel_index, options_.count);
  if (options_.gyro_index) check_index(*options_.gyro_index, options_.count);
  if (options_.mag_scale.unit == MagUnit::Counts && !(options_.mag_scale.counts_per_ut > 0.0))
    throw std::invalid_argument("GATT values: counts_per_ut must be positive");
}

void GattValuesDecoder::feed(std::span<const std::uint8_t> n, double t, ParseOutput& out) {
  const std::size_t size = gatt_value_bytes(options_.type);
  const std::size_t expected = size * static_cast<std::size_t>(options_.count);
  if (n.size() < expected) return stats_.reject(RejectReason::TruncatedPacket);
  if (n.size() > expected) return stats_.reject(RejectReason::OversizedPacket);
  auto vec = [&](const std::array<int, 3>& idx, double scale, Vec3& v) {
    for (int k = 0; k < 3; ++k) {
      const double x = value_at(n.data() + size * static_cast<std::size_t>(idx[static_cast<std::size_t>(k)]), options_.type);
      if (!std::isfinite(x)) return false;
      v[k] = x * scale;
    }
    return true;
  };
  RawSample s;
  s.t = t;
  bool finite = vec(options_.mag_index, options_.mag_scale.ut_per_unit(), s.mag);
  if (options_.accel_index) {
    Vec3 a;
    finite = vec(*options_.accel_index, options_.accel_to_ms2, a) && finite;
    s.accel = a;
  }
  if (options_.gyro_index) {
    Vec3 g;
    finite = vec(*options_.gyro_index, options_.gyro_to_rads, g) && finite;
    s.gyro = g;
  }
  if (!finite) return stats_.reject(RejectReason::NanOrInf);
  if (const auto bad = options_.limits.check(s)) return stats_.reject(*bad);
  out.samples.push_back(s);
  ++stats_.accepted;
}

}  // namespace lodestone
