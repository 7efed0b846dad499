#include "platforms/davis346zynq/ps/ps_bridge.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string_view>

#include <fmt/format.h>

namespace edflow::davis {

namespace {

constexpr uint64_t kMaxHoldUs = std::numeric_limits<sim::Tick>::max() / sim::kPsPerUs;

std::vector<std::string> tokens(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> w;
  for (std::string t; in >> t;) w.push_back(t);
  return w;
}

// A whole token as an unsigned number: decimal, or hex after 0x
// (docs/bridge.md). No sign, exponent or trailing characters: "u -1" and
// "u 1e3" are errors, not a wrap-around or "u 1".
std::optional<uint64_t> number(std::string_view s) {
  int base = 10;
  if (s.size() > 2 && s[0] == '0' && (s[1] == 'x' || s[1] == 'X')) {
    s.remove_prefix(2);
    base = 16;
  }
  uint64_t v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v, base);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return v;
}

}  // namespace

PsBridge::PsBridge(PsProcessor& ps, uint16_t port, bool any_address) : ps_(ps) {
  listen_fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
  if (listen_fd_ < 0) throw std::runtime_error(std::string("bridge: socket: ") + std::strerror(errno));
  int one = 1;
  ::setsockopt(listen_fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(port);
  a.sin_addr.s_addr = htonl(any_address ? INADDR_ANY : INADDR_LOOPBACK);
  if (::bind(listen_fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) < 0 || ::listen(listen_fd_, 16) < 0) {
    const std::string why = std::strerror(errno);
    ::close(listen_fd_);
    throw std::runtime_error(fmt::format("bridge: cannot listen on port {}: {}", port, why));
  }
  socklen_t len = sizeof a;
  ::getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&a), &len);
  port_ = ntohs(a.sin_port);
  ::fcntl(listen_fd_, F_SETFL, O_NONBLOCK);
  ps_.add_idle_hook([this](PsProcessor&) { poll(); });
  ps_.set_idle_cap_us(1000);
  ps_.set_realtime(true);
}

PsBridge::~PsBridge() {
  for (auto& c : clients_) ::close(c.fd);
  if (listen_fd_ >= 0) ::close(listen_fd_);
}

BridgeRequest parse_bridge_line(const std::string& line) {
  BridgeRequest req;
  const auto w = tokens(line);
  if (w.size() == 1 && w[0] == "q") {
    req.op = BridgeRequest::Op::Quit;
  } else if (!w.empty() && w[0] == "u") {  // hold later requests until PS time >= US
    req.op = BridgeRequest::Op::Hold;
    const auto us = w.size() == 2 ? number(w[1]) : std::nullopt;
    if (!us) req.error = "err syntax (u US: whole microseconds, decimal or 0x hex)";
    else if (*us > kMaxHoldUs) req.error = fmt::format("err range (u US: at most {} us)", kMaxHoldUs);
    else req.hold_until = *us * sim::kPsPerUs;
  } else {
    const auto addr = w.size() >= 2 ? number(w[1]) : std::nullopt;
    const auto data = w.size() == 3 ? number(w[2]) : std::nullopt;
    if (w.size() == 2 && w[0] == "r" && addr && *addr <= 0xFFFFFFFFu) {
      req.op = BridgeRequest::Op::Read;
      req.address = *addr;
    } else if (w.size() == 3 && w[0] == "w" && addr && data && *addr <= 0xFFFFFFFFu && *data <= 0xFFFFFFFFu) {
      req.op = BridgeRequest::Op::Write;
      req.address = *addr;
      req.data = *data;
    } else if (w.size() == 1 && w[0] == "t") {
      req.op = BridgeRequest::Op::Time;
    } else {
      req.error = "err syntax (r ADDR | w ADDR DATA | t | u US | q)";
    }
  }
  return req;
}

std::string PsBridge::serve_line(const std::string& line) {
  const BridgeRequest req = parse_bridge_line(line);
  ++requests_;
  if (!req.error.empty()) return req.error;
  switch (req.op) {
    case BridgeRequest::Op::Read: {
      uint32_t v = 0;
      if (!ps_.read(static_cast<uint32_t>(req.address), &v)) return "err bus";
      return fmt::format("ok {:#010x}", v);
    }
    case BridgeRequest::Op::Write:
      if (!ps_.write(static_cast<uint32_t>(req.address), static_cast<uint32_t>(req.data))) return "err bus";
      return "ok";
    case BridgeRequest::Op::Time: return fmt::format("ok {}", ps_.time_us());
    default: return "err syntax (r ADDR | w ADDR DATA | t | u US | q)";  // q and u belong to a connection
  }
}

void PsBridge::accept_clients() {
  for (;;) {
    const int fd = ::accept4(listen_fd_, nullptr, nullptr, SOCK_NONBLOCK | SOCK_CLOEXEC);
    if (fd < 0) break;
    if (clients_.size() < kMaxClients) {
      clients_.push_back({fd, {}, {}, 0, false});
      continue;
    }
    const std::string busy = fmt::format("err busy ({} connections at most)\n", kMaxClients);
    [[maybe_unused]] const ssize_t n = ::send(fd, busy.data(), busy.size(), MSG_NOSIGNAL);
    ::close(fd);
    ++refused_;
  }
}

// Reads until a line's worth waits unserved (TCP flow control then holds
// the client back); false: the connection failed.
bool PsBridge::receive(Client& c) {
  char buf[4096];
  while (!c.eof && c.in.size() < kMaxLine) {
    const ssize_t n = ::recv(c.fd, buf, sizeof buf, 0);
    if (n > 0) c.in.append(buf, static_cast<size_t>(n));
    else if (n == 0) c.eof = true;
    else if (errno == EINTR) continue;
    else return errno == EAGAIN || errno == EWOULDBLOCK;
  }
  return true;
}

// Sends what the socket takes now; false: the client is gone (EPIPE,
// ECONNRESET: never a SIGPIPE).
bool PsBridge::send_pending(Client& c) {
  while (!c.out.empty()) {
    const ssize_t n = ::send(c.fd, c.out.data(), c.out.size(), MSG_NOSIGNAL);
    if (n > 0) c.out.erase(0, static_cast<size_t>(n));
    else if (n < 0 && errno == EINTR) continue;
    else return n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK);
  }
  return true;
}

// Serves the complete lines not held by 'u'; false: close the connection.
bool PsBridge::serve_lines(Client& c) {
  for (;;) {
    const size_t eol = c.in.find('\n');
    if (eol == std::string::npos ? c.in.size() >= kMaxLine : eol >= kMaxLine) {
      c.out += fmt::format("err line too long (at most {} bytes)\n", kMaxLine);
      send_pending(c);
      return false;
    }
    if (eol == std::string::npos || ps_.local().now() < c.hold_until) return true;
    std::string line = c.in.substr(0, eol);
    c.in.erase(0, eol + 1);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const BridgeRequest req = parse_bridge_line(line);
    if (req.op == BridgeRequest::Op::Quit) {
      send_pending(c);
      return false;
    }
    if (req.op == BridgeRequest::Op::Hold && req.error.empty()) c.hold_until = req.hold_until;
    c.out += (req.op == BridgeRequest::Op::Hold ? (req.error.empty() ? "ok" : req.error) : serve_line(line)) + '\n';
    // A client that does not read its answers is not kept waiting for.
    if (c.out.size() > kMaxPending && (!send_pending(c) || c.out.size() > kMaxPending)) return false;
  }
}

void PsBridge::poll() {
  accept_clients();
  for (size_t i = 0; i < clients_.size();) {
    Client& c = clients_[i];
    bool alive = receive(c) && serve_lines(c) && send_pending(c);
    // Closed by the client: done once its served answers are sent.
    if (alive && c.eof && c.out.empty() && c.in.find('\n') == std::string::npos) alive = false;
    if (alive) {
      ++i;
      continue;
    }
    ::close(c.fd);
    clients_.erase(clients_.begin() + static_cast<long>(i));
  }
}

}  // namespace edflow::davis
