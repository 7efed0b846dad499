// The published figures the estimates are judged by (the thesis, Table 6.5
// and Fig. 6.20). Targets, never inputs to the model except through the
// calibration factors that are fitted to them (calibrate.h).
#pragma once

namespace edflow::power::thesis {

struct ResourceFigure {
  const char* module;
  double lut, ff;
  int bram18k, dsp;
};

// Table 6.5: XC7Z100 FPGA resources for main IPs.
inline constexpr ResourceFigure kTable65[] = {
    {"aer", 2147, 4845, 10, 0},
    {"sfast", 5806, 3987, 32, 0},
    {"abmof", 45501, 25323, 348, 669},
};
inline constexpr ResourceFigure kTable65Total{"total", 53450, 34160, 390, 669};

// Fig. 6.20 (Vivado's estimate, Zynq XC7Z100): total on-chip dynamic power,
// the EDFLOW IP's share, and the variation with activity.
inline constexpr double kTotalDynamicW = 2.96;
inline constexpr double kEdflowW = 1.03;
inline constexpr double kActivitySwingW = 0.40;
inline constexpr double kWallPlugW = 10.1;  // measured, whole camera (not modelled)

}  // namespace edflow::power::thesis
