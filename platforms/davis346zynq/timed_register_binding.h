// Hooks that join an AXI4-Lite register file (bus::RegisterFile) to the
// sim::TimedRegisters the timed PEs use. A configuration write at time t
// becomes a TimedRegister write at t, so the IP sees it from its first
// event after t, whatever the kernel's interleaving. A status read at t
// returns the value the IP had published by t (the read waits, in the
// kernel, until the IP's horizon passes t: exact, not approximate).
#pragma once
#include <cstdint>
#include <memory>
#include <set>
#include <stdexcept>
#include <string>

#include "models/bus/register_file.h"
#include "sim/timed_register.h"

namespace edflow::davis {

// A RW configuration register: reads return the last value written (the
// HLS config_V register), writes go to the PL at their time.
inline void bind_config(bus::RegisterFile& rf, const char* reg, sim::TimedRegister<uint32_t>& r) {
  rf.reg(reg).on_write([&r](uint32_t v, sim::Tick t) {
    sim::trace_instant(r.name(), "register_write", t, v);
    r.write(v, t);
  });
}

// A status value of 32 or 64 bits with its clear-on-read valid flag. As
// modelled the flag means "changed since the flag was last read": the PEs
// publish a status value when it changes, so a change is what the model
// can see. (As built the HLS core raises ap_vld at every write of the
// port, once per event, even with an unchanged value.)
template <class T>
void bind_status(bus::RegisterFile& rf, const char* lo, const char* hi, const char* vld,
                 sim::TimedRegister<T>& r) {
  auto seen = std::make_shared<T>(r.last());
  rf.reg(lo).on_read([&r](sim::Tick t) { return static_cast<uint32_t>(r.read(t)); });
  if (hi)
    rf.reg(hi).on_read([&r](sim::Tick t) {
      return static_cast<uint32_t>(static_cast<uint64_t>(r.read(t)) >> 32);
    });
  rf.reg(vld).on_read([&r, seen](sim::Tick t) {
    const T v = r.read(t);
    const bool changed = v != *seen;
    *seen = v;
    return changed ? 1u : 0u;
  });
}

// Binds every TimedRegister of an IP's register set (pe::SfastRegisters,
// pe::AbmofRegisters: each named after its place in the description) to
// the register file made from the same description: a RW register as a
// configuration, a status value with its valid flag (and high word). A
// status value of the description left unbound, or a TimedRegister the
// description does not hold, is a platform bug (std::logic_error).
template <class Regs>
void bind_described(bus::RegisterFile& rf, Regs& regs) {
  const bus::BlockSpec& spec = rf.spec();
  const std::string prefix = std::string(spec.name) + ".";
  const auto values = spec.status_values();
  std::set<std::string> bound;
  regs.each([&](auto& r) {
    const std::string value = r.name().substr(prefix.size());
    if (r.name().compare(0, prefix.size(), prefix) != 0)
      throw std::logic_error(r.name() + " is not a register of " + spec.name);
    if (const bus::RegisterSpec* c = spec.find(value); c && c->access == bus::Access::RW) {
      if constexpr (std::is_same_v<std::decay_t<decltype(r)>, sim::TimedRegister<uint32_t>>)
        bind_config(rf, c->name, r);
      else
        throw std::logic_error(r.name() + ": a configuration register is 32 bits");
    } else {
      for (const bus::StatusValue& v : values)
        if (v.name == value) bind_status(rf, v.lo->name, v.hi ? v.hi->name : nullptr, v.vld->name, r);
    }
    bound.insert(value);
  });
  for (const bus::StatusValue& v : values)
    if (!bound.count(v.name))
      throw std::logic_error(spec.path(v.name) + " has no TimedRegister to read");
}

// The PS is the only reader of a status register and the only writer of a
// configuration register (the socket bridge goes through the PS). The
// reader binding lets a register written on every event drop the history
// the reader can no longer ask for (sim::TimedRegister::bind_reader, where
// the core has it).
template <class R>
void bind_ps_reader(R& r, sim::LocalClock& ps) {
  if constexpr (requires { r.bind_reader(ps); }) r.bind_reader(ps);
}

}  // namespace edflow::davis
