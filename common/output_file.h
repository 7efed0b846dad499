// An output written whole or not at all (DESIGN.md: outputs are atomic).
//
// A regular file is written to a temporary file beside it (same folder, so
// the rename cannot cross file systems) and renamed over it by commit():
// until then a previous file of that name stays as it was, and an
// OutputFile destroyed without commit() (an error, an exception) removes its
// temporary. A kill -9 can leave the temporary (".NAME.tmp-XXXXXX") behind,
// never a half-written NAME. A path that names a device or a pipe
// (/dev/stdout, /dev/null, a FIFO) cannot be renamed over: it is written
// directly. Every write, the flush, the sync and the close are checked; a
// failure throws OutputError naming the path.
#pragma once
#include <cstdio>
#include <memory>
#include <ostream>
#include <stdexcept>
#include <string>
#include <string_view>

namespace edflow::output {

// "PATH: REASON"; reason() alone for wrappers that add the path themselves.
class OutputError : public std::runtime_error {
 public:
  OutputError(const std::string& path, const std::string& reason)
      : std::runtime_error(path + ": " + reason), reason_(reason) {}
  const std::string& reason() const { return reason_; }

 private:
  std::string reason_;
};

class OutputFile {
 public:
  // sync: the data reaches the disk before the rename (fsync), so even a
  // system crash leaves the old file or the new one; off for many small
  // files (VGA frames), where it costs more than the file.
  explicit OutputFile(std::string path, bool sync = true);
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  void write(std::string_view bytes) { write(bytes.data(), bytes.size()); }
  void write(const void* data, size_t n);
  // The same file as a stdio stream, for code that writes to a FILE*: its
  // (sticky) error flag is checked by commit().
  std::FILE* stream();
  // The same file as a std::ostream (errors throw OutputError).
  std::ostream& ostream();
  // The raw descriptor, for libraries that write through their own (zlib's
  // gzdopen on a dup()); they must be done before commit().
  int fd() const { return fd_; }
  // Flushes, syncs, closes and renames onto path(); a second call does
  // nothing. Throws OutputError (the temporary is removed).
  void commit();
  const std::string& path() const { return path_; }
  bool committed() const { return committed_; }

 private:
  [[noreturn]] void fail(const std::string& what);
  void discard() noexcept;

  std::string path_;    // as the user gave it (messages)
  std::string target_;  // where the file goes: symlinks resolved
  std::string temp_;    // empty: written directly (a device or pipe)
  int fd_ = -1;
  std::FILE* file_ = nullptr;
  struct StreamBuf;
  std::unique_ptr<StreamBuf> buf_;
  std::unique_ptr<std::ostream> os_;
  bool sync_ = true;
  bool committed_ = false;
};

// Writes text to path whole or not at all.
void write_file(const std::string& path, std::string_view text, bool sync = true);

}  // namespace edflow::output
