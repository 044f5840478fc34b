// PNG signature and IHDR parsing (PNG spec, sections 5.2 and 11.2.2): the first chunk of every
// valid PNG is IHDR, so 24 bytes are enough for the size.
#include "io/png_info.h"

#include <algorithm>

namespace lodestone {

std::optional<ImageSize> png_size(const std::vector<std::uint8_t>& bytes) {
  static constexpr std::uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  // signature (8) + chunk length (4) + "IHDR" (4) + width (4) + height (4)
  if (bytes.size() < 24 || !std::equal(kSignature, kSignature + 8, bytes.begin())) return std::nullopt;
  const auto be32 = [&](std::size_t at) {
    return (std::uint32_t{bytes[at]} << 24) | (std::uint32_t{bytes[at + 1]} << 16) |
           (std::uint32_t{bytes[at + 2]} << 8) | std::uint32_t{bytes[at + 3]};
  };
  if (be32(8) != 13 || !std::equal(bytes.begin() + 12, bytes.begin() + 16, "IHDR")) return std::nullopt;
  const std::uint32_t w = be32(16), h = be32(20);
  // The spec limits both to 2^31 - 1; zero is invalid.
  if (w == 0 || h == 0 || w > 0x7fffffffu || h > 0x7fffffffu) return std::nullopt;
  return ImageSize{static_cast<int>(w), static_cast<int>(h)};
}

}  // namespace lodestone
