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

#include <fmt/format.h>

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
  const char* summary;  // one sentence
  Severity severity;
  // The report's message, a fmt template of named values the producer
  // passes ("{bytes}"); nullptr: the summary is the message.
  const char* message = nullptr;
};

std::span<const FindingInfo> finding_registry();
// The entry of code; std::logic_error naming it if none (a producer bug).
const FindingInfo& finding_info(std::string_view code);

// The report's message of a finding of `code`: its entry's message with the
// values the producer passes as fmt::arg("name", value) (the summary if the
// entry has none). std::logic_error naming the code if the values do not
// fill the template (a producer bug).
std::string finding_message_of(std::string_view code, fmt::format_args values);
template <class... Values>
std::string finding_message(std::string_view code, const Values&... values) {
  return finding_message_of(code, fmt::make_format_args(values...));
}

// The registry as docs/findings.md holds it.
std::string findings_markdown();

}  // namespace edflow
