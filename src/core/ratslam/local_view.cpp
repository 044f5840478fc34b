// The replayed local view: ids come from the stream, and "created" marks the first sighting of an
// id, whatever order the ids arrive in (a stream need not number its templates sequentially).
#include "ratslam/local_view.h"

namespace lodestone {

TemplateStreamLocalView::TemplateStreamLocalView(std::vector<std::optional<StreamView>> views)
    : views_(std::move(views)) {}

std::optional<ViewOutput> TemplateStreamLocalView::on_sample(const ViewInput& in) {
  if (in.index >= views_.size() || !views_[in.index]) return std::nullopt;
  const StreamView& v = *views_[in.index];
  if (v.template_id >= seen_.size()) seen_.resize(v.template_id + 1, 0);
  ViewOutput out;
  out.template_id = v.template_id;
  out.rel_rad = v.rel_rad;
  out.created = !seen_[v.template_id];
  out.best_weight = out.created ? 0.0 : 1.0;
  if (out.created) {
    seen_[v.template_id] = 1;
    ++seen_count_;
  }
  return out;
}

}  // namespace lodestone
