// Spatial binning of walk samples into fingerprints.
#include "fingerprint/db_builder.h"

#include <cmath>
#include <map>
#include <stdexcept>

namespace lodestone {

std::vector<Fingerprint> bin_walks(const std::vector<const Walk*>& walks, const Site& site,
                                   const BinningParams& params) {
  if (!(params.cell_m > 0.0) || !std::isfinite(params.cell_m))
    throw std::invalid_argument("the cell size must be a positive number of metres");
  struct Cell {
    Fingerprint fp;
    double sx = 0, sy = 0;
    std::map<std::string, int> room_votes;
  };
  std::map<std::pair<long long, long long>, Cell> cells;
  for (const Walk* w : walks) {
    for (size_t i = 0; i < w->samples.size(); ++i) {
      const auto pos = w->position_of_sample(i);
      if (!pos || !w->samples[i].mag.allFinite()) continue;
      const auto key = std::make_pair(static_cast<long long>(std::floor(pos->x / params.cell_m)),
                                      static_cast<long long>(std::floor(pos->y / params.cell_m)));
      Cell& c = cells[key];
      c.fp.samples.push_back(w->samples[i]);
      c.sx += pos->x;
      c.sy += pos->y;
      if (w->rooms.size() == w->samples.size() && !w->rooms[i].empty()) ++c.room_votes[w->rooms[i]];
      if (c.fp.sensor_id.empty()) c.fp.sensor_id = w->sensor_id;
      c.fp.timestamp = std::max(c.fp.timestamp, w->samples[i].t);
    }
  }
  std::vector<Fingerprint> out;
  out.reserve(cells.size());
  for (auto& [key, c] : cells) {
    const size_t n = c.fp.samples.size();
    if (static_cast<int>(n) < params.min_samples) continue;
    c.fp.position = {c.sx / static_cast<double>(n), c.sy / static_cast<double>(n)};
    if (!c.room_votes.empty()) {
      int best = 0;
      for (const auto& [name, votes] : c.room_votes)
        if (votes > best) {
          best = votes;
          c.fp.room = name;
        }
    } else if (int r = site.room_at(c.fp.position); r >= 0) {
      c.fp.room = site.rooms[static_cast<size_t>(r)].name;
    }
    summarize_samples(c.fp);
    if (!params.keep_samples) c.fp.samples.clear();
    out.push_back(std::move(c.fp));
  }
  return out;
}

}  // namespace lodestone
