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
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "platforms/davis346zynq/ps_processor.h"

namespace edflow::davis {

// One request line of the wire protocol, parsed, before any bus access: kept
// apart from the socket and the PS so that fuzz/ can drive it alone.
struct BridgeRequest {
  enum class Op { Read, Write, Time, Hold, Quit, Unknown };
  Op op = Op::Unknown;
  uint64_t address = 0;      // r, w
  uint64_t data = 0;         // w
  sim::Tick hold_until = 0;  // u: later lines wait for this PS time
  std::string error;         // not empty: the line is malformed, this is the answer
};
BridgeRequest parse_bridge_line(const std::string& line);

class PsBridge {
 public:
  // Listens on port (0: any free port; see port()). any_address: also
  // accept connections from other hosts (default: 127.0.0.1 only).
  PsBridge(PsProcessor& ps, uint16_t port, bool any_address);
  ~PsBridge();
  PsBridge(const PsBridge&) = delete;
  PsBridge& operator=(const PsBridge&) = delete;

  uint16_t port() const { return port_; }
  uint64_t requests() const { return requests_; }
  // One served request: the line received and the answer (for tests).
  std::string serve_line(const std::string& line);

 private:
  void poll();
  std::string serve(const BridgeRequest& req);
  struct Client {
    int fd;
    std::string in;
    sim::Tick hold_until = 0;  // 'u' request: later lines wait for this PS time
  };
  PsProcessor& ps_;
  int listen_fd_ = -1;
  uint16_t port_ = 0;
  std::vector<Client> clients_;
  uint64_t requests_ = 0;
};

}  // namespace edflow::davis
