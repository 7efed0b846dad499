// The files one command reads and writes, checked before any work starts
// (DESIGN.md: no output may be an input or another output): an output that
// is an input or another output, by device and inode (so through a symlink
// or a hard link too), an output that cannot be written (its folder is
// missing or not writable, it is a folder) or an input that is a folder is
// a std::invalid_argument naming the options and the path. A device such as
// /dev/null may be given as several outputs.
#pragma once
#include <string>
#include <vector>

namespace edflow::output {

class PathCheck {
 public:
  // option: how the user named it ("--report", "OUT"); an empty path is
  // an option not given and is ignored.
  PathCheck& input(const std::string& path, const std::string& option);
  PathCheck& output(const std::string& path, const std::string& option);
  // A folder the command fills with files (created if missing).
  PathCheck& output_folder(const std::string& path, const std::string& option);
  void check() const;

 private:
  struct Named {
    std::string path, option;
  };
  std::vector<Named> inputs_, outputs_, folders_;
};

}  // namespace edflow::output
