// EFAST (§4.2) for the accuracy comparisons: the untimed function lives in
// reference/efast.h, shared with the timed EFAST PEs of the platform.
#pragma once
#include "reference/efast.h"

namespace edflow::metrics {

using ref::Efast;
using ref::EfastConfig;

}  // namespace edflow::metrics
