// An HLS array and what its ARRAY_PARTITION / ARRAY_RESHAPE pragmas make of
// it (§4.3.3, Listing 4.1): partition splits one dimension into separate
// banks (more ports per cycle, more primitives); reshape packs elements of
// one dimension into a wider word (more elements per access, fewer words).
// Semantics as in Vivado HLS (UG902):
//   partition cyclic f: element i -> bank i % f, index i / f
//   partition block f:  element i -> bank i / ceil(n/f), index i % ceil(n/f)
//   complete:           f = n (cyclic)
//   reshape cyclic f:   element i -> word i / f, lane i % f
//   reshape block f:    element i -> word i % ceil(n/f), lane i / ceil(n/f)
// Dimensions are numbered from 1 as in the pragmas.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "models/memory/bram_bank.h"

namespace edflow::memory {

enum class Split { Cyclic, Block, Complete };

struct Directive {
  int dim = 1;  // 1-based
  Split split = Split::Complete;
  int64_t factor = 0;  // ignored for Complete
};

struct ArraySpec {
  std::string name;
  std::vector<int64_t> dims;  // outermost first, as declared in C
  int element_bits = 0;
  PortMode ports = PortMode::TrueDual;
  std::vector<Directive> partitions;  // at most one per dimension
  std::vector<Directive> reshapes;    // at most one per dimension
};

struct Location {
  int64_t bank = 0;
  int64_t address = 0;  // word address inside the bank
  int64_t lane = 0;     // element position inside the word
};

class BankedArray {
 public:
  // Throws std::invalid_argument naming the array for an impossible spec.
  explicit BankedArray(ArraySpec spec);

  const ArraySpec& spec() const { return spec_; }
  int64_t banks() const { return banks_; }
  int64_t bank_depth() const { return depth_; }          // words per bank
  int word_bits() const { return spec_.element_bits * static_cast<int>(lanes_); }
  int64_t elements_per_word() const { return lanes_; }
  // Elements the array can deliver in one cycle when every access hits a
  // different bank port: banks x ports x elements per word.
  int64_t elements_per_cycle() const;
  // The reduced dimensions of one bank, e.g. {240, 90} after reshape 2 on dim 2.
  const std::vector<int64_t>& bank_dims() const { return bank_dims_; }
  const Bram18kMapping& bank_mapping() const { return mapping_; }
  int64_t bram18k() const { return banks_ * mapping_.primitives(); }
  int64_t stored_bits() const;  // bits of the C array (no padding)
  Location locate(const std::vector<int64_t>& index) const;
  // One BramBank per bank, for port accounting.
  std::vector<BramBank> make_banks() const;

 private:
  ArraySpec spec_;
  std::vector<int64_t> bank_count_;  // per dim: banks it is split into
  std::vector<int64_t> lane_count_;  // per dim: elements packed per word
  std::vector<int64_t> bank_dims_;
  int64_t banks_ = 1, depth_ = 1, lanes_ = 1;
  Bram18kMapping mapping_;
};

}  // namespace edflow::memory
