// PointRing: a fixed-capacity ring of positions for the live trails, so a session of hours keeps a
// constant memory and copy cost; the oldest point is overwritten first.
#pragma once

#include <vector>

#include <QList>
#include <QPointF>

namespace lodestone::models {

class PointRing {
 public:
  explicit PointRing(int capacity = 300) : capacity_(capacity < 1 ? 1 : capacity) {}
  void push(const QPointF& p) {
    if (static_cast<int>(items_.size()) < capacity_) {
      items_.push_back(p);
      return;
    }
    items_[head_] = p;
    head_ = (head_ + 1) % items_.size();
  }
  QList<QPointF> toList() const {  // oldest first
    QList<QPointF> out;
    out.reserve(static_cast<qsizetype>(items_.size()));
    for (size_t i = 0; i < items_.size(); ++i) out << items_[(head_ + i) % items_.size()];
    return out;
  }
  bool empty() const { return items_.empty(); }
  int capacity() const { return capacity_; }

 private:
  std::vector<QPointF> items_;
  size_t head_ = 0;
  int capacity_;
};

}  // namespace lodestone::models
