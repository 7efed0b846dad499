#include "common/output_path.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstdlib>
#include <cstring>

namespace edflow::output {

namespace {

std::string resolved(const std::string& path) {
  char buf[PATH_MAX];
  return ::realpath(path.c_str(), buf) ? std::string(buf) : std::string();
}

// /dev/stdout, /dev/stderr, /dev/fd/N, /proc/self/fd/N: an open descriptor
// of this process (renaming over it would detach the file from the shell's
// redirection), or -1.
int inherited_fd(const std::string& path) {
  if (path == "/dev/stdout") return 1;
  if (path == "/dev/stderr") return 2;
  for (const char* prefix : {"/dev/fd/", "/proc/self/fd/"}) {
    const std::string p = prefix;
    if (path.size() > p.size() && path.compare(0, p.size(), p) == 0) {
      char* end = nullptr;
      const long fd = std::strtol(path.c_str() + p.size(), &end, 10);
      if (*end == '\0' && fd >= 0 && fd < INT_MAX) return static_cast<int>(fd);
    }
  }
  return -1;
}

OutputPlace new_file(const std::string& path) {
  OutputPlace p;
  struct stat st {};
  if (::lstat(path.c_str(), &st) == 0) {  // a symbolic link to nothing
    p.error = "it is a symbolic link to a file that does not exist";
    return p;
  }
  const size_t slash = path.rfind('/');
  const std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  const std::string dir = slash == std::string::npos ? "." : slash == 0 ? "/" : path.substr(0, slash);
  if (name.empty() || name == "." || name == "..") {
    p.error = "it names a folder, not a file";
    return p;
  }
  const std::string real_dir = resolved(dir);
  if (real_dir.empty() || ::stat(real_dir.c_str(), &st) != 0) {
    p.error = "the folder " + dir + " does not exist";
  } else if (!S_ISDIR(st.st_mode)) {
    p.error = dir + " is not a folder";
  } else if (::access(real_dir.c_str(), W_OK | X_OK) != 0) {
    p.error = "the folder " + dir + " is not writable (" + std::strerror(errno) + ")";
  } else {
    p.target = real_dir == "/" ? "/" + name : real_dir + "/" + name;
  }
  return p;
}

}  // namespace

OutputPlace place_of(const std::string& path) {
  OutputPlace p;
  if (path.empty()) {
    p.error = "an empty path";
    return p;
  }
  p.inherited_fd = inherited_fd(path);
  if (p.inherited_fd >= 0) {
    p.direct = true;
    p.target = path;
    return p;
  }
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    if (errno == ENOENT) return new_file(path);
    p.error = std::strerror(errno);
  } else if (S_ISDIR(st.st_mode)) {
    p.error = "it is a folder";
  } else if (!S_ISREG(st.st_mode)) {  // a device, a pipe, a socket
    p.direct = true;
    p.target = path;
    if (::access(path.c_str(), W_OK) != 0) p.error = std::strerror(errno);
  } else {
    // Replacing the file needs its folder writable, not the file.
    p.target = resolved(path);
    const std::string dir = p.target.substr(0, p.target.rfind('/') + 1);
    if (::access(dir.c_str(), W_OK | X_OK) != 0)
      p.error = "the folder " + dir + " is not writable (" + std::strerror(errno) + ")";
  }
  return p;
}

FileId id_of_output(const OutputPlace& place) {
  FileId id;
  id.path = place.target;
  struct stat st {};
  if (!place.target.empty() && ::stat(place.target.c_str(), &st) == 0) {
    id.exists = true;
    id.dev = st.st_dev;
    id.ino = st.st_ino;
  }
  return id;
}

FileId id_of_input(const std::string& path) {
  FileId id;
  id.path = resolved(path);
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) {
    id.exists = true;
    id.dev = st.st_dev;
    id.ino = st.st_ino;
  }
  return id;
}

}  // namespace edflow::output
