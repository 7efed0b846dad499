// A socket bridge through which an external process (firmware under
// development running natively, an instruction-set simulator, a script)
// drives the AXI4-Lite bus as a second master behind the PS port. Wire
// protocol: docs/bridge.md (text lines over TCP, loopback only unless
// asked otherwise).
//
// Requests are served at the PS's idle points, at the PS's local time and
// through its socket, so their timing is as exact as the firmware's own
// accesses (the PS clock stays the single writer and reader of the PL's
// TimedRegisters). While a bridge is open the simulation is paced to the
// wall clock and the PS idles at most 1 ms of simulated time at a time.
//
// A client cannot hurt the run: at most kMaxClients are served (others get
// one "err busy" line and are closed), a line is at most kMaxLine bytes,
// a client that does not read its answers is closed once kMaxPending bytes
// wait for it, and a closed or reset connection is just closed (no SIGPIPE).
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "platforms/davis346zynq/ps/ps_processor.h"

namespace edflow::davis {

// One request line of the wire protocol, parsed, before any bus access:
// apart from the socket and the PS so that fuzz/ can drive it alone.
struct BridgeRequest {
  enum class Op { Read, Write, Time, Hold, Quit, Unknown };
  Op op = Op::Unknown;
  uint64_t address = 0;      // r, w: 32-bit
  uint64_t data = 0;         // w: 32-bit
  sim::Tick hold_until = 0;  // u: later lines wait for this PS time
  std::string error;         // not empty: the line is malformed, this is the answer
};
BridgeRequest parse_bridge_line(const std::string& line);

class PsBridge {
 public:
  static constexpr size_t kMaxClients = 8;
  static constexpr size_t kMaxLine = 4096;          // bytes, the newline included
  static constexpr size_t kMaxPending = 64 * 1024;  // answer bytes a client has not read

  // Listens on port (0: any free port; see port()). any_address: also
  // accept connections from other hosts (default: 127.0.0.1 only).
  PsBridge(PsProcessor& ps, uint16_t port, bool any_address);
  ~PsBridge();
  PsBridge(const PsBridge&) = delete;
  PsBridge& operator=(const PsBridge&) = delete;

  uint16_t port() const { return port_; }
  uint64_t requests() const { return requests_; }
  uint64_t refused() const { return refused_; }
  // One served request (r, w, t): the line received and the answer.
  std::string serve_line(const std::string& line);

 private:
  struct Client {
    int fd;
    std::string in, out;       // received, not yet served; answers not yet sent
    sim::Tick hold_until = 0;  // 'u' request: later lines wait for this PS time
    bool eof = false;          // the client closed its side
  };
  void poll();
  void accept_clients();
  bool receive(Client& c);
  bool serve_lines(Client& c);
  bool send_pending(Client& c);

  PsProcessor& ps_;
  int listen_fd_ = -1;
  uint16_t port_ = 0;
  std::vector<Client> clients_;
  uint64_t requests_ = 0;
  uint64_t refused_ = 0;
};

}  // namespace edflow::davis
