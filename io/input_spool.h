// An input that can be read only once (a named pipe, /dev/stdin, a shell's
// <(...)): a run opens its input more than once (format detection, then the
// reader; SD-card playback opens it again), and a pipe gives its first bytes
// to the first open only; the second open blocks until another writer comes,
// for ever. Such an input is copied once into a temporary file, which the
// run then reads like any recording; a regular file is used as it is.
#pragma once
#include <string>

namespace edflow::io {

class InputSpool {
 public:
  // Throws std::runtime_error naming `path` if it cannot be read or copied.
  explicit InputSpool(const std::string& path);
  ~InputSpool();
  InputSpool(const InputSpool&) = delete;
  InputSpool& operator=(const InputSpool&) = delete;

  // Where to read the input from: `path`, or the copy.
  const std::string& path() const { return read_from_; }
  bool copied() const { return !dir_.empty(); }

 private:
  std::string read_from_;
  std::string dir_;  // the copy's temporary folder, removed with it
};

}  // namespace edflow::io
