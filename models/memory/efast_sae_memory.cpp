#include "models/memory/efast_sae_memory.h"

#include <stdexcept>

namespace edflow::memory {

void EfastSaeLayout::validate() const {
  require(row_words >= sensor_width, row_words.name(), "must be at least efast.sensor_width (" +
                                                           std::to_string(sensor_width.get()) + ")");
}

BankedArray efast_sae_array(const EfastSaeLayout& layout) {
  layout.validate();
  const int64_t ppw = layout.pixels_per_word;
  const int64_t rows = (layout.sensor_height + ppw - 1) / ppw;
  ArraySpec spec;
  spec.name = "efast.sae";
  spec.dims = {layout.polarities.get(), rows * ppw, layout.row_words.get()};
  spec.element_bits = kEfastTimestampBits;
  spec.ports = layout.ports;
  if (layout.polarities > 1) spec.partitions.push_back({1, Split::Complete, 0});
  if (ppw > 1) spec.reshapes.push_back({2, Split::Cyclic, ppw});
  return BankedArray(std::move(spec));
}

double efast_sae_utilisation(const BankedArray& sae) {
  return sae.bank_mapping().utilisation(sae.stored_bits() / sae.banks());
}

}  // namespace edflow::memory
