// A parameter with one value per instance of a repeated block (ABMOF's
// scales): `match.npc = [3, 1, 1]` rather than three names. Each element
// has the array's type, unit and range; assigning one outside the range
// throws std::invalid_argument naming `name[i]`. The length is the number
// of instances the hardware has, fixed by the declaration. The names the
// elements had before they were an array are kept so that a file or
// command line using them is refused with the new name (no silent alias).
#pragma once
#include <array>
#include <cstddef>
#include <string>

#include "common/param.h"

namespace edflow {

template <class T, size_t N>
class ParamArray : public ParamDecl<T> {
 public:
  using Values = std::array<T, N>;

  ParamArray(Values def, const char* name, const char* description, T lo, T hi, Unit unit = Unit::none,
             Hw hw = Hw::no, std::array<const char*, N> former = {})
      : ParamDecl<T>(name, description, lo, hi, unit, hw), values_(def), default_(def), former_(former) {
    for (size_t i = 0; i < N; ++i) check(i, def[i]);
  }
  ParamArray(const ParamArray&) = default;
  ParamArray& operator=(const ParamArray& other) { return *this = other.values_; }
  ParamArray& operator=(const Values& v) {
    for (size_t i = 0; i < N; ++i) check(i, v[i]);
    values_ = v;
    return *this;
  }

  T operator[](size_t i) const { return values_.at(i); }
  void set(size_t i, T v) {
    check(i, v);
    values_.at(i) = v;
  }
  const Values& get() const { return values_; }
  const Values& default_value() const { return default_; }
  static constexpr size_t size() { return N; }
  std::string element(size_t i) const { return std::string(this->name()) + index(i); }
  // The scalar name element i had before, or null.
  const char* former(size_t i) const { return former_.at(i); }

 private:
  // Appended piece by piece: "[" + std::to_string(i) trips GCC 12's
  // -Wrestrict false positive (inlined insert at 0) in every includer.
  static std::string index(size_t i) {
    std::string s = "[";
    s += std::to_string(i);
    s += ']';
    return s;
  }
  void check(size_t i, T v) const {
    if (i >= N)
      throw std::invalid_argument("parameter " + element(i) + ": the index is outside [0, " +
                                  std::to_string(N - 1) + "]");
    this->check_range(v, index(i));
  }
  Values values_;
  Values default_;
  std::array<const char*, N> former_;
};

}  // namespace edflow
