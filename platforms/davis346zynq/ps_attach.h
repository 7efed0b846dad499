// Puts the PS subsystem beside an elaborated virtual camera: its register
// files onto the EDFLOW IPs' register sets, the console to a terminal or a
// script. Without a console or a script nothing is built and the camera
// runs on its reset configuration, exactly as without a PS.
#pragma once
#include <memory>
#include <string>

#include "platforms/davis346zynq/ps_bridge.h"
#include "platforms/davis346zynq/ps_subsystem.h"

namespace edflow::davis {

class Davis346Zynq;

struct PsRunOptions {
  bool console = false;     // the A.5 menu on this terminal (stdin/stdout), paced to real time
  std::string script;       // a console script file (ps_console_script.h)
  int bridge_port = -1;     // >= 0: open the socket bridge there (0: any free port)
  bool wanted() const { return console || !script.empty() || bridge_port >= 0; }
};

class PsAttachment {
 public:
  // pl_mhz: the PL clock (interconnect and slaves), the camera's clock_mhz.
  PsAttachment(Davis346Zynq& top, const PsConfig& cfg, double pl_mhz, const PsRunOptions& opt);
  PsSubsystem& subsystem() { return *sub_; }
  nlohmann::json report() const;

 private:
  // Register sets for a camera without the EDFLOW IPs (edflow.enabled =
  // false): the firmware still finds its registers, nothing reads them.
  std::unique_ptr<pe::SfastRegisters> own_sfast_;
  std::unique_ptr<pe::AbmofRegisters> own_abmof_;
  PlControlRegisters pl_;
  sim::ClockDomain pl_clk_;
  std::unique_ptr<PsSubsystem> sub_;
  std::unique_ptr<PsBridge> bridge_;
};

// nullptr when opt asks for neither a console nor a script.
std::unique_ptr<PsAttachment> attach_ps(Davis346Zynq& top, const PsConfig& cfg, double pl_mhz,
                                        const PsRunOptions& opt);

}  // namespace edflow::davis
