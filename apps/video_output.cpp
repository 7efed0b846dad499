#include "apps/video_output.h"

#include <dlfcn.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

#include "apps/video/video_encoder.h"
#include "common/output_file.h"
#include "common/output_path.h"

namespace edflow::app {

namespace {

namespace fs = std::filesystem;

// The module sits beside the edflow-vp executable (both in the build folder).
OpenVideoEncoder load_module() {
  static OpenVideoEncoder open = [] {
    const fs::path module = fs::read_symlink("/proc/self/exe").parent_path() / "libedflow_video.so";
    void* h = dlopen(module.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!h)
      throw std::runtime_error(fmt::format("--video: cannot load the video module {} ({}); build the target "
                                           "edflow_video", module.string(), dlerror()));
    auto* f = reinterpret_cast<OpenVideoEncoder>(dlsym(h, kOpenVideoEncoderSymbol));
    if (!f) throw std::runtime_error("--video: " + module.string() + " has no " + kOpenVideoEncoderSymbol);
    return f;
  }();
  return open;
}

std::string extension_of(const std::string& path) {
  const std::string ext = fs::path(path).extension().string();
  if (ext != ".avi" && ext != ".mp4")
    throw std::invalid_argument(fmt::format("--video {}: the name must end in .avi (Motion-JPEG) or .mp4 "
                                            "(MPEG-4)", path));
  return ext;
}

// A fresh temporary name beside the file the video goes to (a device or a
// pipe: in the temporary folder), with the container's extension.
std::string make_temp(const std::string& path, const std::string& ext) {
  const output::OutputPlace place = output::place_of(path);
  if (!place.error.empty()) throw output::OutputError(path, place.error);
  const fs::path target(place.target);
  const fs::path folder = place.direct ? fs::temp_directory_path() : target.parent_path();
  // Appended, not "." + ...: GCC 12's -Wrestrict false positive on the
  // inlined insert at 0 of const char* + std::string&&.
  std::string leaf = ".";
  leaf += target.filename().string();
  leaf += ".tmp-XXXXXX";
  leaf += ext;
  std::string name = (folder / leaf).string();
  std::vector<char> buf(name.begin(), name.end());
  buf.push_back('\0');
  const int fd = mkstemps(buf.data(), static_cast<int>(ext.size()));
  if (fd < 0) throw output::OutputError(path, "cannot create a temporary file beside it");
  ::close(fd);
  return buf.data();
}

}  // namespace

VideoOutput::VideoOutput(std::string path, double fps) : path_(std::move(path)), fps_(fps) {
  extension_of(path_);
  if (!(fps > 0 && fps <= 1000)) throw std::invalid_argument(fmt::format("--fps {:g}: expected 0 < fps <= 1000", fps));
}

VideoOutput::~VideoOutput() {
  encoder_.reset();
  if (!temp_.empty()) {
    std::error_code ec;
    fs::remove(temp_, ec);
  }
}

void VideoOutput::open(cv::Size frame) {
  size_ = {frame.width + frame.width % 2, frame.height + frame.height % 2};
  temp_ = make_temp(path_, extension_of(path_));
  std::string error;
  encoder_.reset(load_module()(temp_, fps_, size_.width, size_.height, &error));
  if (!encoder_) throw output::OutputError(path_, error);
}

void VideoOutput::add(const cv::Mat& bgr) {
  if (!encoder_) open(bgr.size());
  if (bgr.type() != CV_8UC3 || bgr.cols + bgr.cols % 2 != size_.width || bgr.rows + bgr.rows % 2 != size_.height)
    throw std::logic_error(fmt::format("--video {}: frame {} is {}x{}, the video {}x{}", path_, frames_, bgr.cols,
                                       bgr.rows, size_.width, size_.height));
  if (bgr.size() == size_) {
    encoder_->write(bgr);
  } else {
    cv::Mat padded(size_, CV_8UC3, cv::Scalar::all(0));
    bgr.copyTo(padded(cv::Rect(0, 0, bgr.cols, bgr.rows)));
    encoder_->write(padded);
  }
  ++frames_;
}

void VideoOutput::commit() {
  if (!encoder_) throw output::OutputError(path_, "no frame to write");
  if (!encoder_->close()) throw output::OutputError(path_, "the encoded video does not hold every frame (a full disk?)");
  encoder_.reset();
  std::ifstream in(temp_, std::ios::binary);
  if (!in || fs::file_size(temp_) == 0) throw output::OutputError(path_, "the video encoder wrote nothing");
  output::OutputFile out(path_);
  std::vector<char> buf(1 << 16);
  while (in.read(buf.data(), static_cast<std::streamsize>(buf.size())) || in.gcount() > 0)
    out.write(buf.data(), static_cast<size_t>(in.gcount()));
  if (in.bad()) throw output::OutputError(path_, "cannot read back the encoded video " + temp_);
  out.commit();
}

}  // namespace edflow::app
