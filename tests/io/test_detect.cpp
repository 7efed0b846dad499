// Format detection reads content: every format is recognised under a
// misleading name, and unknown, empty or missing files fail clearly.
#include <gtest/gtest.h>

#include "io/detect.h"
#include "tests/io/io_test_util.h"

namespace edflow::io {
namespace {

TEST(Detect, FromContentNotName) {
  EXPECT_EQ(detect_from_content("#!AER-DAT4.0\r\n", "x.txt"), Format::Aedat4);
  EXPECT_EQ(detect_from_content("#!AER-DAT3.1\r\n", "x.txt"), Format::Aedat31);
  EXPECT_EQ(detect_from_content("#!AER-DAT2.0\r\n", "x.aedat4"), Format::Aedat2);
  EXPECT_EQ(detect_from_content("\x89HDF\r\n\x1a\n....", "x.txt"), Format::Hdf5);
  EXPECT_EQ(detect_from_content("% evt 3.0\n% end\n", "x.dat"), Format::Evt3);
  EXPECT_EQ(detect_from_content("% format EVT2;width=640\n", "x.raw"), Format::Evt2);
  EXPECT_EQ(detect_from_content("% Data file containing CD events\n", "x.raw"), Format::Dat);
  EXPECT_EQ(detect_from_content("i,t_us,x,y,p\n0,0,1,2,1\n", "x.txt"), Format::Csv);
  EXPECT_EQ(detect_from_content("t_us,x,y,p\n", "x.bin"), Format::Csv);
  EXPECT_EQ(detect_from_content("240 180\n0.1 2 3 1\n", "x.csv"), Format::RpgText);
  EXPECT_EQ(detect_from_content("0.000001 2 3 1\n", "x.bin"), Format::RpgText);
  EXPECT_EQ(detect_from_content("hello world\n", "x.txt"), Format::Unknown);
  // A Prophesee header that does not say which: the name decides.
  EXPECT_EQ(detect_from_content("% date 2020\n", "x.dat"), Format::Dat);
  EXPECT_EQ(detect_from_content("% date 2020\n", "x.bin"), Format::Unknown);
}

TEST(Detect, FilesThatCannotBeRead) {
  test::TempDir dir;
  test::write_bytes(dir.file("empty.aedat4"), "");
  test::write_bytes(dir.file("junk.aedat4"), std::string("\x01\x02junk", 6));
  for (const char* name : {"empty.aedat4", "junk.aedat4", "missing.aedat4"}) {
    try {
      open_reader(dir.file(name));
      ADD_FAILURE() << name << " opened";
    } catch (const FormatError& e) {
      EXPECT_EQ(e.file(), dir.file(name));
      EXPECT_FALSE(std::string(e.what()).empty());
    }
  }
  try {
    open_reader(dir.file("empty.aedat4"));
  } catch (const FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("offset 0: the file is empty"), std::string::npos);
  }
}

TEST(Detect, FormatNames) {
  for (Format f : {Format::Aedat2, Format::Aedat31, Format::Aedat4, Format::RpgText, Format::Evt2,
                   Format::Evt3, Format::Dat, Format::Hdf5, Format::Csv})
    EXPECT_EQ(parse_format(to_string(f)), f);
  EXPECT_EQ(parse_format("H5"), Format::Hdf5);
  EXPECT_THROW(parse_format("mp4"), std::invalid_argument);
  EXPECT_EQ(format_from_name("a/b.events.csv.gz"), Format::Csv);
  EXPECT_EQ(format_from_name("a/b.AEDAT4"), Format::Aedat4);
}

}  // namespace
}  // namespace edflow::io
