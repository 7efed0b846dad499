// One VGA frame as a PNG file, through libpng's simplified write API.
// libpng directly rather than OpenCV's imgcodecs: imgcodecs pulls in GDAL,
// GDCM, libheif and ~120 further shared libraries whose loading and static
// constructors cost every edflow-vp run ~0.15 s of CPU (docs/performance.md),
// for the one command that writes frames.
#pragma once
#include <string>

#include <opencv2/core.hpp>

namespace edflow::davis {

// Writes an 8-bit grey (CV_8UC1) or BGR (CV_8UC3) image; false if the file
// cannot be written.
bool write_png(const std::string& path, const cv::Mat& image);

}  // namespace edflow::davis
