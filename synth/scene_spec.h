// Scene specification files (scenarios/synth/*.toml): which scene, its
// parameters and the DVS emulator's. Strict: a key the loader does not know
// is an error naming the key, so a typo never silently falls back to a default.
#pragma once
#include <memory>
#include <string>

#include "synth/dvs_emulator.h"
#include "synth/scene.h"
#include "common/strict_toml.h"

namespace edflow::synth {

struct SceneSpec {
  std::string name;
  std::string description;
  std::unique_ptr<Scene> scene;
  DvsParams dvs;
};

// Throws std::invalid_argument naming the file, line and key on any problem.
SceneSpec load_scene_spec(const std::string& path);
SceneSpec parse_scene_spec(const TomlFile& file);

}  // namespace edflow::synth
