#include "models/bus/register_spec.h"

#include <set>
#include <stdexcept>

namespace edflow::bus {

const char* access_name(Access a) {
  switch (a) {
    case Access::RW: return "RW";
    case Access::RO: return "RO";
    case Access::WO: return "WO";
    case Access::ROC: return "RO/COR";
    case Access::WSC: return "RW/SC";
  }
  return "?";
}

const RegisterSpec* BlockSpec::find(const std::string& reg) const {
  for (auto& r : registers)
    if (reg == r.name) return &r;
  return nullptr;
}

void check_block_spec(const BlockSpec& b) {
  std::set<uint32_t> offsets;
  std::set<std::string> names;
  auto fail = [&](const RegisterSpec& r, const char* why) {
    throw std::logic_error(std::string("register table ") + b.name + "." + r.name + ": " + why);
  };
  for (auto& r : b.registers) {
    if (r.offset % 4 != 0) fail(r, "offset not 4-byte aligned");
    if (r.offset + 4 > b.size) fail(r, "offset outside the block's window");
    if (!offsets.insert(r.offset).second) fail(r, "offset used twice");
    if (!names.insert(r.name).second) fail(r, "name used twice");
  }
}

}  // namespace edflow::bus
