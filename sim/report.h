// The run report: JSON for scripts (with a schema version, the effective
// configuration, the input's hash, wall and simulated time) and a short
// summary for the terminal, both built from the model's own statistics.
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/finding.h"
#include "sim/first_occurrence.h"
#include "sim/run.h"

namespace edflow::sim {

inline constexpr int kReportSchemaVersion = 1;

struct Drop {
  std::string place;   // block that dropped or skipped
  std::string reason;  // e.g. "dvs_fifo_full"
  uint64_t count = 0;
  FirstOccurrence first;  // the first one: when, and which item
  const char* index_name = "event_index";  // what its index counts
};

struct ReportInput {
  std::string command;       // "run", ...
  std::string tool_version;
  std::string input_path;    // empty if none
  std::string input_data_path;  // where its bytes were read, if not there (a named pipe's copy)
  std::string input_format;
  nlohmann::json config;     // effective configuration
  uint64_t events_in = 0;    // events that entered the platform
  bool interrupted = false;
  RunOutcome outcome;
  std::vector<Drop> drops;
  std::vector<Finding> findings;
  nlohmann::json extra;      // model-specific sections (functional output, ...)
};

// SHA-256 of a file, hex; throws std::runtime_error if unreadable.
std::string sha256_file(const std::string& path);

nlohmann::json build_report(const ReportInput& in);
// The JSON text, invalid UTF-8 in strings replaced by U+FFFD (never throws).
std::string dump_json(const nlohmann::json& j, int indent = 2);
// Written whole or not at all (common/output_file.h); throws
// output::OutputError naming the path.
void write_report(const std::string& path, const nlohmann::json& report);
// A few lines a person reads: status, rates, the PEs and FIFOs that matter.
std::string human_summary(const nlohmann::json& report);

}  // namespace edflow::sim
