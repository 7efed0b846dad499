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

const RegisterSpec& BlockSpec::at(const std::string& reg) const {
  if (auto* r = find(reg)) return *r;
  throw std::logic_error(std::string("register table ") + name + " has no register " + reg);
}

std::vector<StatusValue> BlockSpec::status_values() const {
  static const std::string kVld = "_vld";
  std::vector<StatusValue> v;
  for (auto& r : registers) {
    const std::string n = r.name;
    if (n.size() <= kVld.size() || n.compare(n.size() - kVld.size(), kVld.size(), kVld) != 0) continue;
    const std::string value = n.substr(0, n.size() - kVld.size());
    const RegisterSpec* lo = find(value);
    const RegisterSpec* hi = nullptr;
    if (!lo) {
      lo = &at(value + "_lo");
      hi = &at(value + "_hi");
    }
    v.push_back({value, lo, hi, &r});
  }
  return v;
}

uint64_t BlockSpec::reset_of(const std::string& value) const {
  if (auto* r = find(value)) return r->reset;
  return at(value + "_lo").reset | static_cast<uint64_t>(at(value + "_hi").reset) << 32;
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
