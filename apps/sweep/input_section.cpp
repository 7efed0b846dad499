#include "apps/sweep/input_section.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include <fmt/format.h>

namespace edflow::sweep {

namespace fs = std::filesystem;

InputSpec parse_input(const TomlFile& f, const toml::table& t, const toml::table* short_window) {
  f.only(t, {"recording", "scene", "scene_duration_s", "generate", "from_us", "to_us", "time_scale", "rate_cap_eps"},
         "[input]");
  InputSpec in;
  in.recording = f.text(t, "recording").value_or("");
  in.scene = f.text(t, "scene").value_or("");
  in.generate = f.text(t, "generate").value_or("");
  const int kinds = !in.recording.empty() + !in.scene.empty() + !in.generate.empty();
  if (kinds != 1)
    throw std::invalid_argument(f.path + ": [input] needs exactly one of recording, scene or generate");
  in.scene_duration_s = f.number(t, "scene_duration_s").value_or(0);
  in.from_us = f.number(t, "from_us");
  in.to_us = f.number(t, "to_us");
  in.time_scale = f.number(t, "time_scale");
  in.rate_cap_eps = f.number(t, "rate_cap_eps");
  if (short_window) {
    f.only(*short_window, {"from_us", "to_us", "scene_duration_s"}, "[ci]");
    if (auto v = f.number(*short_window, "from_us")) in.from_us = v;
    if (auto v = f.number(*short_window, "to_us")) in.to_us = v;
    if (auto v = f.number(*short_window, "scene_duration_s")) in.scene_duration_s = *v;
  }
  return in;
}

fs::path shared_dir(const std::string& given, const fs::path& file) {
  if (!given.empty()) return given;
  if (const char* env = std::getenv("EDFLOW_SHARED_DIR"); env && *env) return env;
  for (fs::path p = fs::absolute(file).parent_path(); !p.empty() && p != p.root_path(); p = p.parent_path())
    if (fs::is_directory(p.parent_path() / "shared")) return p.parent_path() / "shared";
  return {};  // only a recording needs it: add_input_args says so
}

int run_command(const std::vector<std::string>& argv, const fs::path& log) {
  std::string cmd;
  for (const auto& a : argv) cmd += (cmd.empty() ? "'" : " '") + a + "'";
  cmd += " > '" + log.string() + "' 2>&1";
  const int st = std::system(cmd.c_str());
  return WIFEXITED(st) ? WEXITSTATUS(st) : 128;
}

namespace {

// A scene renders once per spec and duration: the sweep's runs share it.
std::string render_scene(const InputSpec& in, const fs::path& spec, const fs::path& work) {
  if (!fs::exists(spec)) throw std::invalid_argument("scene " + spec.string() + " does not exist");
  std::ifstream s(spec);
  const std::string text((std::istreambuf_iterator<char>(s)), std::istreambuf_iterator<char>());
  const fs::path out = work / "scenes" / (sha256_text(text + fmt::format("{}", in.scene_duration_s)).substr(0, 16) + ".aedat");
  if (fs::exists(out)) return out.string();
  fs::create_directories(out.parent_path());
  const fs::path tmp = out.string() + fmt::format(".{}.aedat", ::getpid());
  std::vector<std::string> argv = {self_path(), "synth", spec.string(), "-o", tmp.string()};
  if (in.scene_duration_s > 0) argv.insert(argv.end(), {"--duration", fmt::format("{}", in.scene_duration_s)});
  const fs::path log = work / "scenes" / "synth.log";
  if (run_command(argv, log) != 0)
    throw std::runtime_error("rendering scene " + spec.string() + " failed (see " + log.string() + ")");
  fs::rename(tmp, out);
  return out.string();
}

}  // namespace

void add_input_args(const InputSpec& in, const fs::path& shared, const fs::path& file_dir, const fs::path& work,
                    RunSpec& spec) {
  if (!in.recording.empty()) {
    if (shared.empty() && !fs::path(in.recording).is_absolute())
      throw std::invalid_argument("recording " + in.recording +
                                  ": cannot find the shared data folder; give --shared-dir or set EDFLOW_SHARED_DIR");
    const fs::path p = fs::path(in.recording).is_absolute() ? fs::path(in.recording) : shared / in.recording;
    if (!fs::exists(p)) throw std::invalid_argument("recording " + p.string() + " does not exist");
    spec.args.emplace_back("--input", p.string());
  } else if (!in.scene.empty()) {
    spec.args.emplace_back("--input", render_scene(in, file_dir / in.scene, work));
  } else {
    spec.args.emplace_back("--generate", in.generate);
  }
  auto num = [](double v) { return fmt::format("{}", v); };
  if (in.from_us) spec.args.emplace_back("--from", fmt::format("{}", static_cast<long long>(*in.from_us)));
  if (in.to_us) spec.args.emplace_back("--to", fmt::format("{}", static_cast<long long>(*in.to_us)));
  if (in.time_scale) spec.args.emplace_back("--time-scale", num(*in.time_scale));
  if (in.rate_cap_eps) spec.args.emplace_back("--rate-cap", num(*in.rate_cap_eps));
}

}  // namespace edflow::sweep
