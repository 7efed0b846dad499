// The [input] of a scenario or sweep: a recording (path relative to the
// shared data folder), a synthetic scene (a scenarios/synth spec, rendered
// once by `edflow-vp synth`), or a generated stream, with the replay
// options (window, time scale, rate cap) as `edflow-vp run` takes them.
#pragma once
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "apps/sweep/runner.h"
#include "common/strict_toml.h"

namespace edflow::sweep {

struct InputSpec {
  std::string recording, scene, generate;  // exactly one is set
  double scene_duration_s = 0;             // 0: the scene's own
  std::optional<double> from_us, to_us, time_scale, rate_cap_eps;
};

// The keys of an [input] table; `short_window`, if given, is the [ci] table
// whose from_us/to_us replace the input's unless --full.
InputSpec parse_input(const TomlFile& f, const toml::table& t, const toml::table* short_window);

// Where recordings live: --shared-dir, else $EDFLOW_SHARED_DIR, else a
// "shared" folder beside one of the file's parent folders; empty if none.
std::filesystem::path shared_dir(const std::string& given, const std::filesystem::path& file);

// The run arguments of the input; a scene is rendered into `work` first.
void add_input_args(const InputSpec& in, const std::filesystem::path& shared, const std::filesystem::path& file_dir,
                    const std::filesystem::path& work, RunSpec& spec);

// A finished child `edflow-vp ...` with its output in `log`: its exit code.
int run_command(const std::vector<std::string>& argv, const std::filesystem::path& log);

}  // namespace edflow::sweep
