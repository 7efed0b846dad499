// The parameter tree of the virtual DAVIS346Zynq, in one aggregate: every
// Param of the camera (kernel, AER, USB, PS, VGA) and of its EDFLOW IPs
// (function, timing, memories, FIFOs), each declared where it lives. Every
// command binds this one tree (camera_params.h), the resource and power
// estimate is a function of it (power/design_config.h), and variants are
// TOML files over it (scenarios/variants/). Free of SystemC, so the
// untimed commands and power/ use it too.
#pragma once
#include <cstdint>

#include "common/param.h"
#include "models/memory/efast_sae_memory.h"
#include "models/pe/edflow_timing.h"
#include "platforms/davis346zynq/platform_config.h"
#include "platforms/davis346zynq/ps/ps_config.h"
#include "sim/stall_config.h"
#include "reference/edflow_reference.h"
#include "reference/efast.h"

namespace edflow::davis {

// The corner PE in front of ABMOF: SFAST (§6.4.2, the camera as built) or
// EFAST (chapter 4), for comparisons.
enum class CornerDetector : uint8_t { Sfast, Efast };

}  // namespace edflow::davis
template <>
struct edflow::EnumNames<edflow::davis::CornerDetector> {
  static constexpr std::array<const char*, 2> names{"sfast", "efast"};
};
namespace edflow::davis {

struct EdflowConfig {
  // Unmodelled: EFAST has no LUT/FF formulas (docs/power.md); its timestamp
  // surface's BRAM18K is priced on its own (efast.sae.*, `resources`).
  Param<CornerDetector> corner_detector{
      CornerDetector::Sfast, "edflow.corner_detector",
      "corner PE before ABMOF: sfast (as built, §6.4.2) or efast (chapter 4: timestamp surface, "
      "100-200 ns per event, §4.4.3)",
      CornerDetector::Sfast, CornerDetector::Efast, Unit::none, Hw::unmodelled};
  ref::SfastConfig sfast;
  ref::AbmofConfig abmof;
  pe::SfastTiming sfast_timing;
  pe::AbmofTiming abmof_timing;
  pe::SliceMemoryTiming memory;
  pe::EdflowFifoDepths fifo;
  memory::EfastSaeLayout efast_sae;  // also the EFAST function's sensor size
  pe::EfastTiming efast_timing;

  template <class F>
  void visit(F&& f) const {
    f(corner_detector);
    efast_sae.visit(f);
    efast_timing.visit(f);
    sfast.visit(f);
    abmof.visit(f);
    sfast_timing.visit(f);
    abmof_timing.visit(f);
    memory.visit(f);
    fifo.visit(f);
  }
  bool efast() const { return corner_detector == CornerDetector::Efast; }
  ref::EfastConfig efast_config() const {
    ref::EfastConfig c;  // the streak lengths of §4.2
    c.width = efast_sae.sensor_width;
    c.height = efast_sae.sensor_height;
    return c;
  }
  // SFAST as the IP is built: the rotation parameters are one set for both
  // IPs (rotation.*, the tree binds ABMOF's), only the time compare is
  // SFAST's own (64-bit signed as built).
  ref::SfastConfig sfast_ip() const { return ref::with_shared_rotation(sfast, abmof); }
};


struct PlatformConfig {
  KernelConfig kernel;
  AerConfig aer;
  UsbConfig usb;
  PsConfig ps;
  Param<double> vga_frame_ms{10.0, "vga.frame_ms",
                             "duration of one VGA frame of EventStreamToConstantCntFrameStream, ms "
                             "(thesis §5.3.4: 10 ms by default, a register setting)",
                             0.001, 1e6, Unit::ms};
  Param<bool> edflow_enabled{true, "edflow.enabled", "the EDFLOW IPs (SFAST + ABMOF) are in the path",
                             false, true, Unit::none, Hw::unmodelled};
  EdflowConfig edflow;
  sim::StallConfig stall;  // a simulation what-if: no hardware

  template <class F>
  void visit(F&& f) const {
    kernel.visit(f);
    aer.visit(f);
    usb.visit(f);
    ps.visit(f);
    f(vga_frame_ms);
    f(edflow_enabled);
    edflow.visit(f);
    stall.visit(f);
  }
  // Rules across parameters; throws std::invalid_argument naming them.
  void validate() const;
};


}  // namespace edflow::davis
