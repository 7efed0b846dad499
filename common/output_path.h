// Where an output goes and whether two paths name the same file: the facts
// OutputFile (output_file.h) and PathCheck (output_guard.h) share.
#pragma once
#include <string>
#include <sys/types.h>

namespace edflow::output {

struct OutputPlace {
  std::string target;     // the file written: symlinks resolved
  bool direct = false;    // a device or pipe: written in place, no rename
  int inherited_fd = -1;  // /dev/stdout, /dev/stderr, /dev/fd/N: that descriptor
  std::string error;      // not empty: cannot be written, and why
};

OutputPlace place_of(const std::string& path);

// A file's identity: device and inode when it exists, else the resolved
// path it would be created at.
struct FileId {
  bool exists = false;
  dev_t dev = 0;
  ino_t ino = 0;
  std::string path;
  bool same_as(const FileId& o) const {
    if (exists != o.exists) return false;
    return exists ? dev == o.dev && ino == o.ino : !path.empty() && path == o.path;
  }
};

FileId id_of_output(const OutputPlace& place);
FileId id_of_input(const std::string& path);

}  // namespace edflow::output
