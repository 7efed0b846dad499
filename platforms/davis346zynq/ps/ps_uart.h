// The PS UART the console firmware talks to (Zynq UART0 as a byte pipe):
// bytes take 10 bit times each at the baud rate, both directions have a
// 64-byte FIFO (the Zynq UART's), a received byte that finds the RX FIFO
// full is lost (overrun, counted), and a write while the TX FIFO is full
// waits for a byte to leave. Plain C++ on simulated time; the PS model
// calls it at its local time.
//
// Input comes from a script (bytes arriving at given simulated times,
// deterministic) or live from a file descriptor (the terminal: a byte is
// stamped with the PS's time when it is first polled). Output goes to an
// optional stream (the terminal) and is kept as a time-stamped transcript.
#pragma once
#include <cstdint>
#include <deque>
#include <optional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "sim/first_occurrence.h"
#include "sim/time.h"

namespace edflow::davis {

class PsUart {
 public:
  PsUart(double baud, int fifo_depth, std::ostream* echo);
  ~PsUart();
  PsUart(const PsUart&) = delete;
  PsUart& operator=(const PsUart&) = delete;

  // Bytes arriving back to back from t on (the last queued byte first).
  void queue_rx(sim::Tick t, const std::string& bytes);
  // Reads live input from fd (non-blocking) whenever the PS polls. A
  // terminal is put in non-canonical mode without echo, so each key reaches
  // the firmware at once as on a serial console (restored on destruction).
  void set_live_input(int fd);
  // The next byte received by t, if any.
  std::optional<char> getc(sim::Tick t);
  // When the next byte arrives (kNever: none queued, live input unknown).
  sim::Tick next_rx_arrival() const;
  // A byte written at t: returns when the write returns (>= t).
  sim::Tick putc(char c, sim::Tick t);
  // The register view of the same FIFOs (the ARM firmware's status polls):
  // bytes in the RX FIFO at t, when the TX FIFO next has room (t if it has
  // now) and when it is empty (t if it is).
  size_t rx_level(sim::Tick t);
  sim::Tick tx_room_at(sim::Tick t) const;
  sim::Tick tx_empty_at(sim::Tick t) const;

  const std::string& transcript() const { return transcript_; }
  // Output lines with the time their first byte was written.
  const std::vector<std::pair<sim::Tick, std::string>>& lines() const { return lines_; }
  uint64_t overruns() const { return overruns_; }
  // The first character lost to a full RX FIFO: when, and its index among those that arrived.
  const sim::FirstOccurrence& first_overrun() const { return first_overrun_; }
  uint64_t received() const { return received_; }

 private:
  void poll_live(sim::Tick t);
  void take_arrivals(sim::Tick t);

  sim::Tick char_time_;
  size_t depth_;
  std::ostream* echo_;
  int live_fd_ = -1;
  int tty_fd_ = -1;             // the terminal whose mode was changed
  std::vector<unsigned char> saved_tty_;  // its struct termios, as bytes
  std::deque<std::pair<sim::Tick, char>> incoming_;  // arrival time, byte
  std::deque<char> rx_fifo_;
  std::deque<sim::Tick> tx_done_;  // when each byte in the TX FIFO has left
  sim::Tick last_rx_ = 0;
  std::string transcript_;
  std::vector<std::pair<sim::Tick, std::string>> lines_;
  bool line_open_ = false;
  uint64_t overruns_ = 0;
  sim::FirstOccurrence first_overrun_;
  uint64_t arrived_ = 0;  // characters that reached the RX side
  uint64_t received_ = 0;
};

}  // namespace edflow::davis
