// The bridge's wire protocol (docs/bridge.md) under libFuzzer: one request
// line, as poll() hands it over (no socket, no PS). Promises: no exception;
// a line taken for a request carries exactly the numbers it spells, 32-bit
// addresses and data, and a `u` time that fits the simulated clock.
#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>

#include "fuzz/fuzz_input.h"
#include "platforms/davis346zynq/ps/ps_bridge.h"

namespace {

using edflow::davis::BridgeRequest;
using edflow::fuzz::broken;

// The token's value in the grammar docs/bridge.md gives ("numbers in
// decimal or 0x hex"), a '+' tolerated; false if it is none, negative or
// beyond 64 bits.
bool whole_number(std::string s, uint64_t* v) {
  const bool negative = !s.empty() && s[0] == '-';
  if (!s.empty() && (s[0] == '+' || s[0] == '-')) s.erase(0, 1);
  const bool hex = s.size() > 2 && s[0] == '0' && (s[1] == 'x' || s[1] == 'X');
  const std::string digits = hex ? s.substr(2) : s;
  if (digits.empty() || digits.find_first_not_of(hex ? "0123456789abcdefABCDEF" : "0123456789") != std::string::npos)
    return false;
  errno = 0;
  *v = std::strtoull(digits.c_str(), nullptr, hex ? 16 : 10);
  return errno == 0 && !(negative && *v != 0);
}

void check_hold(const std::string& line, const BridgeRequest& req) {
  if (!req.error.empty()) return;
  std::istringstream in(line);  // "u US", blanks around and between the tokens
  std::string op, us, extra;
  uint64_t v = 0;
  if (!(in >> op >> us) || op != "u" || (in >> extra) || !whole_number(us, &v))
    broken("'" + line + "' was taken for a hold, but its time is not one number >= 0");
  if (v > edflow::sim::kNever / edflow::sim::kPsPerUs)
    broken("'" + line + "' was taken for a hold, but " + us + " us overflows the simulated clock");
  if (req.hold_until != v * edflow::sim::kPsPerUs) broken("'" + line + "': hold time differs from the line");
}

void check_access(const std::string& line, const BridgeRequest& req, int numbers) {
  std::istringstream in(line);
  std::string op, a, d;
  in >> op >> a;
  if (numbers == 2) in >> d;
  uint64_t av = 0, dv = 0;
  if (!whole_number(a, &av) || av != req.address || av > 0xFFFFFFFFu)
    broken("'" + line + "': the address differs from the line or is not 32-bit");
  if (numbers == 2 && (!whole_number(d, &dv) || dv != req.data || dv > 0xFFFFFFFFu))
    broken("'" + line + "': the data differ from the line or are not 32-bit");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  // poll() cuts lines at '\n' and drops one trailing '\r'.
  std::string line(reinterpret_cast<const char*>(data), size);
  line = line.substr(0, line.find('\n'));
  if (!line.empty() && line.back() == '\r') line.pop_back();
  const BridgeRequest req = edflow::davis::parse_bridge_line(line);
  switch (req.op) {
    case BridgeRequest::Op::Hold:
      check_hold(line, req);
      break;
    case BridgeRequest::Op::Read:
      check_access(line, req, 1);
      break;
    case BridgeRequest::Op::Write:
      check_access(line, req, 2);
      break;
    case BridgeRequest::Op::Unknown:
      if (req.error.empty()) broken("'" + line + "' is neither a request nor an error");
      break;
    default:
      break;
  }
  return 0;
}
