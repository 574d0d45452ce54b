#pragma once

// A min-priority queue of (cost, item) for Dijkstra-like explorations. Buckets while the
// costs stay small (unit-cost tasks: the usual case), a binary heap beyond that.

#include <cstdint>
#include <queue>
#include <utility>
#include <vector>

namespace nesy::planner {

template <class Item>
class CostQueue {
 public:
  static constexpr std::int64_t kMaxBucket = 1 << 16;

  void push(std::int64_t cost, Item item) {
    ++size_;
    if (cost >= kMaxBucket || heap_mode_) {
      if (!heap_mode_) spill_to_heap();
      heap_.emplace(cost, item);
      return;
    }
    const auto c = static_cast<std::size_t>(cost);
    if (c >= buckets_.size()) buckets_.resize(c + 1);
    buckets_[c].push_back(item);
    if (c < current_) current_ = c;
  }

  [[nodiscard]] bool empty() const { return size_ == 0; }

  std::pair<std::int64_t, Item> pop() {
    --size_;
    if (heap_mode_) {
      auto top = heap_.top();
      heap_.pop();
      return top;
    }
    while (buckets_[current_].empty()) ++current_;
    Item item = buckets_[current_].back();
    buckets_[current_].pop_back();
    return {static_cast<std::int64_t>(current_), item};
  }

  void clear() {
    for (auto& b : buckets_) b.clear();
    current_ = 0;
    size_ = 0;
    heap_ = {};
    heap_mode_ = false;
  }

 private:
  void spill_to_heap() {
    heap_mode_ = true;
    for (std::size_t c = 0; c < buckets_.size(); ++c) {
      for (const Item& i : buckets_[c]) heap_.emplace(static_cast<std::int64_t>(c), i);
      buckets_[c].clear();
    }
  }

  using Entry = std::pair<std::int64_t, Item>;
  std::vector<std::vector<Item>> buckets_;
  std::size_t current_ = 0;
  std::size_t size_ = 0;
  bool heap_mode_ = false;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap_;
};

}  // namespace nesy::planner
