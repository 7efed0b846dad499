#include "common/finding_registry.h"

#include <array>
#include <stdexcept>

namespace edflow {

namespace {

// The as-built quirks (reference/finding_log.cpp raises them, one Quirk
// each, in this order), then the platform's limits and warnings.
constexpr std::array kFindings{
    FindingInfo{"sfast.ring_read_out_of_range", "edflow.sfast.rw_sae",
                "SFAST reads ring pixels outside its slice copy (coordinates wrap in 10 bits) for an event "
                "near the border; the C model reads out of bounds, the result is discarded",
                Severity::Quirk},
    FindingInfo{"sfast.write_out_of_range", "edflow.sfast.rw_sae",
                "an event address lies outside SFAST's slice memory (512x512 as built); the C model writes out of bounds",
                Severity::Quirk},
    FindingInfo{"sfast.events_out_doubled", "edflow.sfast.combine_output",
                "SFAST's events-out status counter (0x24) adds 2 per event", Severity::Quirk},
    FindingInfo{"abmof.slice_read_out_of_range", "edflow.abmof.rw_slices",
                "ABMOF reads a block pixel outside its slice arrays (10-bit index wrap near the border); the "
                "C model reads out of bounds, the scale is flagged invalid",
                Severity::Quirk},
    FindingInfo{"abmof.write_out_of_range", "edflow.abmof.rw_slices",
                "an event address lies outside ABMOF's slice arrays; the C model writes out of bounds",
                Severity::Quirk},
    FindingInfo{"abmof.area_out_of_range", "edflow.abmof.rotate_slice",
                "an event address lies outside the 32x32 area counters; the C model indexes out of bounds",
                Severity::Quirk},
    FindingInfo{"abmof.reorder_read_out_of_range", "edflow.abmof.reorder_scale0",
                "reOrderStreamScale0 reads tagBlockCol[31..32] (NPC padding past the 31 columns) at search "
                "offsets 5 and 6; the columns are masked later",
                Severity::Quirk},
    FindingInfo{"abmof.valid_count_9bit_wrap", "edflow.abmof.accumulate",
                "a block's 9-bit valid-pixel count wrapped (a 25x25 block can hold 625 non-zero pixels)",
                Severity::Quirk},
    FindingInfo{"abmof.zero_count_inner_loop", "edflow.abmof.accumulate",
                "scales 0 and 1 add the reference block's non-zero count once per y offset (7 times)",
                Severity::Quirk},
    FindingInfo{"abmof.zero_count_changed_validity", "edflow.abmof.accumulate",
                "the 7-fold reference non-zero count made a block valid that the intended count rejects",
                Severity::Quirk},
    FindingInfo{"abmof.delta_ts_9bit_wrap", "edflow.abmof.rotate_slice",
                "the last-rotation delta-ts status (0x18, (t - t_last) >> 9) overflowed its 9 bits",
                Severity::Quirk},
    FindingInfo{"abmof.feedback_sum_16bit_wrap", "edflow.abmof.feedback",
                "the feedback vector count or radius sum (0x30/0x38) wrapped at 16 bits", Severity::Quirk},
    FindingInfo{"abmof.result_bits_unassigned", "edflow.abmof.feedback",
                "bits 16..11 of ABMOF's 17-bit result word are never assigned (undefined on the bus)",
                Severity::Quirk},
    FindingInfo{"abmof.invalid_scale_seeds_next", "edflow.abmof.init_offset",
                "a scale whose blocks were all rejected (offset code 0x3f) still seeds the next scale with "
                "an initial offset of +8 px",
                Severity::Quirk},
    FindingInfo{"abmof.rotation_before_clear", "edflow.abmof.rw_slices",
                "with the background clear state machine (§6.4.1) a slice rotation came before the spare "
                "slice was cleared: the new slice t starts with dirty words (stale counts)",
                Severity::Quirk},
    FindingInfo{"abmof.rotation_stalled_for_clear", "edflow.abmof.rw_slices",
                "with the background clear state machine (§6.4.1) a slice rotation came before the spare "
                "slice was cleared and waited for the clear (RWSlices stalled)",
                Severity::Quirk},
    FindingInfo{"usb.packet_exceeds_usb2_bulk_max", "the USB bulk link (top.usb)",
                "a bulk IN packet is larger than the 512 bytes USB 2.0 high speed allows (the message gives "
                "its size and the as-built limit)",
                Severity::Limit,
                "bulk IN packet of {bytes} bytes: USB 2.0 high speed allows at most {usb2_max} bytes per bulk "
                "packet (as built the limit is {as_built_max})"},
    FindingInfo{"power.exceeds_device", "top",
                "the modelled IPs need more of a resource (LUT, FF, BRAM18K, DSP) than the device has: the "
                "design does not fit",
                Severity::Limit,
                "the modelled IPs need {needed:.0f} {resource} but the {device} has {available:.0f} "
                "({percent:.0f} %): the design does not fit"},
    FindingInfo{"platform.sensor_larger_than_ip", "top.edflow",
                "the input's sensor is larger than the EDFLOW IPs are built for: events beyond it get no "
                "corner or flow (--sensor rebuilds the IPs)",
                Severity::Warning,
                "the input is {width}x{height} but the EDFLOW IPs are built for {ip_width}x{ip_height}: events "
                "beyond that get no corner or flow; --sensor {width}x{height} rebuilds the IPs for it"},
};

}  // namespace

const char* severity_name(Severity s) {
  switch (s) {
    case Severity::Quirk: return "quirk";
    case Severity::Limit: return "limit";
    case Severity::Warning: return "warning";
  }
  return "?";
}

std::span<const FindingInfo> finding_registry() { return kFindings; }

const FindingInfo& finding_info(std::string_view code) {
  for (const FindingInfo& f : kFindings)
    if (code == f.code) return f;
  throw std::logic_error("finding " + std::string(code) + " is not declared in common/finding_registry.cpp");
}

std::string finding_message_of(std::string_view code, fmt::format_args values) {
  const FindingInfo& f = finding_info(code);
  if (!f.message) return f.summary;
  try {
    return fmt::vformat(f.message, values);
  } catch (const fmt::format_error& e) {
    throw std::logic_error("finding " + std::string(code) + ": the values given do not fill its message (" +
                           e.what() + ")");
  }
}

std::string findings_markdown() {
  std::string s =
      "# Findings\n\n"
      "Every finding the tool can emit (a report's `findings`), generated from\n"
      "`common/finding_registry.cpp`; `tests/common` fails when this file differs\n"
      "(`EDFLOW_UPDATE_GENERATED=1` rewrites it). `edflow-vp findings` prints the same table.\n"
      "Severity: quirk (the as-built hardware misbehaves), limit (a standard or the device\n"
      "is exceeded), warning (the configuration or input loses information).\n\n"
      "The report's message is the meaning, or the template given, filled with the run's values.\n\n"
      "| code | place | severity | meaning |\n|---|---|---|---|\n";
  for (const FindingInfo& f : kFindings)
    s += std::string("| `") + f.code + "` | " + f.place + " | " + severity_name(f.severity) + " | " +
         f.summary + (f.message ? std::string(". Message: `") + f.message + "`" : std::string()) + " |\n";
  return s;
}

}  // namespace edflow
