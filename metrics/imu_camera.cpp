#include "metrics/imu_camera.h"

#include <charconv>
#include <numbers>
#include <stdexcept>

namespace edflow::metrics {

ImuCameraConfig ImuCameraConfig::for_format(const std::string& format) {
  ImuCameraConfig c;
  if (format == "aedat2") {
    // jAER IMUSample: tilt = -gx, pan = +gy, roll = -gz of the MPU-6150's
    // raw axes (its getGyroTiltX/YawY/RollZ); DV writes those camera-view
    // values directly (jAER IMUSample.setFromPhysicalUnits), hence 1, 2, 3.
    c.axis_x = -1;
    c.axis_z = -3;
  }
  return c;
}

namespace {

template <class T>
T parse(const std::string& name, const std::string& text) {
  T v{};
  auto [p, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || p != text.data() + text.size())
    throw std::invalid_argument("parameter " + name + ": cannot read '" + text + "'");
  return v;
}

}  // namespace

bool set_imu_parameter(ImuCameraConfig& cfg, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (assignment.rfind("imu.", 0) != 0 || eq == std::string::npos) return false;
  const std::string name = assignment.substr(0, eq), value = assignment.substr(eq + 1);
  bool found = false;
  cfg.visit([&](const auto& p) {
    if (name != p.name()) return;
    using P = std::remove_cvref_t<decltype(p)>;
    const_cast<P&>(p) = parse<decltype(p.get())>(name, value);  // visit() hands out const refs of cfg
    found = true;
  });
  if (!found) throw std::invalid_argument("unknown parameter '" + name + "'");
  for (int a : {cfg.axis_x.get(), cfg.axis_y.get(), cfg.axis_z.get()})
    require(a != 0, "imu.axis_*", "0 is no axis: use +-1 (x), +-2 (y) or +-3 (z)");
  return true;
}

nlohmann::json describe(const ImuCameraConfig& cfg) {
  nlohmann::json j = nlohmann::json::object();
  cfg.visit([&](const auto& p) {
    j[p.name()] = {{"value", p.get()}, {"default", p.default_value()}, {"description", p.description()}};
  });
  return j;
}

Intrinsics intrinsics(const ImuCameraConfig& cfg, int width, int height) {
  Intrinsics k;
  k.f_px = cfg.focal_px > 0 ? cfg.focal_px.get() : cfg.lens_mm * 1000.0 / cfg.pixel_um;
  k.cx = cfg.cx >= 0 ? cfg.cx.get() : (width - 1) / 2.0;
  k.cy = cfg.cy >= 0 ? cfg.cy.get() : (height - 1) / 2.0;
  return k;
}

std::array<double, 3> camera_rate_rad_s(const ImuCameraConfig& cfg, const std::array<double, 3>& bias_dps,
                                        const ImuSample& s) {
  constexpr double kRad = std::numbers::pi / 180.0;
  const int axes[3] = {cfg.axis_x, cfg.axis_y, cfg.axis_z};
  std::array<double, 3> w{};
  for (int i = 0; i < 3; ++i) {
    const int a = axes[i] < 0 ? -axes[i] - 1 : axes[i] - 1;
    const double g = (s.gyro_dps[static_cast<size_t>(a)] - bias_dps[static_cast<size_t>(a)]) * cfg.gyro_scale;
    w[static_cast<size_t>(i)] = (axes[i] < 0 ? -g : g) * kRad;
  }
  return w;
}

}  // namespace edflow::metrics
