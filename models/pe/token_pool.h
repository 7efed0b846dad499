// Tokens by handle: the per-event records that travel through the EDFLOW
// PEs (EdflowToken, ~330 B) and the matched events' pixel patches
// (ref::MatchPatch, 2.8 KB) live in a pool, and the FIFOs between the PEs
// carry an 8-byte handle. A hop moves a pointer where it used to copy the
// whole record into the FIFO slot and out of it again. The token is the
// model's record of one event (what the HLS streams carry and each stage's
// results), not a bus word: how it is stored changes no timing and no
// result.
//
// A handle owns its item alone (move-only, like unique_ptr): an item is in
// at most one FIFO entry or PE at a time. Destroying the handle puts the
// item back on the pool's free list, so a pool holds as many items as were
// ever in flight at once (the pipeline's FIFO depths bound it) and a run
// allocates only while that number grows.
//
// The storage outlives the Pool object until the last handle is gone: the
// platform's FIFOs, PEs and pools may be destroyed in any order, and a
// handle left on a SystemC thread's stack at the end of a run stays valid.
#pragma once
#include <cstddef>
#include <memory>
#include <utility>
#include <vector>

namespace edflow::pe {

template <class T>
class Pool {
  struct Arena;
  struct Node {
    T item{};
    Arena* arena = nullptr;
    Node* next_free = nullptr;
  };
  struct Arena {
    std::vector<std::unique_ptr<Node[]>> chunks;
    Node* free = nullptr;
    size_t capacity = 0;
    size_t live = 0;
    bool orphaned = false;  // the Pool is gone: the last release frees the storage

    Node* take() {
      if (!free) grow();
      Node* n = free;
      free = n->next_free;
      ++live;
      return n;
    }
    void give_back(Node* n) {
      n->next_free = free;
      free = n;
      if (--live == 0 && orphaned) delete this;
    }
    void grow() {
      // Doubling chunks: a few allocations per run, stable addresses.
      const size_t n = capacity == 0 ? kFirstChunk : capacity;
      chunks.push_back(std::make_unique<Node[]>(n));
      Node* c = chunks.back().get();
      for (size_t i = n; i-- > 0;) {
        c[i].arena = this;
        c[i].next_free = free;
        free = &c[i];
      }
      capacity += n;
    }
  };
  static constexpr size_t kFirstChunk = 16;

 public:
  // The handle: one pointer. Null when default-made or moved from.
  class Ref {
   public:
    Ref() = default;
    Ref(Ref&& o) noexcept : n_(std::exchange(o.n_, nullptr)) {}
    Ref& operator=(Ref&& o) noexcept {
      if (this != &o) {
        reset();
        n_ = std::exchange(o.n_, nullptr);
      }
      return *this;
    }
    Ref(const Ref&) = delete;
    Ref& operator=(const Ref&) = delete;
    ~Ref() { reset(); }

    T& operator*() const { return n_->item; }
    T* operator->() const { return &n_->item; }
    T* get() const { return n_ ? &n_->item : nullptr; }
    explicit operator bool() const { return n_ != nullptr; }
    // Gives the item back to its pool now. Inlined: most calls are the
    // destructors and move-assignments of moved-from (null) handles, one
    // per FIFO hop, where the call to an out-of-line reset was the cost
    // (~5 instructions, 7.6 M calls in a demo01 run); the release itself
    // stays out of line.
    [[gnu::always_inline]] void reset() {
      if (n_) release();
    }

   private:
    friend class Pool;
    explicit Ref(Node* n) : n_(n) {}
    [[gnu::noinline]] void release() {
      Node* n = std::exchange(n_, nullptr);
      n->arena->give_back(n);
    }
    Node* n_ = nullptr;
  };

  Pool() : arena_(new Arena) {}
  ~Pool() {
    arena_->orphaned = true;
    if (arena_->live == 0) delete arena_;
  }
  Pool(const Pool&) = delete;
  Pool& operator=(const Pool&) = delete;

  // An item equal to a fresh T{} (recycled items are reset).
  Ref make() {
    Node* n = arena_->take();
    n->item = T{};
    return Ref(n);
  }

  // An item as its last holder left it (T{} when new): for an item its
  // taker overwrites anyway, such as the MatchPatch RWSlices refills with
  // read_patch, which then need not be reset (2.8 kB) first.
  Ref reuse() { return Ref(arena_->take()); }

  // Items handed out and not yet given back.
  size_t live() const { return arena_->live; }
  // Items the pool has storage for (the most ever live, rounded up to a chunk).
  size_t capacity() const { return arena_->capacity; }

 private:
  Arena* arena_;
};

}  // namespace edflow::pe
