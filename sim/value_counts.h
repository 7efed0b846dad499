// Exact counts per distinct value: what makes a Distribution's percentiles
// and histogram exact (sim/stats.h). Every PE and link samples its II and
// latency here on every item, so this is on the simulator's hot path.
//
// ValueCounts is the simple definition: one open-addressing table. On a
// full platform run its slots were the single most missed load (~60 such
// tables, each a few thousand slots, touched at random), so
// GridValueCounts puts the common case in front of it: II and latency
// samples are tick values that are mostly small multiples of one step (a
// clock period, a link's byte time), and those are counted in a dense
// array indexed by the multiple, which stays in cache. The rest (a starved
// PE's II follows the input gaps) goes to the table. Both give the same
// counts; tests/sim/test_value_counts.cpp checks it.
#pragma once
#include <algorithm>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <numeric>
#include <vector>

namespace edflow::sim {

// Count per distinct value in one array of 16-byte slots (count 0 = empty),
// linear probing, power-of-two size, at most 3/4 full.
class ValueCounts {
 public:
  // Adds n >= 1 samples of v; returns its count (valid until the next new
  // value, which may move the table).
  uint64_t* add(uint64_t v, uint64_t n = 1) {
    if ((size_ + 1) * 4 > slots_.size() * 3) grow();
    Slot* s = find_slot(v);
    if (s->count == 0) {
      s->value = v;
      ++size_;
    }
    s->count += n;
    return &s->count;
  }
  size_t size() const { return size_; }
  // Calls f(value, count) for every value seen, in no particular order.
  template <class F>
  void for_each(F&& f) const {
    for (auto& s : slots_)
      if (s.count) f(s.value, s.count);
  }
  void clear() {
    slots_.clear();
    size_ = 0;
  }

 private:
  struct Slot {
    uint64_t value = 0;
    uint64_t count = 0;
  };
  Slot* find_slot(uint64_t v) {
    const size_t mask = slots_.size() - 1;
    // Fibonacci hashing: tick values are multiples of a clock period, so
    // their low bits alone would collide.
    size_t i = static_cast<size_t>((v * 0x9E3779B97F4A7C15ull) >> 32) & mask;
    while (slots_[i].count && slots_[i].value != v) i = (i + 1) & mask;
    return &slots_[i];
  }
  void grow() {
    std::vector<Slot> old(slots_.empty() ? 16 : slots_.size() * 2);
    old.swap(slots_);
    for (auto& s : old)
      if (s.count) *find_slot(s.value) = s;
  }
  std::vector<Slot> slots_;
  size_t size_ = 0;
};

// The same counts, with the values k * step (k < kDenseSlots) in a dense
// array. The step is learnt, as the greatest common divisor of the first
// kLearnValues distinct values (until then everything is in the table): a
// PE's II in ticks is a multiple of its clock period, a link's of its byte
// time. A value off the grid or beyond it still goes to the table, so a
// step learnt too coarse costs only speed, never exactness; and once
// kLearnValues further distinct values below the array's end have missed
// the grid, the step is refined to their common divisor (it only shrinks,
// so this happens a few times at most). A distribution with fewer distinct
// values learns once they have cost kLearnLookups table lookups (values
// taking turns, such as the output packer's per-word latency of 1-4
// cycles: the table is small, but a lookup is a hash and a probe loop
// against the array's mask and multiply).
class GridValueCounts {
 public:
  static constexpr size_t kDenseSlots = 1024;
  static constexpr size_t kLearnValues = 16;
  static constexpr size_t kLearnLookups = 4096;

  void add(uint64_t v) {
    if (!add_fast(v)) [[unlikely]] add_slow(v);
  }
  // add() in two halves, for a caller that keeps the slow one off its hot
  // path (Pe::retire_after): add_fast counts v if it is on the grid or
  // repeats the last value counted in the table; else it counts nothing
  // and returns false, and add_slow(v) must count it.
  bool add_fast(uint64_t v) {
    // v is on the grid iff rotr(v * inverse, shift) <= UINT64_MAX / step,
    // with step = odd << shift and inverse the odd part's inverse mod 2^64;
    // the rotation is then v / step exactly (Hacker's Delight 10-17, the
    // test for zero remainder by a constant: v's low `shift` bits, nonzero
    // off the grid, come out on top). UINT64_MAX / step >= kDenseSlots
    // (set_step makes no array otherwise), so any k < dense_size_ is a
    // quotient. One multiply, rotate and compare against a field: the
    // separate low-bits test and dense_.size() (two loads, a subtract and a
    // shift) were ~4 of ~11 instructions per sample. Before the step is
    // learnt dense_size_ is 0 and every value misses.
    const uint64_t k = std::rotr(v * inverse_, static_cast<int>(shift_));
    if (k < dense_size_) {
      ++dense_[k];
      return true;
    }
    if (v == last_value_ && last_count_) {
      ++*last_count_;  // runs of one value skip the lookup
      return true;
    }
    return false;
  }
  // Out of line: inlined, the table's probe loop and growth made every
  // sampling PE's item loop save and restore registers.
  [[gnu::noinline]] void add_slow(uint64_t v) {
    const size_t known = sparse_.size();
    last_value_ = v;
    last_count_ = sparse_.add(v);
    if (sparse_.size() == known) {  // not a new value
      if (step_ == 0 && ++lookups_ >= kLearnLookups) learn();
      return;
    }
    if (step_ == 0 ? sparse_.size() >= kLearnValues : v < dense_end_ && ++off_grid_ >= kLearnValues)
      learn();
  }

  uint64_t step() const { return step_; }
  size_t size() const {
    size_t n = sparse_.size();
    for (uint64_t c : dense_) n += c != 0;
    return n;
  }
  template <class F>
  void for_each(F&& f) const {
    for (size_t k = 0; k < dense_.size(); ++k)
      if (dense_[k]) f(k * step_, dense_[k]);
    sparse_.for_each(f);
  }
  // The number of values counted, each as often as it was added.
  uint64_t total() const {
    uint64_t n = 0;
    for_each([&](uint64_t, uint64_t c) { n += c; });
    return n;
  }
  // The least and the greatest value counted (0 if none).
  uint64_t min() const {
    uint64_t m = UINT64_MAX;
    bool any = false;  // one walk: size() would walk the array again
    for_each([&](uint64_t v, uint64_t) {
      m = std::min(m, v);
      any = true;
    });
    return any ? m : 0;
  }
  uint64_t max() const {
    uint64_t m = 0;
    for_each([&](uint64_t v, uint64_t) { m = std::max(m, v); });
    return m;
  }

 private:
  // Sets the step to the common divisor of the current one and of the
  // table's values below the array's end (all of them the first time),
  // and redistributes every count.
  void learn() {
    uint64_t g = step_;
    sparse_.for_each([&](uint64_t v, uint64_t) {
      if (step_ == 0 || v < dense_end_) g = std::gcd(g, v);
    });
    if (g == 0) g = 1;
    const uint64_t old_step = step_;
    std::vector<uint64_t> old_dense;
    old_dense.swap(dense_);
    ValueCounts old_sparse = std::move(sparse_);
    sparse_.clear();
    set_step(g);
    auto put = [&](uint64_t v, uint64_t n) {
      if (v % step_ == 0 && v / step_ < dense_.size()) dense_[v / step_] += n;
      else sparse_.add(v, n);
    };
    for (size_t k = 0; k < old_dense.size(); ++k)
      if (old_dense[k]) put(k * old_step, old_dense[k]);
    old_sparse.for_each(put);
    off_grid_ = 0;
    last_count_ = nullptr;
  }

  void set_step(uint64_t step) {
    step_ = step;
    shift_ = static_cast<unsigned>(std::countr_zero(step_));
    const uint64_t odd = step_ >> shift_;
    uint64_t inv = odd;  // Newton's iteration: 3, 6, 12, 24, 48, 96 correct bits
    for (int i = 0; i < 5; ++i) inv *= 2 - odd * inv;
    inverse_ = inv;
    if (step_ > UINT64_MAX / kDenseSlots) {
      dense_end_ = UINT64_MAX;  // no array fits the exactness bound: all in the table
      dense_size_ = 0;
      return;
    }
    dense_.assign(kDenseSlots, 0);
    dense_size_ = kDenseSlots;
    dense_end_ = step_ * kDenseSlots;
  }

  std::vector<uint64_t> dense_;
  uint64_t dense_size_ = 0;  // dense_.size(), kept where add() reads it
  unsigned shift_ = 0;
  uint64_t inverse_ = 1;
  uint64_t step_ = 0;       // 0: not learnt yet
  uint64_t dense_end_ = 0;  // step_ * kDenseSlots: values below it belong in the array
  size_t off_grid_ = 0;     // new values below dense_end_ in the table since the last learn()
  size_t lookups_ = 0;      // lookups of known values in the table before the first learn()
  ValueCounts sparse_;
  uint64_t last_value_ = 0;
  uint64_t* last_count_ = nullptr;  // into sparse_; reset when it is rebuilt
};

}  // namespace edflow::sim
