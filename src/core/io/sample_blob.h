// Compact binary encodings stored as BLOBs in the project file: a raw-sample stream (tens of
// thousands of samples per walk load in milliseconds) and a list of 2-D points (per-sample poses).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "field/raw_sample.h"
#include "survey/geometry.h"

namespace lodestone {

// Sample stream, little-endian IEEE-754 doubles:
//   "LSS1" | uint32 count | per sample: uint8 flags (1 accel, 2 gyro, 4 orientation),
//   t, mag x y z, [accel x y z], [gyro x y z], [quaternion w x y z]
// Values are stored bit for bit (NaN and an unnormalized quaternion survive unchanged).
std::vector<std::uint8_t> encode_samples(const std::vector<RawSample>& samples);
// Throws IoError Corrupt "<what>: ..." when the bytes are not a valid stream.
std::vector<RawSample> decode_samples(const std::uint8_t* data, std::size_t size, std::string_view what);

// Point list: "LSP1" | uint32 count | count * (x, y) doubles.
std::vector<std::uint8_t> encode_points(const std::vector<Point2>& points);
std::vector<Point2> decode_points(const std::uint8_t* data, std::size_t size, std::string_view what);

}  // namespace lodestone
