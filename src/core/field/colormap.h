// Perceptual colour maps for heatmaps: viridis (the default), sampled from its published control
// points, and mapping of a raster into RGBA8 pixels with a value range.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "field/field_raster.h"

namespace lodestone {

struct Rgba {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
};

// t in [0,1] (clamped); reversed flips the map.
Rgba viridis(double t, bool reversed = false);

// RGBA8 row-major pixels (row 0 at top), NaN -> fully transparent.
std::vector<std::uint8_t> colorize(const Raster& r, double lo, double hi, bool reversed = false);

}  // namespace lodestone
