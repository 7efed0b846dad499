// libedflow_video.so: video files through OpenCV's videoio, loaded by
// edflow-vp only for `render --video` (video_encoder.h says why).
//
// .avi: Motion-JPEG with OpenCV's own AVI writer (CAP_OPENCV_MJPEG), which
// needs no FFmpeg: it works with any build of OpenCV. .mp4: MPEG-4 Part 2
// ('mp4v') through the FFmpeg backend, present in Debian's build
// (libopencv-videoio406 links libavcodec59); without it the error says to
// write .avi.
#include <filesystem>

#include <opencv2/videoio.hpp>
#include <opencv2/videoio/registry.hpp>

#include "apps/video/video_encoder.h"

namespace {

using edflow::app::VideoEncoder;

class CvVideoEncoder final : public VideoEncoder {
 public:
  CvVideoEncoder(cv::VideoWriter w, std::string path, int api) : w_(std::move(w)), path_(std::move(path)), api_(api) {}
  void write(const cv::Mat& bgr) override {
    w_.write(bgr);
    ++frames_;
  }
  // VideoWriter reports no failed write (a full disk): the finished file's
  // index must list every frame written.
  bool close() override {
    w_.release();
    cv::VideoCapture back(path_, api_);
    return back.isOpened() && static_cast<uint64_t>(back.get(cv::CAP_PROP_FRAME_COUNT)) == frames_;
  }

 private:
  cv::VideoWriter w_;
  std::string path_;
  int api_;
  uint64_t frames_ = 0;
};

// The backend and codec for a file name's extension; false if none fits.
bool codec_for(const std::string& ext, int* api, int* fourcc, std::string* error) {
  if (ext == ".avi") {
    *api = cv::CAP_OPENCV_MJPEG;
    *fourcc = cv::VideoWriter::fourcc('M', 'J', 'P', 'G');
    return true;
  }
  if (ext == ".mp4") {
    if (!cv::videoio_registry::hasBackend(cv::CAP_FFMPEG)) {
      *error = "this OpenCV has no FFmpeg backend for .mp4; write a .avi (Motion-JPEG) instead";
      return false;
    }
    *api = cv::CAP_FFMPEG;
    *fourcc = cv::VideoWriter::fourcc('m', 'p', '4', 'v');
    return true;
  }
  *error = "the video's name must end in .avi (Motion-JPEG) or .mp4 (MPEG-4), not '" + ext + "'";
  return false;
}

}  // namespace

extern "C" VideoEncoder* edflow_open_video_encoder(const std::string& path, double fps, int width, int height,
                                                   std::string* error) {
  int api = 0, fourcc = 0;
  // The caller writes to a temporary name: the container is the one the
  // final name asks for, passed as the temporary's extension.
  if (!codec_for(std::filesystem::path(path).extension().string(), &api, &fourcc, error)) return nullptr;
  try {
    cv::VideoWriter w;
    if (!w.open(path, api, fourcc, fps, cv::Size(width, height), true)) {
      *error = "OpenCV could not open a video writer for it";
      return nullptr;
    }
    return new CvVideoEncoder(std::move(w), path, api);
  } catch (const cv::Exception& e) {
    *error = std::string("OpenCV: ") + e.what();
    return nullptr;
  }
}
