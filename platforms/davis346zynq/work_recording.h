// `run --record-work FILE`: the work trace of the back end
// (retime/work_trace.h), keyed to the run's input, replay window and
// scale and effective parameters, written by the output packer as it
// takes each event from the EDFLOW IP, finished with what the run
// measured elsewhere (the rest of the platform keeps its recorded timing
// in a re-timing).
#pragma once
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "retime/chain_retimer.h"
#include "retime/work_trace.h"
#include "sim/tick.h"

namespace edflow::io {
struct ReplayOptions;
}

namespace edflow::davis {

class Davis346Zynq;
struct PlatformConfig;

// What a trace is keyed to besides the parameters: the input (its path,
// size and SHA-256 of data_path, the file read: a named pipe's copy), or
// the generator's spec, and the replay options.
nlohmann::json work_source_key(const std::string& input, const std::string& data_path,
                               const std::string& generate, const io::ReplayOptions& replay);

// The key of a trace for a run of `effective` parameters (the report's
// config section) on `source` (work_source_key).
nlohmann::json work_trace_key(const nlohmann::json& source, const nlohmann::json& effective,
                              const std::string& variant, const PlatformConfig& cfg);

// Opens the trace and hands it to the packer. Throws std::invalid_argument
// for a run the re-timer cannot replay (the PS running, EDFLOW off, words
// dropped at the USB FIFO).
std::unique_ptr<retime::WorkTraceWriter> start_work_recording(const std::string& path, const nlohmann::json& key,
                                                              const PlatformConfig& cfg, Davis346Zynq& top,
                                                              bool with_ps);

// The footer from the finished run's report, and the file put in place.
void finish_work_recording(retime::WorkTraceWriter& w, const nlohmann::json& report);

// The EDFLOW IP's timing parameters and structure of a configuration, for
// the chain re-timer.
retime::ChainParams chain_params(const PlatformConfig& cfg);

// "" if the trace's key is the one of this run, else the first difference.
std::string work_key_difference(const nlohmann::json& trace_key, const nlohmann::json& run_key);

}  // namespace edflow::davis
