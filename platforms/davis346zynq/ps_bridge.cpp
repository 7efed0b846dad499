#include "platforms/davis346zynq/ps_bridge.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

namespace edflow::davis {

PsBridge::PsBridge(PsProcessor& ps, uint16_t port, bool any_address) : ps_(ps) {
  listen_fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
  if (listen_fd_ < 0) throw std::runtime_error(std::string("bridge: socket: ") + std::strerror(errno));
  int one = 1;
  ::setsockopt(listen_fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(port);
  a.sin_addr.s_addr = htonl(any_address ? INADDR_ANY : INADDR_LOOPBACK);
  if (::bind(listen_fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) < 0 || ::listen(listen_fd_, 4) < 0) {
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

std::string PsBridge::serve_line(const std::string& line) {
  std::istringstream in(line);
  std::string op;
  in >> op;
  ++requests_;
  auto num = [&in](uint64_t* v) {
    std::string s;
    if (!(in >> s)) return false;
    try {
      size_t used = 0;
      *v = std::stoull(s, &used, 0);
      return used == s.size();
    } catch (const std::exception&) {
      return false;
    }
  };
  uint64_t addr = 0, data = 0;
  if (op == "r" && num(&addr) && addr <= 0xFFFFFFFFu) {
    uint32_t v = 0;
    if (!ps_.read(static_cast<uint32_t>(addr), &v)) return "err bus";
    return fmt::format("ok {:#010x}", v);
  }
  if (op == "w" && num(&addr) && num(&data) && addr <= 0xFFFFFFFFu && data <= 0xFFFFFFFFu) {
    if (!ps_.write(static_cast<uint32_t>(addr), static_cast<uint32_t>(data))) return "err bus";
    return "ok";
  }
  if (op == "t") return fmt::format("ok {}", ps_.time_us());
  return "err syntax (r ADDR | w ADDR DATA | t | u US | q)";
}

void PsBridge::poll() {
  for (;;) {
    const int fd = ::accept(listen_fd_, nullptr, nullptr);
    if (fd < 0) break;
    ::fcntl(fd, F_SETFL, O_NONBLOCK);
    clients_.push_back({fd, {}, 0});
  }
  for (size_t i = 0; i < clients_.size();) {
    Client& c = clients_[i];
    char buf[512];
    ssize_t n;
    bool closed = false;
    while ((n = ::read(c.fd, buf, sizeof buf)) > 0) c.in.append(buf, static_cast<size_t>(n));
    if (n == 0) closed = true;
    size_t eol;
    while (!closed && ps_.local().now() >= c.hold_until && (eol = c.in.find('\n')) != std::string::npos) {
      std::string line = c.in.substr(0, eol);
      c.in.erase(0, eol + 1);
      if (!line.empty() && line.back() == '\r') line.pop_back();
      std::string reply;
      if (line == "q") {
        closed = true;
        break;
      }
      if (line.rfind("u ", 0) == 0) {  // hold later requests until PS time >= US
        try {
          c.hold_until = static_cast<sim::Tick>(std::stoull(line.substr(2))) * sim::kPsPerUs;
          reply = "ok";
        } catch (const std::exception&) {
          reply = "err syntax (u US)";
        }
      } else {
        reply = serve_line(line);
      }
      reply += '\n';
      [[maybe_unused]] ssize_t w = ::write(c.fd, reply.data(), reply.size());
    }
    if (closed) {
      ::close(c.fd);
      clients_.erase(clients_.begin() + static_cast<long>(i));
    } else {
      ++i;
    }
  }
}

}  // namespace edflow::davis
