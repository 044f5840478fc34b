// libFuzzer target for the fingerprint CSV reader (parse_fingerprint_csv: read_fingerprint_csv,
// which `import` and every verb taking a .csv use, is this after reading the file). What it reads
// must write back and read again to the very same fingerprints.
#include <sstream>

#include "io/fingerprint_csv.h"
#include "io_fuzz_harness.h"

namespace {

using namespace lodestone;

bool same_fingerprint(const Fingerprint& a, const Fingerprint& b) {
  if (!fuzz::same_value(a.position.x, b.position.x) || !fuzz::same_value(a.position.y, b.position.y) ||
      a.room != b.room || a.sample_count != b.sample_count || !fuzz::same_value(a.timestamp, b.timestamp) ||
      a.sensor_id != b.sensor_id || a.note != b.note)
    return false;
  for (std::size_t k = 0; k < a.mean.size(); ++k)
    if (!fuzz::same_value(a.mean[k], b.mean[k]) || !fuzz::same_value(a.stddev[k], b.stddev[k])) return false;
  return true;
}

void check_groups(const std::vector<SiteFingerprints>& groups) {
  for (const SiteFingerprints& g : groups)
    for (const Fingerprint& fp : g.fingerprints) {
      fuzz::check(std::isfinite(fp.position.x) && std::isfinite(fp.position.y), "finite position");
      fuzz::check(fp.sample_count >= 0, "n >= 0");
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto groups = fuzz::read_or_reject([&] { return parse_fingerprint_csv(fuzz::text_of(data, size), "fuzz.csv"); });
  if (!groups) return 0;
  check_groups(*groups);
  Project project;
  for (const SiteFingerprints& g : *groups) {
    SiteData& s = project.sites.emplace_back();
    s.site.name = g.site;
    s.fingerprints = g.fingerprints;
  }
  std::ostringstream out;
  write_fingerprint_csv(out, project);
  const std::vector<SiteFingerprints> again = parse_fingerprint_csv(out.str(), "written.csv");
  fuzz::check(again.size() == groups->size(), "round trip: same sites");
  for (std::size_t i = 0; i < groups->size(); ++i) {
    const SiteFingerprints &a = (*groups)[i], &b = again[i];
    fuzz::check(a.site == b.site, "round trip: site name");
    fuzz::check(a.fingerprints.size() == b.fingerprints.size(), "round trip: same rows");
    for (std::size_t k = 0; k < a.fingerprints.size(); ++k)
      fuzz::check(same_fingerprint(a.fingerprints[k], b.fingerprints[k]), "round trip: same values");
  }
  return 0;
}
