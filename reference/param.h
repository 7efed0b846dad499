// The reference library's parameters are the project-wide Param (moved to
// common/ so the platform, the models and the command line share it).
#pragma once
#include "common/param.h"

namespace edflow::ref {
using edflow::Param;
using edflow::require;
}  // namespace edflow::ref
