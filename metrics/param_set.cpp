#include "metrics/param_set.h"

#include <charconv>
#include <stdexcept>
#include <type_traits>

namespace edflow::metrics {
namespace {

// An enum the reference has not named yet is read and shown as its number.
template <class T>
concept Named = requires { EnumNames<T>::names; };

template <class T>
T parse_value(const std::string& name, const std::string& text) {
  auto bad = [&] { return std::invalid_argument("parameter " + name + ": cannot read '" + text + "'"); };
  if constexpr (std::is_same_v<T, bool>) {
    if (text == "true" || text == "1") return true;
    if (text == "false" || text == "0") return false;
    throw bad();
  } else if constexpr (std::is_enum_v<T>) {
    if constexpr (Named<T>) return parse_enum<T>(name.c_str(), text);  // common/param.h's names
    else return static_cast<T>(parse_value<int>(name, text));
  } else {
    T v{};
    auto [p, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc() || p != text.data() + text.size()) throw bad();
    return v;
  }
}

template <class T>
nlohmann::json show(T v) {
  if constexpr (std::is_enum_v<T>) {
    if constexpr (Named<T>) return enum_name(v);
    else return static_cast<int>(v);
  } else {
    return v;
  }
}

// visit() hands out const references; the configuration object itself is
// ours and not const, so writing through them is well defined.
template <class Cfg>
bool assign(Cfg& cfg, const std::string& name, const std::string& value) {
  bool found = false;
  cfg.visit([&](const auto& p) {
    if (name != p.name()) return;
    using P = std::remove_cvref_t<decltype(p)>;
    auto& w = const_cast<P&>(p);
    w = parse_value<decltype(p.get())>(name, value);
    found = true;
  });
  return found;
}

template <class Cfg>
nlohmann::json list(const Cfg& cfg) {
  nlohmann::json j = nlohmann::json::object();
  cfg.visit([&](const auto& p) {
    j[p.name()] = {{"value", show(p.get())}, {"default", show(p.default_value())},
                   {"description", p.description()}};
  });
  return j;
}

}  // namespace

PipelineConfig pipeline_config(const std::string& variant) {
  PipelineConfig c;
  if (variant == "thesis") {
    c.abmof = ref::AbmofConfig::thesis();
    c.sfast = ref::SfastConfig::thesis();
  } else if (variant != "as-built") {
    throw std::invalid_argument("variant '" + variant + "': expected as-built or thesis");
  }
  return c;
}

void set_parameter(PipelineConfig& cfg, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw std::invalid_argument("'" + assignment + "': expected name=value");
  const std::string name = assignment.substr(0, eq), value = assignment.substr(eq + 1);
  const bool a = assign(cfg.abmof, name, value);
  // The rotation keys exist in both IPs; ABMOF's unsigned compare is its own.
  const bool s = (name.rfind("rotation.", 0) == 0 && name != "rotation.unsigned_time_compare")
                     ? assign(cfg.sfast, name, value)
                     : (!a && assign(cfg.sfast, name, value));
  if (!a && !s) throw std::invalid_argument("unknown parameter '" + name + "'");
}

nlohmann::json describe(const PipelineConfig& cfg) {
  return {{"abmof", list(cfg.abmof)},
          {"sfast", list(cfg.sfast)},
          {"efast",
           {{"inner_streak", {cfg.efast.inner_min_streak, cfg.efast.inner_max_streak}},
            {"outer_streak", {cfg.efast.outer_min_streak, cfg.efast.outer_max_streak}}}}};
}

}  // namespace edflow::metrics
