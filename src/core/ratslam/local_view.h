// The local view interface of RatSLAM: each step turns what the sensor sees into a view template
// id and a relative angle; plus a replay of precomputed ids to drive the back end on its own.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "field/raw_sample.h"

namespace lodestone {

// What a local view sees at one step.
struct ViewInput {
  std::size_t index = 0;              // step number, from 0
  double t = 0.0;                     // s
  const RawSample* sample = nullptr;  // the reading; nullptr when the source has none (a stream)
  double distance_m = 0.0;            // odometric path length travelled so far (sequence templates)
};

// The local view's answer for one step.
struct ViewOutput {
  std::size_t template_id = 0;
  double rel_rad = 0.0;     // robot heading minus the heading the template was seen with
  bool created = false;     // a new template (first sighting of the id)
  double best_weight = 0.0; // weight of the best candidate in [0, 1] (0 when there was none)
};

class LocalView {
 public:
  virtual ~LocalView() = default;
  // nullopt when this step gives no view (no reading, or not enough history for a sequence).
  virtual std::optional<ViewOutput> on_sample(const ViewInput& in) = 0;
  virtual std::size_t template_count() const = 0;
  virtual std::string name() const = 0;
};

// One entry of a precomputed stream.
struct StreamView {
  std::size_t template_id = 0;
  double rel_rad = 0.0;
};

// Replays ids computed elsewhere (a camera front end, a file, a benchmark); entry i answers step i.
class TemplateStreamLocalView : public LocalView {
 public:
  explicit TemplateStreamLocalView(std::vector<std::optional<StreamView>> views);
  std::optional<ViewOutput> on_sample(const ViewInput& in) override;
  std::size_t template_count() const override { return seen_count_; }
  std::string name() const override { return "stream"; }

 private:
  std::vector<std::optional<StreamView>> views_;
  std::vector<char> seen_;
  std::size_t seen_count_ = 0;
};

}  // namespace lodestone
