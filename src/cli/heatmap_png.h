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
  // Output size. width_px wide (a screen's width by default), the text, legend, scale bar and
  // margins growing with it so a map of a large floor stays readable when shown whole; or, with
  // native, one output pixel per plan pixel (the plan's resolution; needs a scaled plan).
  int width_px = 1600;
  bool native = false;
};

// The map's scale (output pixels per metre) for a site `site_width_m` wide; throws
// std::runtime_error for native without a scaled plan or a width too small for the frame.
double heatmap_pixels_per_metre(const SiteData& site, const HeatmapOptions& options, double site_width_m);

// Writes PNG (or any format Qt knows from the suffix). Throws std::runtime_error on failure.
void write_heatmap_image(const SiteData& site, const HeatmapOptions& options, const std::string& path);

// Creates the QGuiApplication that text rendering needs, on the offscreen platform when there is
// no display. Safe to call more than once.
void ensure_gui_application();
// Destroys the application ensure_gui_application() made (main() does, on every return path).
void shutdown_gui_application();

}  // namespace lodestone::cli
