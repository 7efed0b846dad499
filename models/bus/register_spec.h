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
  // The parameter the reset value is taken from (nullptr: a constant of
  // the IP), so the docs can say which setting moves it.
  const char* reset_from = nullptr;
};

// A status value as the HLS s_axilite port publishes it: one register of
// 32 bits (`name`) or two (`name_lo`, `name_hi`), and its clear-on-read
// valid flag `name_vld` at the next offset.
struct StatusValue {
  std::string name;
  const RegisterSpec* lo;
  const RegisterSpec* hi;  // nullptr for a 32-bit value
  const RegisterSpec* vld;
};

struct BlockSpec {
  const char* name;         // the block in the register map, traces and reports ("sfast")
  const char* ip;           // the IP core it models (as in the Vivado block design)
  uint64_t base;            // AXI4-Lite base address
  uint64_t size;            // address window
  const char* description;  // one line
  std::vector<RegisterSpec> registers;

  const RegisterSpec* find(const std::string& reg) const;
  // The register named reg; std::logic_error naming the block if none.
  const RegisterSpec& at(const std::string& reg) const;
  // "sfast.threshold": the name a register goes by in traces and reports.
  std::string path(const std::string& reg) const { return std::string(name) + "." + reg; }
  // Every status value (a register with a `_vld` flag), in table order.
  std::vector<StatusValue> status_values() const;
  // The reset value of a register or of a status value of 64 bits.
  uint64_t reset_of(const std::string& value) const;
};

// Checks a table: aligned, in-window, unique offsets and names. Throws
// std::logic_error naming the block and register (a simulator bug).
void check_block_spec(const BlockSpec& b);

}  // namespace edflow::bus
