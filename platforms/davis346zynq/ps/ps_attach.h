// Puts the PS subsystem beside an elaborated virtual camera: its master
// port onto the camera's AXI4-Lite interconnect, its clock onto the PL's
// register sets, the console to a terminal or a script. Without a console
// or a script nothing is built and the camera runs on its reset
// configuration, exactly as without a PS.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "io/event_stream.h"
#include "io/replay_filter.h"

#include "models/bus/register_write_log.h"
#include "platforms/davis346zynq/ps/ps_bridge.h"
#include "platforms/davis346zynq/ps/ps_iss.h"
#include "platforms/davis346zynq/ps/ps_subsystem.h"
#include "platforms/davis346zynq/pl/usb_control_endpoint.h"

namespace edflow::davis {

class Davis346Zynq;

struct PsRunOptions {
  bool console = false;     // the A.5 menu on this terminal (stdin/stdout), paced to real time
  std::string script;       // a console script file (ps_console_script.h)
  int bridge_port = -1;     // >= 0: open the socket bridge there (0: any free port)
  // SD-card playback: the card's files (file 0, 1, ...), read through the
  // run's reader and replay options; boot_playback: the camera starts in
  // playback mode (the stream switch set before the firmware boots).
  std::vector<std::string> sd_files;
  bool boot_playback = false;
  io::ReaderOptions reader;
  io::ReplayOptions replay;
  std::string usb_control;  // host EP0 vendor requests at simulated times (usb_control_script.h)
  std::string firmware_elf; // an ARM build of the firmware to run on the ISS (empty: the host build)
  bool wanted() const {
    return console || !script.empty() || bridge_port >= 0 || !sd_files.empty() || boot_playback ||
           !usb_control.empty();
  }
};

class PsAttachment {
 public:
  PsAttachment(Davis346Zynq& top, const PsConfig& cfg, const PsRunOptions& opt);
  PsSubsystem& subsystem() { return *sub_; }
  nlohmann::json report() const;
  // The EDFLOW configuration writes: issued, accepted, first used.
  const bus::RegisterWriteLog& register_writes() const { return writes_; }
  // Why the SD card could not be read on (empty: it could).
  std::string sd_error() const { return sd_ ? sd_->error() : std::string(); }
  // Why the ARM firmware stopped with an error (empty: it did not).
  std::string firmware_error() const { return iss_ ? iss_->error() : std::string(); }
  bool firmware_interrupted() const { return iss_ && iss_->interrupted(); }

 private:
  void end_playback_when_idle(Davis346Zynq& top);
  bus::RegisterWriteLog writes_;  // of the IP's register sets, which outlive it

  PlControlRegisters* pl_ = nullptr;  // the camera's (play and display mode)
  Davis346Zynq* top_ = nullptr;
  std::unique_ptr<SdCard> sd_;
  std::unique_ptr<PsSubsystem> sub_;
  std::unique_ptr<PsBridge> bridge_;
  std::unique_ptr<UsbControlEndpoint> usb_ep0_;
  std::unique_ptr<PsIss> iss_;
};

// nullptr when opt asks for neither a console nor a script.
std::unique_ptr<PsAttachment> attach_ps(Davis346Zynq& top, const PsConfig& cfg,
                                        const PsRunOptions& opt);

}  // namespace edflow::davis
