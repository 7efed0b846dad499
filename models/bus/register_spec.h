// A register as a datasheet describes it (STYLE.md 10): offset, reset
// value, access policy, one-line description. Register files are built
// from tables of these, and docs/register_map.md is generated from the
// same tables, so code and documentation cannot drift.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace edflow::bus {

enum class Access {
  RW,   // read/write
  RO,   // read only; writes are ignored (and counted)
  WO,   // write only; reads return 0
  ROC,  // read only, cleared on read (the HLS "ap_vld" flags: Read/COR)
  WSC,  // write, self-clearing: a write of 1 starts an action, reads return 0
};

const char* access_name(Access a);  // "RW", "RO", "WO", "RO/COR", "RW/SC"

struct RegisterSpec {
  const char* name;
  uint32_t offset;  // from the block's base, 4-byte aligned
  uint32_t reset;
  Access access;
  const char* description;
};

struct BlockSpec {
  const char* name;         // instance name in the platform (also the SystemC name)
  const char* ip;           // the IP core it models (as in the Vivado block design)
  uint64_t base;            // AXI4-Lite base address
  uint64_t size;            // address window
  const char* description;  // one line
  std::vector<RegisterSpec> registers;

  const RegisterSpec* find(const std::string& reg) const;
};

// Checks a table: aligned, in-window, unique offsets and names. Throws
// std::logic_error naming the block and register (a simulator bug).
void check_block_spec(const BlockSpec& b);

}  // namespace edflow::bus
