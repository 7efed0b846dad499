#include "common/output_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstdlib>
#include <cstring>
#include <streambuf>

#include "common/output_path.h"

namespace edflow::output {

namespace {

std::string errno_text() { return std::strerror(errno); }

mode_t new_file_mode() {
  const mode_t mask = ::umask(0);  // the only way to read it; put back at once
  ::umask(mask);
  return 0666 & ~mask;
}

}  // namespace

// A std::ostream's buffer that hands every character on to the OutputFile
// (whose stdio buffer does the buffering), so its errors are its errors.
struct OutputFile::StreamBuf : std::streambuf {
  explicit StreamBuf(OutputFile& f) : file(f) {}
  int_type overflow(int_type c) override {
    if (c == traits_type::eof()) return traits_type::not_eof(c);
    const char ch = traits_type::to_char_type(c);
    file.write(&ch, 1);
    return c;
  }
  std::streamsize xsputn(const char* s, std::streamsize n) override {
    file.write(s, static_cast<size_t>(n));
    return n;
  }
  OutputFile& file;
};

OutputFile::OutputFile(std::string path, bool sync) : path_(std::move(path)), sync_(sync) {
  const OutputPlace place = place_of(path_);
  if (!place.error.empty()) throw OutputError(path_, "cannot be written: " + place.error);
  target_ = place.target;
  if (place.inherited_fd >= 0) {  // /dev/stdout and the like: the same open file
    fd_ = ::fcntl(place.inherited_fd, F_DUPFD_CLOEXEC, 0);
  } else if (place.direct) {
    fd_ = ::open(target_.c_str(), O_WRONLY | O_CLOEXEC);
  } else {
    // ".NAME.tmp-XXXXXX" beside the target; the name part is shortened so
    // the temporary's name stays within NAME_MAX.
    const size_t slash = target_.rfind('/');
    const std::string dir = target_.substr(0, slash + 1);
    const std::string name = target_.substr(slash + 1).substr(0, NAME_MAX - 20);
    std::string templ = dir + "." + name + ".tmp-XXXXXX";
    fd_ = ::mkostemp(templ.data(), O_CLOEXEC);
    if (fd_ >= 0) {
      temp_ = templ;
      struct stat st {};
      const mode_t mode = ::stat(target_.c_str(), &st) == 0 ? (st.st_mode & 07777) : new_file_mode();
      ::fchmod(fd_, mode);
    }
  }
  if (fd_ < 0) throw OutputError(path_, "cannot be written: " + errno_text());
}

OutputFile::~OutputFile() {
  if (!committed_) discard();
}

void OutputFile::fail(const std::string& what) {
  const std::string why = errno ? errno_text() : std::string("unknown error");
  discard();
  throw OutputError(path_, what + ": " + why);
}

void OutputFile::discard() noexcept {
  if (file_) std::fclose(file_);
  else if (fd_ >= 0) ::close(fd_);
  file_ = nullptr;
  fd_ = -1;
  if (!temp_.empty()) ::unlink(temp_.c_str());
  temp_.clear();
}

std::FILE* OutputFile::stream() {
  if (fd_ < 0) throw OutputError(path_, "written after it was closed");
  if (!file_) {
    file_ = ::fdopen(fd_, "wb");
    if (!file_) fail("cannot be written");
    std::setvbuf(file_, nullptr, _IOFBF, 1 << 20);
  }
  return file_;
}

std::ostream& OutputFile::ostream() {
  if (!os_) {
    buf_ = std::make_unique<StreamBuf>(*this);
    os_ = std::make_unique<std::ostream>(buf_.get());
    os_->exceptions(std::ios::badbit);  // the OutputError comes through
  }
  return *os_;
}

void OutputFile::write(const void* data, size_t n) {
  if (n == 0) return;
  std::FILE* f = stream();
  errno = 0;
  if (std::fwrite(data, 1, n, f) != n) fail("error while writing");
}

void OutputFile::commit() {
  if (committed_) return;
  if (fd_ < 0) throw OutputError(path_, "finished after it was discarded");
  errno = 0;
  if (file_ && (std::fflush(file_) != 0 || std::ferror(file_))) fail("error while writing");
  // The data on the disk before the name points at it, so a crash leaves
  // the old file or the new one, not an empty one.
  if (sync_ && !temp_.empty() && ::fsync(fd_) != 0) fail("error while writing");
  const int rc = file_ ? std::fclose(file_) : ::close(fd_);
  file_ = nullptr;
  fd_ = -1;
  if (rc != 0) fail("error while closing");
  if (!temp_.empty() && std::rename(temp_.c_str(), target_.c_str()) != 0)
    fail("cannot put the finished file in place");
  temp_.clear();
  committed_ = true;
}

void write_file(const std::string& path, std::string_view text, bool sync) {
  OutputFile f(path, sync);
  f.write(text);
  f.commit();
}

}  // namespace edflow::output
