#include "sim/blocking.h"

namespace edflow::sim {

BlockRegistry& BlockRegistry::instance() {
  static BlockRegistry r;
  return r;
}

size_t BlockRegistry::block(BlockedProcess b) {
  for (size_t i = 0; i < slots_.size(); ++i)
    if (!slots_[i].used) {
      slots_[i] = {std::move(b), true};
      return i;
    }
  slots_.push_back({std::move(b), true});
  return slots_.size() - 1;
}

void BlockRegistry::unblock(size_t token) {
  if (token < slots_.size()) slots_[token].used = false;
}

std::vector<BlockedProcess> BlockRegistry::blocked() const {
  std::vector<BlockedProcess> out;
  for (auto& s : slots_)
    if (s.used) out.push_back(s.b);
  return out;
}

}  // namespace edflow::sim
