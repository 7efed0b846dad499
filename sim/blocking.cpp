#include "sim/blocking.h"

namespace edflow::sim {

BlockRegistry& BlockRegistry::instance() {
  static BlockRegistry r;
  return r;
}

size_t BlockRegistry::block(const std::string& process, const std::string& fifo,
                            const char* reason, Tick local_time) {
  const Slot s{&process, &fifo, reason, local_time, true};
  for (size_t i = 0; i < slots_.size(); ++i)
    if (!slots_[i].used) {
      slots_[i] = s;
      return i;
    }
  slots_.push_back(s);
  return slots_.size() - 1;
}

void BlockRegistry::unblock(size_t token) {
  if (token < slots_.size()) slots_[token].used = false;
}

std::vector<BlockedProcess> BlockRegistry::blocked() const {
  std::vector<BlockedProcess> out;
  for (auto& s : slots_)
    if (s.used) out.push_back({*s.process, *s.fifo, s.reason, s.local_time});
  return out;
}

}  // namespace edflow::sim
