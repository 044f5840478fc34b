// libFuzzer target for a whole competition floor folder through parse_ilc_floor, the in-memory
// twin of import_ilc_floor (`import --ilc DIR`, the walk verbs given a folder): same steps, same
// checks, same order, without a temp folder per input. Input: a flags byte (1: a floor image
// whose IHDR width and height are the next 8 bytes; 2 with 1: those 24 bytes taken raw as the
// image instead), then floor_info.json and the path files, separated by NUL bytes.
#include "io/ilc_import.h"
#include "io_fuzz_harness.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace lodestone;
  if (size == 0) return 0;
  const std::uint8_t flags = data[0];
  std::size_t at = 1;
  std::optional<std::vector<std::uint8_t>> image;
  if (flags & 1) {
    if (flags & 2) {
      const std::size_t n = std::min<std::size_t>(24, size - at);
      image.emplace(data + at, data + at + n);
      at += n;
    } else {
      static constexpr std::uint8_t kHead[16] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n', 0, 0, 0, 13, 'I', 'H', 'D', 'R'};
      image.emplace(kHead, kHead + 16);
      for (int i = 0; i < 8; ++i) image->push_back(at < size ? data[at++] : 0);
    }
  }
  std::string_view rest = fuzz::text_of(data + at, size - at);
  const std::size_t nul = rest.find('\0');
  const std::string_view json = rest.substr(0, nul);
  rest = nul == std::string_view::npos ? std::string_view() : rest.substr(nul + 1);
  std::vector<IlcPathText> paths;
  while (!rest.empty() && paths.size() < 8) {
    const std::size_t end = rest.find('\0');
    paths.push_back(IlcPathText{"path" + std::to_string(paths.size()), std::string(rest.substr(0, end))});
    rest = end == std::string_view::npos ? std::string_view() : rest.substr(end + 1);
  }
  const auto site = fuzz::read_or_reject([&] { return parse_ilc_floor(json, image, paths, "F8"); });
  if (!site) return 0;
  fuzz::check(site->walks.size() == paths.size(), "one walk per path file");
  fuzz::check(!site->site.name.empty(), "a site name");
  if (image) {
    const FloorPlan& plan = site->site.plan;
    fuzz::check(plan.width_px > 0 && plan.height_px > 0, "plan size");
    fuzz::check(std::isfinite(plan.metres_per_pixel) && plan.metres_per_pixel > 0, "finite positive plan scale");
  }
  return 0;
}
