// A programmable full flag's common case without the FIFO's search: the
// output packer's on the USB FIFO (usb.throttle_level) and the multiplexer
// state machine's on the IPs' input FIFO (edflow.fifo.ip_throttle). When
// the FIFO holds at most `limit` unread items and its last write and last
// read are both by t, no read comes after t, so the level at t is the
// unread count: at most `limit`, and Pe::pause_until_level_at_most would
// return at once with a pause of 0. Decided from counts and times the FIFO
// keeps (last_activity() called non-virtually, so it inlines); the call it
// saves was out of line, ~50 instructions per event.
#pragma once
#include <cstddef>

#include "sim/time.h"
#include "sim/timed_fifo.h"

namespace edflow::davis {

template <class T>
bool level_surely_at_most(const sim::TimedFifo<T>& fifo, size_t limit, sim::Tick t) {
  return fifo.pushed() - fifo.popped() <= limit && fifo.sim::template TimedFifo<T>::last_activity() <= t;
}

}  // namespace edflow::davis
