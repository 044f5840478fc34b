// The survey grid of a site as the Survey page sees it: which cells a surveyor can stand in
// (centre in a room and outside every obstacle), snapping a click to its cell, and finding the
// fingerprint recorded in a cell. Shares the cell convention of unsurveyed_cells.h.
#pragma once

#include <compare>
#include <vector>

#include "survey/geometry.h"
#include "survey/project.h"

namespace lodestone {

// Column i, row j of the grid: cell [gx + i*c, gx + (i+1)*c) x [gy + j*c, gy + (j+1)*c).
struct CellIndex {
  long i = 0;
  long j = 0;
  friend auto operator<=>(const CellIndex&, const CellIndex&) = default;
};

CellIndex cell_index_of(const Site& site, const Point2& p);
Point2 cell_centre(const Site& site, const CellIndex& cell);

// Where the survey can happen: the rooms' outlines, else the scaled plan image, else the
// fingerprints (a site imported without a plan). Invalid when the site has none of these.
Bounds survey_extent(const SiteData& sd);

// Cells whose centre lies in a room (anywhere in survey_extent() for a site without rooms) and in
// no obstacle, row by row from the bottom. Empty for a grid size <= 0.
std::vector<CellIndex> reachable_cells(const SiteData& sd);
bool is_reachable(const SiteData& sd, const CellIndex& cell);

// Index of the fingerprint inside `cell` (the last one when several are), or -1.
int fingerprint_in_cell(const SiteData& sd, const CellIndex& cell);

}  // namespace lodestone
