#include "reference/golden_row.h"

#include <iterator>

#include <fmt/compile.h>
#include <fmt/format.h>

namespace edflow::ref {

// Formats compiled at build time (FMT_COMPILE: no format string parsed per
// row) into a stack buffer, one fwrite per row: the same bytes as printf's
// %lld/%d/%u, which took a fifth of a golden run.
void write_golden_row(std::FILE* f, int64_t index, bool corner, const AbmofResult* a) {
  fmt::memory_buffer b;
  const auto i = static_cast<long long>(index);
  const int c = corner ? 1 : 0;
  if (!a)
    fmt::format_to(std::back_inserter(b), FMT_COMPILE("{},{},,,,,\n"), i, c);
  else if (a->valid)
    fmt::format_to(std::back_inserter(b), FMT_COMPILE("{},{},{},{},1,{},{}\n"), i, c,
                   unsigned(a->word), a->rotation ? 1 : 0, a->ofx, a->ofy);
  else
    fmt::format_to(std::back_inserter(b), FMT_COMPILE("{},{},{},{},0,,\n"), i, c, unsigned(a->word),
                   a->rotation ? 1 : 0);
  std::fwrite(b.data(), 1, b.size(), f);
}

}  // namespace edflow::ref
