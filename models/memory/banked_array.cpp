#include "models/memory/banked_array.h"

#include <stdexcept>

namespace edflow::memory {

namespace {

int64_t ceil_div(int64_t a, int64_t b) { return (a + b - 1) / b; }

int64_t factor_of(const Directive& d, int64_t n) {
  return d.split == Split::Complete ? n : d.factor;
}

// Position of index i along a dimension of n elements split by d into f parts.
struct Split2 {
  int64_t part, rest;
};
Split2 split_index(const Directive& d, int64_t n, int64_t f, int64_t i) {
  if (d.split == Split::Block) {
    const int64_t chunk = ceil_div(n, f);
    return {i / chunk, i % chunk};
  }
  return {i % f, i / f};  // cyclic (and complete)
}

}  // namespace

BankedArray::BankedArray(ArraySpec spec) : spec_(std::move(spec)) {
  const auto fail = [this](const std::string& why) {
    throw std::invalid_argument("array " + spec_.name + ": " + why);
  };
  if (spec_.dims.empty() || spec_.element_bits < 1) fail("needs dimensions and element bits");
  const size_t nd = spec_.dims.size();
  bank_count_.assign(nd, 1);
  lane_count_.assign(nd, 1);
  for (auto d : spec_.dims)
    if (d < 1) fail("a dimension is below 1");
  for (const auto* list : {&spec_.partitions, &spec_.reshapes})
    for (const auto& d : *list) {
      if (d.dim < 1 || static_cast<size_t>(d.dim) > nd) fail("directive on a missing dimension");
      const auto k = static_cast<size_t>(d.dim - 1);
      const int64_t f = factor_of(d, spec_.dims[k]);
      if (f < 1 || f > spec_.dims[k]) fail("factor outside [1, dimension size]");
      auto& slot = list == &spec_.partitions ? bank_count_[k] : lane_count_[k];
      if (slot != 1 || bank_count_[k] * lane_count_[k] != 1)
        fail("two directives on dimension " + std::to_string(d.dim));
      slot = f;
    }
  bank_dims_.resize(nd);
  for (size_t k = 0; k < nd; ++k) {
    bank_dims_[k] = ceil_div(spec_.dims[k], bank_count_[k] * lane_count_[k]);
    banks_ *= bank_count_[k];
    lanes_ *= lane_count_[k];
    depth_ *= bank_dims_[k];
  }
  mapping_ = map_to_bram18k(depth_, word_bits(), spec_.ports);
}

int64_t BankedArray::elements_per_cycle() const {
  return banks_ * ports_per_cycle(spec_.ports) * lanes_;
}

int64_t BankedArray::stored_bits() const {
  int64_t n = spec_.element_bits;
  for (auto d : spec_.dims) n *= d;
  return n;
}

Location BankedArray::locate(const std::vector<int64_t>& index) const {
  if (index.size() != spec_.dims.size())
    throw std::invalid_argument("array " + spec_.name + ": index has the wrong rank");
  Location loc;
  const auto directive = [](const std::vector<Directive>& list, size_t k) {
    for (const auto& d : list)
      if (static_cast<size_t>(d.dim - 1) == k) return d;
    return Directive{static_cast<int>(k + 1), Split::Cyclic, 1};
  };
  for (size_t k = 0; k < index.size(); ++k) {
    const int64_t n = spec_.dims[k];
    if (index[k] < 0 || index[k] >= n)
      throw std::out_of_range("array " + spec_.name + ": index out of range");
    const auto p = split_index(directive(spec_.partitions, k), n, bank_count_[k], index[k]);
    const int64_t n_in_bank = ceil_div(n, bank_count_[k]);
    const auto r = split_index(directive(spec_.reshapes, k), n_in_bank, lane_count_[k], p.rest);
    loc.bank = loc.bank * bank_count_[k] + p.part;
    loc.lane = loc.lane * lane_count_[k] + r.part;
    loc.address = loc.address * bank_dims_[k] + r.rest;
  }
  return loc;
}

std::vector<BramBank> BankedArray::make_banks() const {
  std::vector<BramBank> out;
  out.reserve(static_cast<size_t>(banks_));
  for (int64_t b = 0; b < banks_; ++b)
    out.emplace_back(BramBankSpec{spec_.name + "[" + std::to_string(b) + "]", depth_, word_bits(),
                                  spec_.ports});
  return out;
}

}  // namespace edflow::memory
