// The re-timer of the back end (issue 22): replays a work trace
// (work_trace.h) through the output packer, the USB FIFO, the USB bulk link
// and the host for other back-end timing parameters, without SystemC and
// without re-running the rest of the platform. It times items with the
// FIFO rules of sim/fifo_timing.h and sim/fifo_occupancy.h, the PE rules of
// sim/pe_rules.h and the packer's and link's own formulas
// (platforms/davis346zynq/pl/output_packer_timing.h,
// models/bus/usb_link_timing.h): the ones the SystemC blocks use.
//
// Covered: the parameters of kCovered. Everything before the EDFLOW IP's
// output FIFO keeps its recorded timing, which holds as long as the IP
// writes every event into that FIFO when it did in the recorded run: a
// configuration that would hold the IP back longer (a full output FIFO),
// or release it earlier from a wait the recording had, changes the IP's
// timing and so possibly the function upstream (a DVS FIFO drop, an ABMOF
// skip). The re-timer stops at the first such event and says so; the
// caller then needs a full run.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "retime/work_trace.h"
#include "sim/time.h"

namespace edflow::retime {

// The back end's parameters a re-timing may change.
// With them the PL clock (clock_mhz), which times every PE of the front
// end, the IP and the back end (the USB link keeps the ULPI clock).
inline const std::vector<std::string> kBackEndCovered = {
    "usb.fifo_depth",       "usb.throttle_level",        "usb.bandwidth_mbyte_s",
    "usb.max_packet_bytes", "usb.packet_overhead_bytes", "edflow.fifo.output", "clock_mhz"};
// The EDFLOW IP's (chain_retimer.h): its FIFOs' depths, the IP input's
// full level, SFAST's and ABMOF's cycle parameters, ColSad's NPC, and the
// slice RAMs' ports (RWSlices' closed-form schedule takes them; with the
// incremental clear a recording requires, they time the same clears and
// column reads and change no value). Not abmof.timing.radius: the search
// radius is the matcher's (its offsets, the b + 2r columns read and the
// words cleared per matched event), fixed at 3 in the simulated camera,
// which refuses any other (a what-if of the resource estimate only).
inline const std::vector<std::string> kChainCovered = {
    "edflow.fifo.ip_input", "edflow.fifo.ip_throttle", "edflow.fifo.sfast_stream", "edflow.fifo.abmof_input",
    "edflow.fifo.abmof_event", "edflow.fifo.abmof_column", "sfast.timing.pre_ii", "sfast.timing.pre_rotation_ii",
    "sfast.timing.rw_ii", "sfast.timing.npc", "sfast.timing.condition2_cycles", "sfast.timing.combine_cycles",
    "abmof.timing.rotator_ii", "abmof.timing.rotator_rotation_ii", "abmof.timing.rw_idle_overhead",
    "abmof.timing.rw_overhead", "abmof.timing.reorder_overhead", "abmof.timing.colsad_overhead",
    "abmof.timing.rowsum_overhead", "abmof.timing.findmin_overhead", "abmof.timing.feedback_ii",
    "abmof.timing.feedback_rotation_ii", "abmof.timing.stream_lead", "match.npc", "memory.ports"};
// The front end's (front_end_retimer.h): the AER handshake cycles, the
// sensor's backlog, the DVS FIFO's depth and almost-full margin.
inline const std::vector<std::string> kFrontCovered = {
    "aer.sensor_backlog", "aer.row_cycles", "aer.col_cycles", "aer.second_col_cycles",
    "aer.dvs_fifo_depth", "aer.dvs_fifo_almost_full"};
// Every parameter a re-timing may change; every other must stay as recorded.
inline const std::vector<std::string> kCovered = [] {
  std::vector<std::string> all = kBackEndCovered;
  all.insert(all.end(), kChainCovered.begin(), kChainCovered.end());
  all.insert(all.end(), kFrontCovered.begin(), kFrontCovered.end());
  return all;
}();
// A parameter name of kCovered (an element "name[i]" counts as its array).
inline bool is_covered(const std::string& name) {
  const std::string base = name.substr(0, name.find('['));
  for (const auto& n : kCovered)
    if (n == base) return true;
  return false;
}

// The report FIFOs and PEs a re-timing computes (the rest is recorded).
inline constexpr const char* kOutputFifo = "top.edflow.abmof_output";
inline constexpr const char* kUsbFifo = "top.usb_fifo";
inline constexpr const char* kPacker = "top.output_packer";
inline constexpr const char* kUsbLink = "top.usb";
inline constexpr const char* kHost = "top.host";

struct BackEndParams {
  int usb_fifo_depth = 16384;
  int usb_throttle_level = 10001;
  double usb_bandwidth_mbyte_s = 40.0;
  int usb_max_packet_bytes = 1024;
  int usb_packet_overhead_bytes = 20;
  int output_fifo_depth = 20;
  double clock_mhz = 100.0;  // the PL clock
  // Its period as the platform rounds it (sim::ClockDomain).
  sim::Tick pl_period() const { return sim::ClockDomain(clock_mhz).period(); }
};

// The recorded values, then `sets` ("name=value") over them; sets of the
// chain's parameters (kChainCovered) are left to chain_params. Throws
// std::invalid_argument for a parameter not in kCovered (naming what is
// covered) or a value out of its range.
BackEndParams back_end_params(const WorkTrace& t, const std::vector<std::string>& sets);

// Where the function (or the timing before the IP's output) would change.
struct Change {
  uint64_t event_index = 0;  // the input event's index (as the report's drops count it)
  uint64_t ip_output = 0;    // the n-th event leaving the IP
  std::string place;
  std::string reason;
};

struct Retimed {
  // Report-shaped (run, fifos, pes, drops, output.host, stats of the
  // back end's blocks); only when !changed.
  nlohmann::json report;
  std::optional<Change> changed;
  uint64_t events = 0;
};

// The back end alone, fed the IP's recorded output times: valid only with
// the chain's parameters (kChainCovered) as recorded (retime_chain covers
// both; the bench compares the two).
Retimed retime_back_end(const WorkTrace& t, const BackEndParams& p);

}  // namespace edflow::retime
