// The untimed EDFLOW pipeline as in the block design: each event goes into
// SFAST, SFAST's event and corner flag go into ABMOF (the flag as ABMOF's
// control input). This is the reference run the timed platform must equal,
// and what `edflow-vp golden` writes out.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "reference/abmof_as_built.h"
#include "reference/sfast_as_built.h"

namespace edflow::ref {

// The two IPs rotate alike (each has its own copy of the area logic, as
// built): one set of rotation parameters, ABMOF's, drives both; only the
// time compare differs (SFAST's is 64-bit signed as built).
inline SfastConfig with_shared_rotation(SfastConfig sfast, const AbmofConfig& abmof) {
  sfast.rotation = abmof.rotation;
  sfast.rotation.unsigned_time_compare = false;
  return sfast;
}

// The untimed pipeline's configuration. The variants (as built, the
// thesis's) are TOML files over the camera's parameter tree
// (scenarios/variants/); this is what the tree's functional part fills.
struct EdflowConfig {
  SfastConfig sfast;  // its rotation is abmof.rotation (with_shared_rotation)
  AbmofConfig abmof;
  uint32_t sfast_register = 0;  // SFAST config register 0x10 (0: forward all, internal thresholds)
  uint32_t abmof_register = 0;  // ABMOF config register 0x10
};

struct EdflowRow {
  int64_t index = 0;
  SfastResult sfast;
  bool abmof_ran = false;  // false when SFAST's filter mode dropped the event
  AbmofResult abmof;
};

class EdflowReference {
 public:
  explicit EdflowReference(const EdflowConfig& cfg = {}, FindingSink sink = {});
  // The blocks point at log_: a copy would report into the original.
  EdflowReference(const EdflowReference&) = delete;
  EdflowReference& operator=(const EdflowReference&) = delete;
  EdflowRow process(const Event& e);

  const SfastAsBuilt& sfast() const { return sfast_; }
  const AbmofAsBuilt& abmof() const { return abmof_; }
  const FindingLog& findings() const { return log_; }
  int64_t events() const { return next_index_; }

 private:
  FindingLog log_;  // declared first: the blocks keep a pointer to it
  SfastAsBuilt sfast_;
  AbmofAsBuilt abmof_;
  int64_t next_index_ = 0;
};

}  // namespace edflow::ref
