#include "models/bus/register_write_log.h"

#include <algorithm>

#include "sim/trace_hub.h"

namespace edflow::bus {

class RegisterWriteLog::Watcher final : public sim::RegisterObserver {
 public:
  Watcher(const RegisterFile& rf, sim::TimedRegister<uint32_t>& r, std::string pe, uint64_t index)
      : rf_(rf), reg_(r), pe_(std::move(pe)), index_(index) {
    reg_.observe(this);
  }
  ~Watcher() override { reg_.observe(nullptr); }

  void written(uint64_t n, uint64_t v, sim::Tick t) override {
    RegisterWrite w;
    w.reg = reg_.name();
    w.no = n;
    w.value = v;
    w.issued = std::min(rf_.issued_at(), t);  // a direct write (boot, tests) is issued as accepted
    w.accepted = t;
    w.pe = pe_;
    sim::trace_instant(w.reg, "register_issued", w.issued, v);
    writes_.push_back(std::move(w));
  }

  void first_read(uint64_t n, sim::Tick t, uint64_t item) override {
    if (n == 0 || n > writes_.size()) return;  // the reset value
    RegisterWrite& w = writes_[n - 1];
    w.first_used = t;
    w.item = item;
    sim::trace_instant(pe_, "register_first_used", t, item);
    sim::trace_flow(w.reg, w.issued, pe_, t, w.reg.c_str(), flow_id(n));
  }

  const std::vector<RegisterWrite>& writes() const { return writes_; }

 private:
  // Unique over registers and the same in every run: the watcher's index
  // in the high bits, the write's number in the low 32.
  uint64_t flow_id(uint64_t n) const { return (index_ + 1) << 32 | (n & 0xFFFFFFFFull); }

  const RegisterFile& rf_;
  sim::TimedRegister<uint32_t>& reg_;
  std::string pe_;
  uint64_t index_;
  std::vector<RegisterWrite> writes_;
};

RegisterWriteLog::RegisterWriteLog() = default;
RegisterWriteLog::~RegisterWriteLog() = default;

void RegisterWriteLog::watch(const RegisterFile& rf, sim::TimedRegister<uint32_t>& r, std::string pe) {
  watchers_.push_back(std::make_unique<Watcher>(rf, r, std::move(pe), watchers_.size()));
}

std::vector<RegisterWrite> RegisterWriteLog::writes() const {
  std::vector<RegisterWrite> all;
  for (const auto& w : watchers_) all.insert(all.end(), w->writes().begin(), w->writes().end());
  std::stable_sort(all.begin(), all.end(),
                   [](const RegisterWrite& a, const RegisterWrite& b) { return a.issued < b.issued; });
  return all;
}

nlohmann::json RegisterWriteLog::json() const {
  const auto us = [](sim::Tick t) {
    return t == sim::kNever ? nlohmann::json(nullptr) : nlohmann::json(static_cast<double>(t) / sim::kPsPerUs);
  };
  nlohmann::json j = nlohmann::json::array();
  for (const auto& w : writes()) {
    const bool used = w.first_used != sim::kNever;
    j.push_back({{"register", w.reg},
                 {"write", w.no},
                 {"value", w.value},
                 {"issued_us", us(w.issued)},
                 {"accepted_us", us(w.accepted)},
                 {"first_used_us", us(w.first_used)},
                 {"pe", w.pe},
                 {"event", used && w.item != sim::kNoItem ? nlohmann::json(w.item) : nlohmann::json(nullptr)}});
  }
  return j;
}

}  // namespace edflow::bus
