#include "platforms/davis346zynq/ps/ps_uart.h"

#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <cstring>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace edflow::davis {

PsUart::PsUart(double baud, int fifo_depth, std::ostream* echo)
    // 8N1: start bit, 8 data bits, stop bit.
    : char_time_(static_cast<sim::Tick>(std::llround(10.0 / baud * 1e12))),
      depth_(static_cast<size_t>(fifo_depth)),
      echo_(echo) {
  if (baud <= 0 || fifo_depth < 1) throw std::invalid_argument("uart: baud and FIFO depth must be positive");
}

PsUart::~PsUart() {
  if (tty_fd_ >= 0) {
    termios t;
    std::memcpy(&t, saved_tty_.data(), sizeof t);
    ::tcsetattr(tty_fd_, TCSANOW, &t);
  }
}

void PsUart::set_live_input(int fd) {
  live_fd_ = fd;
  termios t;
  if (!::isatty(fd) || ::tcgetattr(fd, &t) != 0) return;
  saved_tty_.assign(reinterpret_cast<unsigned char*>(&t), reinterpret_cast<unsigned char*>(&t) + sizeof t);
  tty_fd_ = fd;
  t.c_lflag &= static_cast<tcflag_t>(~(ICANON | ECHO));  // keys at once; the firmware echoes
  t.c_cc[VMIN] = 0;
  t.c_cc[VTIME] = 0;
  ::tcsetattr(fd, TCSANOW, &t);
}

void PsUart::queue_rx(sim::Tick t, const std::string& bytes) {
  for (char c : bytes) {
    t = std::max(t, last_rx_) + char_time_;  // a byte is received after its 10 bit times
    incoming_.emplace_back(t, c);
    last_rx_ = t;
  }
}

void PsUart::poll_live(sim::Tick t) {
  if (live_fd_ < 0) return;
  pollfd p{live_fd_, POLLIN, 0};
  while (::poll(&p, 1, 0) > 0 && (p.revents & POLLIN)) {
    char buf[64];
    const ssize_t n = ::read(live_fd_, buf, sizeof buf);
    if (n <= 0) {
      live_fd_ = -1;  // end of input: the console stays as it is
      return;
    }
    queue_rx(t, std::string(buf, static_cast<size_t>(n)));
  }
}

void PsUart::take_arrivals(sim::Tick t) {
  while (!incoming_.empty() && incoming_.front().first <= t) {
    if (rx_fifo_.size() >= depth_) {
      ++overruns_;
      first_overrun_.note(incoming_.front().first, arrived_);
    } else {
      rx_fifo_.push_back(incoming_.front().second);
    }
    ++arrived_;
    incoming_.pop_front();
  }
}

std::optional<char> PsUart::getc(sim::Tick t) {
  poll_live(t);
  take_arrivals(t);
  if (rx_fifo_.empty()) return std::nullopt;
  const char c = rx_fifo_.front();
  rx_fifo_.pop_front();
  ++received_;
  return c;
}

sim::Tick PsUart::next_rx_arrival() const {
  if (!rx_fifo_.empty()) return 0;
  return incoming_.empty() ? sim::kNever : incoming_.front().first;
}

sim::Tick PsUart::putc(char c, sim::Tick t) {
  while (!tx_done_.empty() && tx_done_.front() <= t) tx_done_.pop_front();
  if (tx_done_.size() >= depth_) {  // full: wait until the oldest byte has left
    t = tx_done_.front();
    tx_done_.pop_front();
  }
  const sim::Tick start = tx_done_.empty() ? t : std::max(t, tx_done_.back());
  tx_done_.push_back(start + char_time_);
  transcript_ += c;
  if (c != '\r') {
    if (!line_open_) lines_.emplace_back(t, std::string());
    line_open_ = c != '\n';
    if (c != '\n') lines_.back().second += c;
  }
  if (echo_) {
    echo_->put(c);
    if (c == '\n' || c == ':' || c == ' ') echo_->flush();
  }
  return t;
}

size_t PsUart::rx_level(sim::Tick t) {
  poll_live(t);
  take_arrivals(t);
  return rx_fifo_.size();
}

// tx_done_ is in order: the bytes still in the FIFO at t are those after
// the last one done by t.
sim::Tick PsUart::tx_room_at(sim::Tick t) const {
  const auto first_left = std::upper_bound(tx_done_.begin(), tx_done_.end(), t);
  if (static_cast<size_t>(tx_done_.end() - first_left) < depth_) return t;
  return *(tx_done_.end() - static_cast<std::ptrdiff_t>(depth_));
}

sim::Tick PsUart::tx_empty_at(sim::Tick t) const {
  return tx_done_.empty() ? t : std::max(t, tx_done_.back());
}

}  // namespace edflow::davis
