// One event's result in the golden layout (../shared/golden/README.md):
//   i,sfast_corner,abmof_word,rotation,valid,ofx,ofy
// written by `edflow-vp golden --out` (the untimed reference) and by
// `edflow-vp run --rows` (the timed platform's output packer), so that the
// two can be compared with cmp.
#pragma once
#include <cstdint>
#include <cstdio>

#include "reference/abmof_as_built.h"

namespace edflow::ref {

inline constexpr const char* kGoldenRowHeader = "i,sfast_corner,abmof_word,rotation,valid,ofx,ofy\n";

// abmof: null when SFAST's filter mode dropped the event (ABMOF saw
// nothing, the ABMOF columns stay empty).
void write_golden_row(std::FILE* f, int64_t index, bool corner, const AbmofResult* abmof);

}  // namespace edflow::ref
