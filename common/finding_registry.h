// Every finding the tool can emit, declared once (code, place, one
// sentence, severity) in one table: finding_registry.cpp. Producers refer
// to their entry by code (finding_info throws for a code not declared, so
// an undeclared finding cannot be emitted); `edflow-vp findings` lists the
// table and docs/findings.md is generated from it (tests/common checks both,
// and that every code a producer names is declared).
#pragma once
#include <span>
#include <string>
#include <string_view>

namespace edflow {

enum class Severity {
  Quirk,    // the as-built hardware misbehaves (what the tool is for)
  Limit,    // a standard or a device limit is exceeded
  Warning,  // the configuration or the input loses information
};

const char* severity_name(Severity s);  // "quirk", "limit", "warning"

struct FindingInfo {
  const char* code;     // stable identifier, "abmof.valid_count_9bit_wrap"
  const char* place;    // the block that reports it (where the report's place is dynamic: its kind)
  const char* summary;  // one sentence; a report's message may add the figures of the run
  Severity severity;
};

std::span<const FindingInfo> finding_registry();
// The entry of code; std::logic_error naming it if none (a producer bug).
const FindingInfo& finding_info(std::string_view code);

// The registry as docs/findings.md holds it.
std::string findings_markdown();

}  // namespace edflow
