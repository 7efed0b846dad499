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

namespace {
const char* const kSyntax = "err syntax (r ADDR | w ADDR DATA | t | u US | q)";
}  // namespace

BridgeRequest parse_bridge_line(const std::string& line) {
  BridgeRequest req;
  if (line == "q") {
    req.op = BridgeRequest::Op::Quit;
    return req;
  }
  if (line.rfind("u ", 0) == 0) {  // hold later requests until PS time >= US
    req.op = BridgeRequest::Op::Hold;
    try {
      req.hold_until = static_cast<sim::Tick>(std::stoull(line.substr(2))) * sim::kPsPerUs;
    } catch (const std::exception&) {
      req.error = "err syntax (u US)";
    }
    return req;
  }
  std::istringstream in(line);
  std::string op;
  in >> op;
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
  if (op == "r" && num(&req.address) && req.address <= 0xFFFFFFFFu) req.op = BridgeRequest::Op::Read;
  else if (op == "w" && num(&req.address) && num(&req.data) && req.address <= 0xFFFFFFFFu &&
           req.data <= 0xFFFFFFFFu)
    req.op = BridgeRequest::Op::Write;
  else if (op == "t") req.op = BridgeRequest::Op::Time;
  else req.error = kSyntax;
  return req;
}

std::string PsBridge::serve_line(const std::string& line) { return serve(parse_bridge_line(line)); }

// q and u belong to the connection (poll): here they are syntax errors.
std::string PsBridge::serve(const BridgeRequest& req) {
  ++requests_;
  if (req.op == BridgeRequest::Op::Quit || req.op == BridgeRequest::Op::Hold) return kSyntax;
  if (!req.error.empty()) return req.error;
  if (req.op == BridgeRequest::Op::Read) {
    uint32_t v = 0;
    if (!ps_.read(static_cast<uint32_t>(req.address), &v)) return "err bus";
    return fmt::format("ok {:#010x}", v);
  }
  if (req.op == BridgeRequest::Op::Write) {
    if (!ps_.write(static_cast<uint32_t>(req.address), static_cast<uint32_t>(req.data))) return "err bus";
    return "ok";
  }
  if (req.op == BridgeRequest::Op::Time) return fmt::format("ok {}", ps_.time_us());
  return kSyntax;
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
      const BridgeRequest req = parse_bridge_line(line);
      if (req.op == BridgeRequest::Op::Quit) {
        closed = true;
        break;
      }
      if (req.op == BridgeRequest::Op::Hold) {
        if (req.error.empty()) c.hold_until = req.hold_until;
        reply = req.error.empty() ? "ok" : req.error;
      } else {
        reply = serve(req);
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
