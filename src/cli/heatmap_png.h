// Renders a site's heatmap to an image file for the CLI: the raster in viridis, room outlines,
// a slash over grid cells without a fingerprint (as the paper's Figure 7), and a legend in uT.
#pragma once

#include <optional>
#include <string>

#include "field/field_raster.h"
#include "survey/project.h"

namespace lodestone::cli {

struct HeatmapOptions {
  Component component = Component::F;
  enum class Method { Cells, Idw, Gp } method = Method::Cells;
  bool show_sd = false;                 // with Gp: the map's sd instead of its mean
  std::optional<double> lo, hi;         // fixed colour range (uT); automatic when unset
  bool reversed = false;
  bool show_points = true;
  bool draw_plan = true;                // the site's scaled plan image under the map
  double pixels_per_metre = 40.0;
};

// Writes PNG (or any format Qt knows from the suffix). Throws std::runtime_error on failure.
void write_heatmap_image(const SiteData& site, const HeatmapOptions& options, const std::string& path);

// Creates the QGuiApplication that text rendering needs, on the offscreen platform when there is
// no display. Safe to call more than once.
void ensure_gui_application();
// Destroys the application ensure_gui_application() made (main() does, on every return path).
void shutdown_gui_application();

}  // namespace lodestone::cli
