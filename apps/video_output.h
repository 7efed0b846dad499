// `render --video FILE`: the rendered frames as one video file, written whole
// or not at all like every output (common/output_file.h): the encoder writes
// a temporary file beside FILE (".FILE.tmp-XXXXXX.avi"), which commit()
// copies through an OutputFile onto FILE and removes; an error or a
// VideoOutput destroyed before commit() removes it and leaves FILE as it was.
// The encoder lives in libedflow_video.so (apps/video/video_encoder.h),
// loaded here on first use.
#pragma once
#include <memory>
#include <string>

#include <opencv2/core.hpp>

namespace edflow::app {

class VideoEncoder;

class VideoOutput {
 public:
  // Throws std::invalid_argument for a name that is not .avi or .mp4.
  VideoOutput(std::string path, double fps);
  ~VideoOutput();
  VideoOutput(const VideoOutput&) = delete;
  VideoOutput& operator=(const VideoOutput&) = delete;

  // One frame; the first sets the video's size (rounded up to even sides,
  // which MPEG-4 needs: the padding is black), every later one must match.
  void add(const cv::Mat& bgr);
  // Finishes the video and puts it in place; throws naming the path.
  void commit();
  size_t frames() const { return frames_; }
  const cv::Size& size() const { return size_; }

 private:
  void open(cv::Size frame);
  std::string path_, temp_;
  double fps_;
  cv::Size size_;
  size_t frames_ = 0;
  std::unique_ptr<VideoEncoder> encoder_;
};

}  // namespace edflow::app
