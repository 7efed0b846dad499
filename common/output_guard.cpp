#include "common/output_guard.h"

#include <sys/stat.h>

#include <stdexcept>

#include "common/output_path.h"

namespace edflow::output {

PathCheck& PathCheck::input(const std::string& path, const std::string& option) {
  if (!path.empty()) inputs_.push_back({path, option});
  return *this;
}

PathCheck& PathCheck::output(const std::string& path, const std::string& option) {
  if (!path.empty()) outputs_.push_back({path, option});
  return *this;
}

PathCheck& PathCheck::output_folder(const std::string& path, const std::string& option) {
  if (!path.empty()) folders_.push_back({path, option});
  return *this;
}

namespace {

[[noreturn]] void refuse(const std::string& option, const std::string& path, const std::string& why) {
  throw std::invalid_argument(option + " " + path + ": " + why);
}

bool is_folder(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

}  // namespace

void PathCheck::check() const {
  // A missing input is left to its reader, which says more about it.
  std::vector<FileId> in;
  for (const auto& i : inputs_) {
    if (is_folder(i.path)) refuse(i.option, i.path, "is a folder, not a file");
    in.push_back(id_of_input(i.path));
  }
  std::vector<std::pair<FileId, const Named*>> out;
  for (const auto& o : outputs_) {
    const OutputPlace place = place_of(o.path);
    if (!place.error.empty()) refuse(o.option, o.path, "cannot be written: " + place.error);
    const FileId id = id_of_output(place);
    for (size_t k = 0; k < inputs_.size(); ++k)
      if (id.same_as(in[k]))
        refuse(o.option, o.path, "is the same file as the input " + inputs_[k].option + " " +
                                     inputs_[k].path + "; writing it would destroy it");
    for (const auto& [other, named] : out)
      if (!place.direct && id.same_as(other))
        refuse(o.option, o.path, "is the same file as " + named->option + " " + named->path +
                                     "; one output would overwrite the other");
    out.emplace_back(id, &o);
  }
  for (const auto& f : folders_) {
    struct stat st {};
    if (::stat(f.path.c_str(), &st) == 0 && !S_ISDIR(st.st_mode))
      refuse(f.option, f.path, "exists and is not a folder");
  }
}

}  // namespace edflow::output
