// Each configuration-register write with its three times: issued (the PS,
// the socket bridge or the host through the PS starts the AXI4-Lite
// transfer), accepted (the IP's slave has taken it: the register holds the
// new value) and first used (the first item a PE processed with the value,
// with the PE and the item's event index). A write overwritten before any
// item read it has no first use.
//
// Every write is also traced (--timeline): an instant where it was issued,
// the existing register_write instant where it was accepted, an instant on
// the PE's track where it was first used, and a flow arrow from issue to use.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "models/bus/register_file.h"
#include "sim/time.h"
#include "sim/timed_register.h"

namespace edflow::bus {

struct RegisterWrite {
  std::string reg;  // the TimedRegister's name, e.g. "abmof.config"
  uint64_t no = 0;  // among that register's writes, from 1
  uint64_t value = 0;
  sim::Tick issued = 0, accepted = 0, first_used = sim::kNever;
  std::string pe;   // the reading PE (its hierarchical name)
  uint64_t item = sim::kNoItem;  // the event index of its first item with the value
};

class RegisterWriteLog {
 public:
  RegisterWriteLog();
  ~RegisterWriteLog();
  RegisterWriteLog(const RegisterWriteLog&) = delete;
  RegisterWriteLog& operator=(const RegisterWriteLog&) = delete;

  // Records the writes r takes through rf's hooks (rf says when each was
  // issued); `pe` is the PE that reads r for its items.
  void watch(const RegisterFile& rf, sim::TimedRegister<uint32_t>& r, std::string pe);
  // In the order they were issued.
  std::vector<RegisterWrite> writes() const;
  // A list, one object per write, times in microseconds (null: never used).
  nlohmann::json json() const;

 private:
  class Watcher;
  std::vector<std::unique_ptr<Watcher>> watchers_;
};

}  // namespace edflow::bus
