#include "platforms/davis346zynq/png_file.h"

#include <cstring>
#include <stdexcept>

#include <png.h>

namespace edflow::davis {

bool write_png(const std::string& path, const cv::Mat& image) {
  if (image.depth() != CV_8U || (image.channels() != 1 && image.channels() != 3))
    throw std::invalid_argument("write_png: " + path + ": only 8-bit grey or BGR images");
  png_image png;
  std::memset(&png, 0, sizeof png);
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.cols);
  png.height = static_cast<png_uint_32>(image.rows);
  png.format = image.channels() == 1 ? PNG_FORMAT_GRAY : PNG_FORMAT_BGR;
  const bool ok = png_image_write_to_file(&png, path.c_str(), 0, image.data,
                                          static_cast<png_int_32>(image.step[0]), nullptr) != 0;
  png_image_free(&png);
  return ok;
}

}  // namespace edflow::davis
