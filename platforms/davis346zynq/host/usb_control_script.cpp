#include "platforms/davis346zynq/host/usb_control_script.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "platforms/davis346zynq/register_map.h"
#include "platforms/davis346zynq/script_time.h"

namespace edflow::davis {

int64_t register_address(const std::string& name) {
  const size_t dot = name.find('.');
  if (dot == std::string::npos) return -1;
  for (const auto* b : register_map())
    if (name.compare(0, dot, b->name) == 0 && std::string(b->name).size() == dot)
      if (const auto* r = b->find(name.substr(dot + 1))) return static_cast<int64_t>(b->base + r->offset);
  return -1;
}

namespace {

uint64_t parse_number(const std::string& s, const std::string& what, const std::string& where) {
  size_t used = 0;
  uint64_t v = 0;
  try {
    v = std::stoull(s, &used, 0);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != s.size() || s[0] == '-' || v > 0xFFFFFFFFull)
    throw std::invalid_argument(where + ": " + what + " '" + s + "' is not a 32-bit number");
  return v;
}

uint32_t parse_register(const std::string& s, const std::string& where) {
  if (!s.empty() && std::isdigit(static_cast<unsigned char>(s[0])))
    return static_cast<uint32_t>(parse_number(s, "address", where));
  const int64_t a = register_address(s);
  if (a < 0)
    throw std::invalid_argument(where + ": unknown register '" + s +
                                "' (names as in docs/register_map.md: block.register, e.g. "
                                "sfast.config, or an address)");
  return static_cast<uint32_t>(a);
}

}  // namespace

std::vector<UsbControlRequest> parse_usb_control_script(const std::string& text, const std::string& origin) {
  std::vector<UsbControlRequest> out;
  std::istringstream lines(text);
  std::string line;
  for (int n = 1; std::getline(lines, line); ++n) {
    const std::string where = origin + ":" + std::to_string(n);
    std::string body = line.substr(0, line.find('#'));
    std::istringstream in(body);
    std::vector<std::string> w;
    for (std::string tok; in >> tok;) w.push_back(tok);
    if (w.empty()) continue;
    const bool is_write = w.size() == 6 && w[3] == "write";
    const bool is_read = w.size() == 5 && w[3] == "read";
    if (w[0] != "at" || (!is_write && !is_read))
      throw std::invalid_argument(where + ": expected 'at <time> <us|ms|s> write <register> <value>' or "
                                          "'at <time> <us|ms|s> read <register>'");
    UsbControlRequest r;
    r.at = script_time(w[1], w[2], where);
    r.write = is_write;
    r.address = parse_register(w[4], where);
    if (is_write) r.value = static_cast<uint32_t>(parse_number(w[5], "value", where));
    r.text = body.substr(body.find_first_not_of(" \t"));
    r.text.erase(r.text.find_last_not_of(" \t\r") + 1);
    r.line = n;
    out.push_back(std::move(r));
  }
  std::stable_sort(out.begin(), out.end(), [](auto& a, auto& b) { return a.at < b.at; });
  return out;
}

std::vector<UsbControlRequest> load_usb_control_script(const std::string& path) {
  if (std::filesystem::is_directory(path))
    throw std::invalid_argument("USB control script " + path + " is a folder, not a file");
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("cannot open USB control script " + path);
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_usb_control_script(ss.str(), path);
}

}  // namespace edflow::davis
