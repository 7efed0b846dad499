// One BRAM bank (an HLS array or one partition of it): width, depth, port
// mode, its 18 Kb primitive mapping, and per-cycle port accounting: each
// port serves one access per cycle, so a second access to a busy port waits
// a cycle (two PEs, or two reads in one cycle, on one port cost a cycle).
// Plain C++ (STYLE.md 3): the timed models ask it when an access is served
// and add the wait to their local time.
//
// Ports: Single has one read-write port; SimpleDual one write port (A) and
// one read port (B); TrueDual two read-write ports (7-series RAMB18E1,
// UG473; HLS RAM_1P / RAM_S2P / RAM_T2P). A clear is a write of zeros.
//
// A state machine that owns the write ports for a stretch of cycles (the
// background clear of §6.4.1) holds them with hold(): an access that needs
// a held port waits for the end of the hold.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "models/memory/bram18k.h"

namespace edflow::memory {

enum class Access { Read, Write, Clear };

struct BramBankSpec {
  std::string name;
  int64_t depth = 0;  // words
  int width = 0;      // bits per word
  PortMode ports = PortMode::TrueDual;
};

struct BramBankCounts {
  uint64_t reads = 0, writes = 0, clears = 0;  // word accesses
  uint64_t wait_cycles = 0;                   // cycles accesses waited for a port
  uint64_t conflicts = 0;                     // accesses that waited at all
};

class BramBank {
 public:
  explicit BramBank(BramBankSpec spec);

  const BramBankSpec& spec() const { return spec_; }
  const Bram18kMapping& mapping() const { return mapping_; }
  int64_t bram18k() const { return mapping_.primitives(); }
  int64_t bits() const { return spec_.depth * spec_.width; }

  // An access wanted at `cycle`; returns the cycle it is served (>= cycle),
  // the first cycle with a free port able to do it. Throws
  // std::out_of_range for an address outside the bank (a model bug).
  uint64_t access(uint64_t cycle, Access kind, int64_t address = 0);

  // n accesses of one kind the caller scheduled itself (a closed form of
  // where access() would have served them), `conflicts` of them waiting
  // `wait_cycles` in all. The caller must have proven that no port of this
  // bank was shared with an access it did not count, and that no hold
  // covers them (held_during): the ring of taken ports is not updated.
  // Inline: RWSlices' closed form accounts five kinds per event and scale.
  void account(Access kind, uint64_t n, uint64_t conflicts = 0, uint64_t wait_cycles = 0) {
    switch (kind) {
      case Access::Read: counts_.reads += n; break;
      case Access::Write: counts_.writes += n; break;
      case Access::Clear: counts_.clears += n; break;
    }
    counts_.conflicts += conflicts;
    counts_.wait_cycles += wait_cycles;
  }

  // The write ports are taken every cycle of [from, until), writing
  // words_per_cycle zeros a cycle; release(at) ends the hold at `at` (the
  // clear restarts elsewhere, or finished) and counts the words cleared.
  void hold(uint64_t from, uint64_t until, int words_per_cycle);
  uint64_t release(uint64_t at);
  bool held_at(uint64_t cycle) const { return cycle >= hold_from_ && cycle < hold_until_; }
  // A hold takes some cycle of [from, until].
  bool held_during(uint64_t from, uint64_t until) const {
    return hold_until_ > hold_from_ && hold_from_ <= until && hold_until_ > from;
  }

  const BramBankCounts& counts() const { return counts_; }
  // 18 Kb primitive activations so far (word accesses x primitives per access).
  uint64_t primitive_accesses(Access kind) const;

 private:
  int port_mask(Access kind) const;  // which ports can do it
  int write_mask() const { return port_mask(Access::Write); }

  // Ports taken per cycle, in a ring of cycles: the accesses of the PE that
  // owns a bank lie within a few hundred cycles of each other (a hold at
  // most 8192 ahead), so a ring of kWindow cycles is exact and O(1) (an
  // entry whose cycle tag differs is free). Accesses more than kWindow - 64
  // cycles apart are not compared. The ring holds blocks of 64 cycles, a
  // bit per cycle and port: one event's accesses touch one or two 32-byte
  // blocks of an 8 kB ring rather than a 16-byte slot per cycle of 256 kB
  // (the cache misses were most of the cost of access()).
  static constexpr size_t kWindow = 1 << 14;
  static constexpr int kBlockBits = 6;  // 64 cycles a block
  static constexpr size_t kBlocks = kWindow >> kBlockBits;
  struct Block {
    uint64_t tag = UINT64_MAX;            // cycle >> kBlockBits
    std::array<uint64_t, 2> taken{0, 0};  // per port, bit per cycle of the block
  };
  BramBankSpec spec_;
  Bram18kMapping mapping_;
  BramBankCounts counts_;
  std::vector<Block> used_;
  uint64_t hold_from_ = 0, hold_until_ = 0;
  int hold_words_per_cycle_ = 0;
};

}  // namespace edflow::memory
