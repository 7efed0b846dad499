// The BRAM18K mapping rule against the thesis's worked examples: Table 4.1
// (array_reshape of a 240x180x4 memory) and Table 4.2 (the same expanded to
// 256x256x4), every row: layout, primitives, utilisation.
#include <cmath>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "models/memory/banked_array.h"

using namespace edflow::memory;

namespace {

struct Row {
  int factor;
  const char* layout;  // width*height*bits per word, as printed
  int bram18k;
  double util;           // % of the original 240x180x4 memory
  double util_expanded;  // % of the 256x256x4 memory (Table 4.2 only)
};

// The reshape goes on the height when the factor divides it, else on the
// width: the dimension choice the thesis's layouts show (e.g. 8 -> 30*180).
BankedArray reshaped(int64_t w, int64_t h, int factor) {
  ArraySpec a;
  a.name = "sae";
  a.dims = {w, h};
  a.element_bits = 4;
  a.ports = PortMode::SimpleDual;
  a.reshapes = {{h % factor == 0 ? 2 : 1, Split::Cyclic, factor}};
  return BankedArray(a);
}

std::string layout(const BankedArray& a) {
  return fmt::format("{}*{}*{}", a.bank_dims()[0], a.bank_dims()[1], a.word_bits());
}

void check(const Row& r, int64_t w, int64_t h) {
  SCOPED_TRACE(fmt::format("reshape factor {}", r.factor));
  const auto a = reshaped(w, h, r.factor);
  EXPECT_EQ(layout(a), r.layout);
  EXPECT_EQ(a.bram18k(), r.bram18k);
  const double util = 100.0 * 240 * 180 * 4 / (a.bram18k() * kBram18kBits);
  // The thesis rounds to two decimals; one entry (29 BRAMs: 32.327 %) is
  // printed truncated as 32.32, so allow the truncation too.
  EXPECT_TRUE(std::round(util * 100) / 100 == r.util || std::floor(util * 100) / 100 == r.util)
      << util << " vs " << r.util;
  if (r.util_expanded > 0) {
    EXPECT_NEAR(100.0 * a.stored_bits() / (a.bram18k() * kBram18kBits), r.util_expanded, 0.005);
  }
}

}  // namespace

TEST(Bram18k, Table41ReshapeOf240x180x4) {
  const Row rows[] = {
      {1, "240*180*4", 16, 58.59, 0},   {2, "240*90*8", 16, 58.59, 0},
      {4, "240*45*16", 16, 58.59, 0},   {5, "240*36*20", 20, 46.88, 0},
      {6, "240*30*24", 12, 78.13, 0},   {8, "30*180*32", 16, 58.59, 0},
      {9, "240*20*36", 18, 52.08, 0},   {10, "240*18*40", 20, 46.88, 0},
      {12, "240*15*48", 12, 78.13, 0},  {15, "240*12*60", 15, 62.50, 0},
      {16, "15*180*64", 16, 58.59, 0},  {18, "240*10*72", 18, 52.08, 0},
      {20, "240*9*80", 20, 46.88, 0},   {24, "10*180*96", 11, 85.23, 0},
      {30, "240*6*120", 14, 66.96, 0},  {48, "5*180*192", 11, 85.23, 0},
      {36, "240*5*144", 16, 58.59, 0},  {90, "240*2*360", 10, 93.75, 0},
      {120, "2*180*480", 14, 66.96, 0}, {180, "240*1*720", 20, 46.88, 0},
      {240, "1*180*960", 27, 34.72, 0}};
  for (const auto& r : rows) check(r, 240, 180);
}

TEST(Bram18k, Table42ReshapeOf256x256x4) {
  const Row rows[] = {{1, "256*256*4", 16, 58.59, 88.89},  {2, "256*128*8", 16, 58.59, 88.89},
                      {4, "256*64*16", 16, 58.59, 88.89},  {8, "256*32*32", 16, 58.59, 88.89},
                      {16, "256*16*64", 16, 58.59, 88.89}, {32, "256*8*128", 15, 62.50, 94.81},
                      {64, "256*4*256", 15, 62.50, 94.81}, {128, "256*2*512", 15, 62.50, 94.81},
                      {256, "256*1*1024", 29, 32.32, 49.04}};
  for (const auto& r : rows) check(r, 256, 256);
}

TEST(Bram18k, AspectRatioFollowsDepthAndPortMode) {
  // 512x36 exists in simple dual port only (§4.3.3); true dual port stops at 1Kx18.
  EXPECT_EQ(map_to_bram18k(512, 128, PortMode::SimpleDual).primitives(), 4);
  EXPECT_EQ(map_to_bram18k(512, 128, PortMode::TrueDual).primitives(), 8);
  EXPECT_EQ(map_to_bram18k(512, 128, PortMode::Single).primitives(), 8);
  const auto deep = map_to_bram18k(65536, 4, PortMode::TrueDual);
  EXPECT_EQ(deep.shape.depth, 16384);
  EXPECT_EQ(deep.rows, 4);
  EXPECT_EQ(deep.cols, 4);
  EXPECT_EQ(deep.primitives_per_access(), 4);
  EXPECT_EQ(map_to_bram18k(43200, 4, PortMode::TrueDual).padded_depth, 65536);
  EXPECT_THROW(map_to_bram18k(0, 4, PortMode::TrueDual), std::invalid_argument);
}

TEST(BankedArray, PartitionAndReshapeChangeWordsPerCycle) {
  ArraySpec a{"A", {64}, 16, PortMode::TrueDual, {}, {}};
  EXPECT_EQ(BankedArray(a).elements_per_cycle(), 2);  // one bank, two ports
  a.partitions = {{1, Split::Cyclic, 4}};            // Listing 4.1
  const BankedArray cyc(a);
  EXPECT_EQ(cyc.banks(), 4);
  EXPECT_EQ(cyc.bank_depth(), 16);
  EXPECT_EQ(cyc.elements_per_cycle(), 8);
  EXPECT_EQ(cyc.locate({6}).bank, 2);  // A[4i+2] is in the third partition
  EXPECT_EQ(cyc.locate({6}).address, 1);
  a.partitions = {{1, Split::Block, 4}};
  const BankedArray blk(a);
  EXPECT_EQ(blk.locate({6}).bank, 0);
  EXPECT_EQ(blk.locate({17}).bank, 1);
  EXPECT_EQ(blk.locate({17}).address, 1);
  a.partitions = {};
  a.reshapes = {{1, Split::Cyclic, 4}};
  const BankedArray rs(a);
  EXPECT_EQ(rs.banks(), 1);
  EXPECT_EQ(rs.word_bits(), 64);
  EXPECT_EQ(rs.elements_per_cycle(), 8);  // 4 per word, 2 ports
  EXPECT_EQ(rs.locate({6}).address, 1);
  EXPECT_EQ(rs.locate({6}).lane, 2);
  a.reshapes = {{1, Split::Block, 4}};
  const BankedArray rb(a);
  EXPECT_EQ(rb.locate({17}).address, 1);
  EXPECT_EQ(rb.locate({17}).lane, 1);
  a.reshapes = {{1, Split::Complete, 0}};
  EXPECT_EQ(BankedArray(a).bank_depth(), 1);
  a.partitions = {{1, Split::Cyclic, 2}};
  EXPECT_THROW(BankedArray{a}, std::invalid_argument);  // two directives on one dimension
}
