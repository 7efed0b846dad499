#include "platforms/davis346zynq/pl/png_file.h"

#include <cstring>
#include <stdexcept>
#include <vector>

#include <png.h>

#include "common/output_file.h"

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
  // Encoded in memory, then written whole or not at all (common/output_file.h).
  const auto stride = static_cast<png_int_32>(image.step[0]);
  png_alloc_size_t size = 0;
  bool ok = png_image_write_get_memory_size(png, size, 0, image.data, stride, nullptr) != 0;
  std::vector<unsigned char> bytes(size);
  ok = ok && png_image_write_to_memory(&png, bytes.data(), &size, 0, image.data, stride, nullptr) != 0;
  png_image_free(&png);
  if (!ok) return false;
  output::write_file(path, std::string_view(reinterpret_cast<const char*>(bytes.data()), size),
                     /*sync=*/false);
  return true;
}

}  // namespace edflow::davis
