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
#pragma once
#include <array>
#include <cstdint>
#include <map>
#include <string>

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

  const BramBankCounts& counts() const { return counts_; }
  // 18 Kb primitive activations so far (word accesses x primitives per access).
  uint64_t primitive_accesses(Access kind) const;

 private:
  int port_mask(Access kind) const;  // which ports can do it
  void forget_before(uint64_t cycle);

  BramBankSpec spec_;
  Bram18kMapping mapping_;
  BramBankCounts counts_;
  std::map<uint64_t, uint8_t> used_;  // cycle -> ports already taken (bit per port)
  uint64_t latest_ = 0;
};

}  // namespace edflow::memory
