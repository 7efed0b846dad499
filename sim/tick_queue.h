// A FIFO queue of times in one growable power-of-two ring: the pending
// write and read times of a TimedFifo's occupancy accounting. std::deque did
// the same with a block map and an allocation per 64 entries; this is on
// the path of every push and pop.
#pragma once
#include <cstddef>
#include <vector>

#include "sim/time.h"

namespace edflow::sim {

class TickQueue {
 public:
  bool empty() const { return head_ == tail_; }
  size_t size() const { return tail_ - head_; }
  Tick front() const { return ring_[head_ & mask_]; }
  void pop_front() { ++head_; }
  // The pending times for a loop that keeps its position in a register:
  // time i from the front is data[(first + i) & mask].
  struct View {
    const Tick* data;
    size_t mask, first, size;
    Tick operator[](size_t i) const { return data[(first + i) & mask]; }
  };
  View view() const { return {ring_.data(), mask_, head_, size()}; }
  // Removes the n oldest times (n <= size()).
  void drop(size_t n) { head_ += n; }
  void push_back(Tick t) {
    if (size() == ring_.size()) grow();
    ring_[tail_++ & mask_] = t;
  }

 private:
  void grow() {
    std::vector<Tick> bigger(ring_.empty() ? 64 : ring_.size() * 2);
    const size_t n = size();
    for (size_t i = 0; i < n; ++i) bigger[i] = ring_[(head_ + i) & mask_];
    ring_.swap(bigger);
    mask_ = ring_.size() - 1;
    head_ = 0;
    tail_ = n;
  }
  std::vector<Tick> ring_;
  size_t mask_ = 0;
  size_t head_ = 0, tail_ = 0;  // running indices; the slot is index & mask_
};

}  // namespace edflow::sim
