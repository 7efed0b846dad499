// A configuration parameter declared once: value, default, name, one-line
// description and the allowed range. Assigning a value outside the range
// throws std::invalid_argument naming the parameter, so an impossible
// configuration never reaches the models (STYLE.md 6).
#pragma once
#include <array>
#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <string>

namespace edflow {

// The unit a parameter's value is in (gem5's Param.Cycles / Param.Latency):
// shown by `edflow-vp params`, written into every report.
enum class Unit : uint8_t {
  none, cycles, ns, us, ms, mhz, words, bits, bytes, pixels, events, mbyte_s, baud, px, px2,
  fraction
};

// What a parameter does to the hardware and so to the resource and power
// estimate (power/design_config.cpp): `no` cannot change the hardware (a
// timing assumption, the host, the simulation kernel); `estimated` changes
// it and the estimate follows; `estimate_only` is a what-if of the
// estimate that the simulated function does not follow, so a simulating
// command refuses any value but the default; `unmodelled` changes the
// hardware but the estimate does not follow yet (a known gap, said where it
// is declared). tests/power/param_walk_test.cpp holds every parameter to
// its word.
enum class Hw : uint8_t { no, estimated, estimate_only, unmodelled };

inline const char* unit_name(Unit u) {
  static constexpr const char* names[] = {"",      "cycles", "ns",    "us",     "ms",
                                          "MHz",   "words",  "bits",  "bytes",  "pixels",
                                          "events", "MB/s",  "baud",  "px",     "px^2",
                                          "fraction"};
  return names[static_cast<size_t>(u)];
}
inline const char* hw_name(Hw h) {
  static constexpr const char* names[] = {"no", "estimated", "estimate_only", "unmodelled"};
  return names[static_cast<size_t>(h)];
}

// What a scalar parameter and an array of them (common/param_array.h)
// share: the declaration (name, description, range, unit, hardware effect)
// and the range check, written once.
template <class T>
class ParamDecl {
 public:
  constexpr ParamDecl(const char* name, const char* description, T lo, T hi, Unit unit, Hw hw)
      : name_(name), description_(description), lo_(lo), hi_(hi), unit_(unit), hw_(hw) {}

  const char* name() const { return name_; }
  const char* description() const { return description_; }
  T lo() const { return lo_; }
  T hi() const { return hi_; }
  Unit unit() const { return unit_; }
  Hw hardware() const { return hw_; }

 protected:
  // Throws std::invalid_argument unless lo <= v <= hi, naming the parameter
  // followed by `element` ("[i]" for an array's element, else empty).
  void check_range(const T& v, const std::string& element = {}) const {
    // Written so that NaN, which compares false with everything, fails.
    if (!(lo_ <= v && v <= hi_)) {
      std::ostringstream msg;
      msg << "parameter " << name_ << element << " = " << show(v) << " is outside [" << show(lo_)
          << ", " << show(hi_) << "] (" << description_ << ")";
      throw std::invalid_argument(msg.str());
    }
  }

 private:
  static auto show(const T& v) {
    if constexpr (std::is_enum_v<T>) return static_cast<long long>(v);
    else return v;
  }
  const char* name_;
  const char* description_;
  T lo_;
  T hi_;
  Unit unit_;
  Hw hw_;
};

template <class T>
class Param : public ParamDecl<T> {
 public:
  constexpr Param(T def, const char* name, const char* description, T lo, T hi,
                  Unit unit = Unit::none, Hw hw = Hw::no)
      : ParamDecl<T>(name, description, lo, hi, unit, hw), value_(def), default_(def) {}

  Param& operator=(T v) {
    if constexpr (std::is_same_v<T, std::string>) {  // text: printable ASCII, no range
      for (char c : v)
        if (c < 0x20 || c > 0x7e)
          throw std::invalid_argument(std::string("parameter ") + this->name() +
                                      ": only printable ASCII (" + this->description() + ")");
    } else {
      this->check_range(v);
    }
    value_ = std::move(v);
    return *this;
  }
  Param& operator=(const Param& other) { return *this = other.value_; }
  Param(const Param&) = default;

  operator T() const { return value_; }  // NOLINT: a parameter reads like its value
  T get() const { return value_; }
  T default_value() const { return default_; }

 private:
  T value_;
  T default_;
};

// Throws std::invalid_argument naming the parameter when a cross-parameter
// rule is broken (for example "must be a power of two").
inline void require(bool ok, const char* name, const std::string& rule) {
  if (!ok) throw std::invalid_argument(std::string("parameter ") + name + ": " + rule);
}

}  // namespace edflow

namespace edflow {

// The names of an enum's values, in value order, for configuration files,
// the command line and reports. Each enum used in a Param specialises it
// beside its definition: template <> struct EnumNames<E> { static constexpr
// std::array<const char*, N> names{...}; };
template <class E>
struct EnumNames;

template <class E>
const char* enum_name(E v) {
  const auto& names = EnumNames<E>::names;
  const auto i = static_cast<size_t>(v);
  return i < names.size() ? names[i] : "?";
}

// Parses a value by name (or by number); throws std::invalid_argument
// listing the names.
template <class E>
E parse_enum(const char* param, const std::string& text) {
  const auto& names = EnumNames<E>::names;
  for (size_t i = 0; i < names.size(); ++i)
    if (text == names[i]) return static_cast<E>(i);
  std::string list;
  for (auto* n : names) list += (list.empty() ? "" : ", ") + std::string(n);
  throw std::invalid_argument(std::string("parameter ") + param + ": '" + text +
                              "' is not one of " + list);
}

}  // namespace edflow
