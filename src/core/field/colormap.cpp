// Viridis, as piecewise-linear interpolation between nine colours taken along the published map,
// and raster colouring with transparent no-data pixels.
#include "field/colormap.h"

#include <algorithm>
#include <cmath>

namespace lodestone {

namespace {
constexpr std::array<std::array<double, 3>, 9> kViridis = {{
    {68, 1, 84},    {72, 36, 117},  {59, 82, 139},  {44, 113, 142}, {33, 145, 140},
    {40, 174, 128}, {92, 200, 99},  {170, 220, 50}, {253, 231, 37},
}};
}  // namespace

Rgba viridis(double t, bool reversed) {
  if (!std::isfinite(t)) t = 0.0;
  t = std::clamp(t, 0.0, 1.0);
  if (reversed) t = 1.0 - t;
  const double pos = t * (kViridis.size() - 1);
  const size_t i = std::min(static_cast<size_t>(pos), kViridis.size() - 2);
  const double f = pos - static_cast<double>(i);
  Rgba c;
  auto mix = [&](int k) {
    return static_cast<std::uint8_t>(std::lround(kViridis[i][k] + f * (kViridis[i + 1][k] - kViridis[i][k])));
  };
  c.r = mix(0);
  c.g = mix(1);
  c.b = mix(2);
  return c;
}

std::vector<std::uint8_t> colorize(const Raster& r, double lo, double hi, bool reversed) {
  std::vector<std::uint8_t> out(static_cast<size_t>(r.width) * r.height * 4, 0);
  const double span = hi > lo ? hi - lo : 1.0;
  for (size_t i = 0; i < r.values.size(); ++i) {
    const float v = r.values[i];
    if (!std::isfinite(v)) continue;
    const Rgba c = viridis((v - lo) / span, reversed);
    out[4 * i] = c.r;
    out[4 * i + 1] = c.g;
    out[4 * i + 2] = c.b;
    out[4 * i + 3] = 255;
  }
  return out;
}

}  // namespace lodestone
