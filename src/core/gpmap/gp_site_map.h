// A site's GP field map as the verbs and the GUI build it: the readings it is made from (the
// site's fingerprints, or its walks when it has too few fingerprints), the fit (or cached
// hyper-parameters), a hash of the inputs so a cache knows when to refit, and the walkable grid
// the map is evaluated on (survey plans, grid exports).
#pragma once

#include <cstdint>
#include <vector>

#include "gpmap/gp_fit.h"
#include "gpmap/gp_map.h"
#include "survey/project.h"

namespace lodestone {

// The site's fingerprints when at least 3 have component c, else its walks' readings at their
// ground-truth positions, one per 0.1 s.
GpInput gp_input_for_site(const SiteData& sd, Component c);

struct SiteGpMap {
  GpFit fit;        // with known hyper-parameters only fit.hyper is set (cv_points 0)
  GpFieldMap map;
};

// Fits the hyper-parameters to gp_input_for_site and builds the map; with `known` (cached
// hyper-parameters) the fit is skipped. Throws GpError for input validate_gp_input refuses.
SiteGpMap build_site_gp_map(const SiteData& sd, Component c, const GpHyper* known = nullptr);

// FNV-1a over everything the fit depends on (component, reading sd, groups, and each reading's
// position, value, known variance, group and time) plus a version constant that changes with the
// fit: equal inputs give equal hashes on every platform and build, so a cached fit is reused only
// for the readings it was made from.
std::uint64_t gp_input_hash(const GpInput& in);

// Centres of the grid cells of size `spacing` aligned to site.grid_origin that lie in the walkable
// area of a map (GpMapArea with the default raster parameters: in a room and outside obstacles, or
// without rooms within the IDW radius of a fingerprint with F). Row by row from the bottom.
// Throws std::invalid_argument for a spacing that is not positive or a grid too large.
std::vector<Point2> walkable_points(const Site& site, const std::vector<Fingerprint>& fps, double spacing);

// walkable_points of the site's fingerprints, or, for a site surveyed by walks only, of its walks'
// reading positions (so a site without rooms still has a surveyed area).
std::vector<Point2> site_walkable_points(const SiteData& sd, double spacing);

}  // namespace lodestone
