// The EFAST timestamp surface (models/memory/efast_sae_memory.h) against
// chapter 4: the MiniZed layout costs Table 4.3's 57 BRAM18K; the
// DAVIS346Zynq layout is the HLS RAM of EFAST_process_data (2 x 4086 words
// of 1024 bits), mapped by the rule of Tables 4.1/4.2.
#include <gtest/gtest.h>

#include "models/memory/efast_sae_memory.h"

using namespace edflow::memory;

TEST(EfastSaeMemory, AsBuiltDavis346LayoutIsTwoRamsOf4086WordsOf1024Bits) {
  const EfastSaeLayout layout;
  const BankedArray sae = efast_sae_array(layout);
  EXPECT_EQ(sae.banks(), 2);             // one RAM per polarity
  EXPECT_EQ(sae.bank_depth(), 9 * 454);  // MEM_SIZE 4086 of the HLS RAM
  EXPECT_EQ(sae.word_bits(), 1024);      // 32 pixels x 32-bit timestamps
  EXPECT_EQ(sae.bank_mapping().shape.depth, 4096);  // 4Kx4 primitives by the depth rule
  EXPECT_EQ(sae.bram18k(), 2 * 256);
  // Every pixel of the sensor has its 32-bit timestamp in there.
  EXPECT_GE(sae.stored_bits(), int64_t{2} * 346 * 260 * kEfastTimestampBits);
}

TEST(EfastSaeMemory, MiniZedLayoutCostsTable43s57Bram18k) {
  // §4.4.3: DAVIS240, one polarity, 32-bit timestamps; the HLS source keeps
  // 128 rows of 16 pixels per 512-bit word and 240 words per row.
  EfastSaeLayout layout;
  layout.sensor_width = 240;
  layout.sensor_height = 128;
  layout.polarities = 1;
  layout.pixels_per_word = 16;
  layout.row_words = 240;
  const BankedArray sae = efast_sae_array(layout);
  EXPECT_EQ(sae.banks(), 1);
  EXPECT_EQ(sae.bank_depth(), 8 * 240);
  EXPECT_EQ(sae.word_bits(), 512);
  EXPECT_EQ(sae.bram18k(), 57);  // Table 4.3: 57 BRAM_18K
}

TEST(EfastSaeMemory, SizeFollowsTheSensor) {
  EfastSaeLayout layout;
  layout.sensor_width = 640;
  layout.sensor_height = 480;
  layout.row_words = 640;
  const BankedArray sae = efast_sae_array(layout);
  EXPECT_EQ(sae.bank_depth(), 15 * 640);  // ceil(480 / 32) rows
  EXPECT_GT(sae.bram18k(), 512);
}

TEST(EfastSaeMemory, RowsNarrowerThanTheSensorAreAnErrorNamingTheParameter) {
  EfastSaeLayout layout;
  layout.row_words = 300;
  try {
    efast_sae_array(layout);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("efast.sae.row_words"), std::string::npos) << e.what();
  }
}
