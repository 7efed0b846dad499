#include "platforms/davis346zynq/register_map.h"

#include <algorithm>

namespace edflow::davis {

std::vector<const bus::BlockSpec*> register_map() {
  std::vector<const bus::BlockSpec*> all{&sfast_block(),         &abmof_block(),
                                         &event_mux_block(),     &stream_switch_block(),
                                         &stream_duplicate_block(), &events_generator_block()};
  std::sort(all.begin(), all.end(), [](auto* a, auto* b) { return a->base < b->base; });
  return all;
}

}  // namespace edflow::davis
