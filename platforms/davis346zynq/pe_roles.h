// The PEs the tools read from a report, by what they do in the camera. The
// platform builds these PEs under these names (edflow/edflow_ip.cpp takes
// the local names from here), and apps (figures, sweeps) look a PE up by
// its role instead of spelling an instance path. Free of SystemC:
// tests/platform/pe_roles_test.cpp checks every role against a built
// platform.
#pragma once
#include <string>

namespace edflow::davis::pe_role {

// Local names, as the hierarchy (sim/block.h) nests them under the top.
inline constexpr const char* kTop = "top";
inline constexpr const char* kEdflow = "edflow";
inline constexpr const char* kSfast = "sfast";
inline constexpr const char* kEfast = "efast";
inline constexpr const char* kAbmof = "abmof";
inline constexpr const char* kAbmofInput = "dvs_interface";
inline constexpr const char* kFlowOutput = "density_check_and_feedback";
inline constexpr const char* kColSad = "col_sad";
inline constexpr const char* kCornerFirst = "pre_process_stream";  // SFAST's first PE
inline constexpr const char* kRwSae = "rw_sae";
inline constexpr const char* kCornerOutput = "output_combine";

// Appended, not "s" + std::to_string(s): that trips GCC 12's -Wrestrict
// false positive (the inlined insert at 0) in every includer.
inline std::string scale_block(int s) {
  std::string name = "s";
  name += std::to_string(s);
  return name;
}

// The EDFLOW IP (the bottleneck's by_module key).
inline std::string edflow_ip() { return std::string(kTop) + "." + kEdflow; }
inline std::string abmof() { return edflow_ip() + "." + kAbmof; }
// DVSInterface: the events ABMOF selects for matching ("selected").
inline std::string abmof_input() { return abmof() + "." + kAbmofInput; }
// DensityCheckAndFeedback: the IP's flow output ("valid_vectors").
inline std::string flow_output() { return abmof() + "." + kFlowOutput; }
// The block of ABMOF scale s; every PE of the scale is under it.
inline std::string abmof_scale(int s) { return abmof() + "." + scale_block(s); }
inline std::string col_sad(int s) { return abmof_scale(s) + "." + kColSad; }
// The corner detector's PEs: SFAST as built, EFAST in its place.
inline std::string sfast_pe(const char* local) { return edflow_ip() + "." + kSfast + "." + local; }
inline std::string efast_pe(const char* local) { return edflow_ip() + "." + kEfast + "." + local; }
inline std::string sfast_output() { return sfast_pe(kCornerOutput); }
inline std::string efast_output() { return efast_pe(kCornerOutput); }

}  // namespace edflow::davis::pe_role
