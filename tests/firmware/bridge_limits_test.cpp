// Issue 18, "The loopback bridge": a hostile or careless client on
// 127.0.0.1 cannot kill the run (SIGPIPE), grow its memory without bound,
// wedge its own connection with a bad number, or crowd out the bridge with
// connections. Each scenario runs in a child (test::run_isolated) and ends
// by itself: the simulation is a fixed 2 s of simulated time, paced to the
// wall clock while the bridge is open, and every socket read has a timeout.
#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include "platforms/davis346zynq/register_map.h"
#include "platforms/davis346zynq/ps/ps_bridge.h"
#include "platforms/davis346zynq/ps/ps_subsystem.h"
#include "tests/firmware/pl_bus.h"
#include "sim/pe.h"
#include "sim/run.h"
#include "tests/support/isolated.h"

using namespace edflow;
using nlohmann::json;
using sim::Tick;

namespace {

constexpr Tick kUs = sim::kPsPerUs;

// Keeps the simulation going: one item per 100 us for 2 s.
class Ticker : public sim::Pe {
 public:
  SC_HAS_PROCESS(Ticker);
  Ticker(const sc_core::sc_module_name& n, const sim::ClockDomain& clk) : Pe(n, clk) { SC_THREAD(run); }

 private:
  void run() {
    for (int i = 1; i <= 20000; ++i) {
      start_item_at(static_cast<Tick>(i) * 100 * kUs);
      local().advance_to(accepted_at());
      retire(1);
    }
    local().finish();
  }
};

int connect_to(uint16_t port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  timeval tv{5, 0};  // no read waits forever
  ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(port);
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
    ::close(fd);
    return -1;
  }
  return fd;
}

void send_all(int fd, const std::string& s) {
  for (size_t at = 0; at < s.size();) {
    const ssize_t n = ::send(fd, s.data() + at, s.size() - at, MSG_NOSIGNAL);
    if (n <= 0) return;
    at += static_cast<size_t>(n);
  }
}

// The next line, "" after 5 s or at the end of the connection.
std::string read_line(int fd, std::string& buf) {
  while (buf.find('\n') == std::string::npos) {
    char c[512];
    const ssize_t n = ::recv(fd, c, sizeof c, 0);
    if (n <= 0) return "";
    buf.append(c, static_cast<size_t>(n));
  }
  std::string line = buf.substr(0, buf.find('\n'));
  buf.erase(0, buf.find('\n') + 1);
  return line;
}

std::vector<std::string> ask(uint16_t port, const std::vector<std::string>& lines) {
  const int fd = connect_to(port);
  if (fd < 0) return {"connect failed"};
  std::string buf;
  std::vector<std::string> replies;
  for (const auto& l : lines) {
    send_all(fd, l + "\n");
    replies.push_back(read_line(fd, buf));
  }
  ::close(fd);
  return replies;
}

// The platform's PS with a bridge, the client in a thread while it runs.
json with_bridge(const std::function<json(uint16_t)>& client) {
  sim::ClockDomain clk(100.0);
  pe::SfastRegisters sfast{davis::sfast_block()};
  pe::AbmofRegisters abmof{davis::abmof_block()};
  davis::PlControlRegisters pl;
  davis::PsConfig cfg;
  test::PlBus pl_bus(cfg, clk, sfast, abmof, pl);
  davis::PsSubsystem sub("ps_subsystem", cfg, pl_bus.interconnect, sfast, abmof, pl, nullptr);
  davis::PsBridge bridge(sub.ps(), 0, false);
  Ticker ticker("ticker", clk);
  json out;
  std::thread t([&] { out = client(bridge.port()); });
  sim::run_to_completion(1000 * kUs);
  t.join();
  out["refused"] = bridge.refused();
  return out;
}

}  // namespace

TEST(BridgeLimits, AClientThatStopsReadingAndClosesIsJustClosed) {
  auto r = test::run_isolated(
      [] {
        return with_bridge([](uint16_t port) {
          const int fd = connect_to(port);
          ::fcntl(fd, F_SETFL, O_NONBLOCK);
          // Held until 500 ms, so the answers go out after the close below.
          const std::string lines = [] {
            std::string s = "u 500000\n";
            for (int i = 0; i < 100000; ++i) s += "t\n";
            return s;
          }();
          const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(1);
          for (size_t at = 0; at < lines.size() && std::chrono::steady_clock::now() < until;) {
            const ssize_t n = ::send(fd, lines.data() + at, lines.size() - at, MSG_NOSIGNAL);
            if (n > 0) at += static_cast<size_t>(n);
            else if (errno == EAGAIN) std::this_thread::sleep_for(std::chrono::milliseconds(5));
            else break;
          }
          const linger reset{1, 0};  // close with a reset, the harshest end
          ::setsockopt(fd, SOL_SOCKET, SO_LINGER, &reset, sizeof reset);
          ::close(fd);
          std::this_thread::sleep_for(std::chrono::milliseconds(700));
          return json{{"after", ask(port, {"t"})}};
        });
      },
      60);
  ASSERT_TRUE(r.ok) << "the run died: " << r.error;
  EXPECT_EQ(r.value["after"][0].get<std::string>().rfind("ok ", 0), 0u) << r.value.dump();
}

TEST(BridgeLimits, ALineWithoutNewlineIsCappedAnsweredAndClosed) {
  auto r = test::run_isolated(
      [] {
        return with_bridge([](uint16_t port) {
          const int fd = connect_to(port);
          ::fcntl(fd, F_SETFL, O_NONBLOCK);
          const std::string junk(1 << 20, 'a');
          const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(1);
          for (size_t at = 0; at < junk.size() && std::chrono::steady_clock::now() < until;) {
            const ssize_t n = ::send(fd, junk.data() + at, junk.size() - at, MSG_NOSIGNAL);
            if (n > 0) at += static_cast<size_t>(n);
            else if (errno == EAGAIN) std::this_thread::sleep_for(std::chrono::milliseconds(5));
            else break;
          }
          ::fcntl(fd, F_SETFL, 0);
          std::string buf;
          const std::string answer = read_line(fd, buf);
          const std::string after = read_line(fd, buf);
          ::close(fd);
          return json{{"answer", answer}, {"after", after}, {"next", ask(port, {"t"})}};
        });
      },
      60);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.value["answer"], "err line too long (at most 4096 bytes)") << r.value.dump();
  EXPECT_EQ(r.value["after"], "") << "then the connection is closed";
  EXPECT_EQ(r.value["next"][0].get<std::string>().rfind("ok ", 0), 0u);
}

TEST(BridgeLimits, NumbersAreWholeTokensInRange) {
  auto r = test::run_isolated(
      [] {
        return with_bridge([](uint16_t port) {
          return json{{"replies", ask(port, {"u -1", "u 18446744073710", "u 1e3", "u 0x10 junk", "u",
                                             "r 0x43C5003C junk", "r -1", "u 1000", "t", "u 18446744073709"})}};
        });
      },
      60);
  ASSERT_TRUE(r.ok) << r.error;
  const json& j = r.value["replies"];
  ASSERT_EQ(j.size(), 10u) << r.value.dump();
  for (int i : {0, 2, 3, 4, 5, 6}) EXPECT_EQ(j[i].get<std::string>().rfind("err syntax", 0), 0u) << i << ": " << j[i];
  EXPECT_EQ(j[1], "err range (u US: at most 18446744073709 us)");
  EXPECT_EQ(j[7], "ok");
  const std::string t = j[8];
  ASSERT_EQ(t.rfind("ok ", 0), 0u) << "the connection still answers after the bad numbers";
  EXPECT_GE(std::stod(t.substr(3)), 1000.0) << "'u 1000' held it until 1 ms";
  EXPECT_EQ(j[9], "ok") << "the largest hold is accepted";
}

TEST(BridgeLimits, ABoundedNumberOfConnectionsIsServedTheRestRefusedAtOnce) {
  auto r = test::run_isolated(
      [] {
        return with_bridge([](uint16_t port) {
          // Each connection stays open, so the first ones keep their places.
          std::vector<int> fds;
          const auto t0 = std::chrono::steady_clock::now();
          int ok = 0, busy = 0, other = 0;
          for (int i = 0; i < 40; ++i) {
            const int fd = connect_to(port);
            fds.push_back(fd);
            send_all(fd, "t\n");
            std::string buf;
            const std::string line = read_line(fd, buf);
            (line.rfind("ok ", 0) == 0 ? ok : line.rfind("err busy", 0) == 0 ? busy : other)++;
          }
          const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          for (int fd : fds) ::close(fd);
          return json{{"ok", ok}, {"busy", busy}, {"other", other}, {"seconds", s}};
        });
      },
      60);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.value["ok"], davis::PsBridge::kMaxClients) << r.value.dump();
  EXPECT_EQ(r.value["busy"], 40 - davis::PsBridge::kMaxClients) << r.value.dump();
  EXPECT_EQ(r.value["refused"], 40 - davis::PsBridge::kMaxClients);
  EXPECT_LT(r.value["seconds"].get<double>(), 3.0);
}
