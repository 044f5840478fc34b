// Image dimensions read straight from a PNG's IHDR chunk, so the core can scale an embedded floor
// plan without an image library.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

namespace lodestone {

struct ImageSize {
  int width = 0;
  int height = 0;
};

// Width and height of a PNG (signature + IHDR as the first chunk); nullopt if `bytes` is not one.
std::optional<ImageSize> png_size(const std::vector<std::uint8_t>& bytes);

}  // namespace lodestone
