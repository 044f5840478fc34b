// Tables IX-XI: leave-one-out / include-self over a database, and route evaluation over a walk.
#include "fingerprint/evaluation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace lodestone {

std::string_view protocol_key(Protocol p) { return p == Protocol::LeaveOneOut ? "loo" : "include-self"; }

std::optional<Protocol> protocol_from_key(std::string_view key) {
  if (key == "loo") return Protocol::LeaveOneOut;
  if (key == "include-self") return Protocol::IncludeSelf;
  return std::nullopt;
}

namespace {
// Linear interpolation between order statistics (the "type 7" quantile of R and NumPy).
double quantile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return 0.0;
  const double pos = q * static_cast<double>(sorted.size() - 1);
  const size_t lo = static_cast<size_t>(std::floor(pos));
  const size_t hi = std::min(lo + 1, sorted.size() - 1);
  const double f = pos - static_cast<double>(lo);
  return sorted[lo] + f * (sorted[hi] - sorted[lo]);
}
}  // namespace

std::vector<double> EvaluationResult::sorted_errors() const {
  std::vector<double> s = errors_m;
  std::sort(s.begin(), s.end());
  return s;
}

ErrorSummary summarize_errors(const std::vector<double>& errors, const std::vector<char>* room_correct) {
  ErrorSummary s;
  s.n = errors.size();
  if (errors.empty()) return s;
  std::vector<double> sorted = errors;
  std::sort(sorted.begin(), sorted.end());
  double sum = 0;
  size_t within = 0;
  for (double e : sorted) {
    sum += e;
    if (e <= 1.0) ++within;
  }
  s.mean_m = sum / static_cast<double>(s.n);
  s.median_m = quantile(sorted, 0.5);
  s.p90_m = quantile(sorted, 0.9);
  s.min_m = sorted.front();
  s.max_m = sorted.back();
  s.within_1m_pct = 100.0 * static_cast<double>(within) / static_cast<double>(s.n);
  if (room_correct && room_correct->size() == errors.size()) {
    size_t ok = 0;
    for (char c : *room_correct) ok += c ? 1 : 0;
    s.room_pct = 100.0 * static_cast<double>(ok) / static_cast<double>(s.n);
  }
  return s;
}

EvaluationResult evaluate_fingerprints(const FingerprintDb& db, const LocalizerParams& params,
                                       Protocol protocol, bool room_known) {
  if (db.empty()) throw std::invalid_argument("the fingerprint database is empty");
  if (protocol == Protocol::LeaveOneOut && db.size() < 2)
    throw std::invalid_argument("leave-one-out needs at least two fingerprints");
  const bool rooms = db.has_rooms();
  if (room_known && !rooms) throw std::invalid_argument("room known: the fingerprints have no rooms");
  Localizer loc(db, params);
  EvaluationResult r;
  r.params = params;
  r.protocol = protocol;
  r.room_known = room_known;
  const size_t n = db.size();
  r.errors_m.reserve(n);
  ComponentValues z{};
  for (size_t i = 0; i < n; ++i) {
    for (int k = 0; k < kComponentCount; ++k) z[k] = db.value(i, static_cast<Component>(k));
    const std::optional<size_t> exclude =
        protocol == Protocol::LeaveOneOut ? std::optional<size_t>(i) : std::nullopt;
    const int room = room_known ? db.room(i) : -1;
    Estimate e;
    try {
      e = loc.locate(z, exclude, room);
    } catch (const std::invalid_argument&) {
      // Alone in its room under leave-one-out: no candidate. Fall back to the whole database, as a
      // user would when the room has a single cell, and keep the test point counted.
      e = loc.locate(z, exclude, -1);
    }
    const Point2 truth = db.position(i);
    r.truth.push_back(truth);
    r.estimates.push_back(e.position);
    r.errors_m.push_back(distance(truth, e.position));
    if (rooms) r.room_correct.push_back(db.room(i) >= 0 && db.room_of(e.position) == db.room(i));
  }
  r.summary = summarize_errors(r.errors_m, rooms ? &r.room_correct : nullptr);
  return r;
}

EvaluationResult evaluate_route(const FingerprintDb& db, const LocalizerParams& params, const Walk& walk,
                                const Site& site, const RouteOptions& options) {
  if (db.empty()) throw std::invalid_argument("the fingerprint database is empty");
  Localizer loc(db, params);
  EvaluationResult r;
  r.params = params;
  r.room_known = options.room_known;
  const bool rooms = db.has_rooms();
  if (options.room_known && !rooms) throw std::invalid_argument("room known: the fingerprints have no rooms");
  double next_t = -std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < walk.samples.size(); ++i) {
    const RawSample& s = walk.samples[i];
    if (s.t < next_t) continue;
    const std::optional<Point2> truth = walk.position_of_sample(i);
    if (!truth) continue;
    if (options.every_s > 0) next_t = s.t + options.every_s;
    // The true room: the walk's own label when it has one, else the site polygons, else the room
    // of the nearest fingerprint.
    int true_room = -1;
    if (walk.rooms.size() == walk.samples.size() && !walk.rooms[i].empty()) {
      const auto& names = db.room_names();
      auto it = std::find(names.begin(), names.end(), walk.rooms[i]);
      if (it != names.end()) true_room = static_cast<int>(it - names.begin());
    }
    if (true_room < 0) true_room = site.room_at(*truth);
    if (true_room < 0 && rooms) true_room = db.room_of(*truth);
    const ComponentValues z = s.components();
    Estimate e;
    bool has_components = true;
    for (Component c : loc.model().components()) has_components = has_components && std::isfinite(value(z, c));
    if (!has_components) continue;  // e.g. no gravity for H/Z at this sample: not a query
    try {
      e = loc.locate(z, std::nullopt, options.room_known ? true_room : -1);
    } catch (const std::invalid_argument&) {
      e = loc.locate(z, std::nullopt, -1);  // the true room has no fingerprint: search globally
    }
    r.truth.push_back(*truth);
    r.estimates.push_back(e.position);
    r.errors_m.push_back(distance(*truth, e.position));
    if (rooms) r.room_correct.push_back(true_room >= 0 && db.room_of(e.position) == true_room);
  }
  if (r.errors_m.empty())
    throw std::invalid_argument("the walk has no samples with ground truth and the chosen components");
  r.summary = summarize_errors(r.errors_m, rooms ? &r.room_correct : nullptr);
  return r;
}

}  // namespace lodestone
