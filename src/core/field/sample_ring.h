// SampleRing: a fixed-capacity ring of the most recent samples for live views and diagnostics, so a
// session of hours at 200 Hz keeps constant memory and constant work per sample; the oldest sample
// is overwritten first.
#pragma once

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "field/raw_sample.h"

namespace lodestone {

template <typename T>
class RingBuffer {
 public:
  explicit RingBuffer(std::size_t capacity) : capacity_(capacity == 0 ? 1 : capacity) {
    items_.reserve(capacity_);
  }

  void push(const T& item) {
    ++pushed_;
    if (items_.size() < capacity_) {
      items_.push_back(item);
      return;
    }
    items_[head_] = item;
    head_ = (head_ + 1) % capacity_;
  }
  void clear() {
    items_.clear();
    head_ = 0;
  }

  std::size_t size() const { return items_.size(); }
  std::size_t capacity() const { return capacity_; }
  bool empty() const { return items_.empty(); }
  bool full() const { return items_.size() == capacity_; }
  // Everything ever pushed (clear() keeps it): with size() it tells how many were overwritten.
  std::uint64_t pushed() const { return pushed_; }

  // i = 0 is the oldest item held, size() - 1 the newest.
  const T& operator[](std::size_t i) const { return items_[(head_ + i) % items_.size()]; }
  const T& at(std::size_t i) const {
    if (i >= items_.size()) throw std::out_of_range("RingBuffer::at");
    return (*this)[i];
  }
  const T& newest() const { return at(items_.size() - 1); }
  const T& oldest() const { return at(0); }

 private:
  std::vector<T> items_;
  std::size_t capacity_;
  std::size_t head_ = 0;  // index of the oldest item once full
  std::uint64_t pushed_ = 0;
};

using SampleRing = RingBuffer<RawSample>;

}  // namespace lodestone
