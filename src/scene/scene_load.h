#pragma once
// Scene loading: file -> JSON -> `--set` overrides -> strict read into Scene ->
// checks across fields. Every failure is a SceneError (file, JSON path, expected,
// found); the CLI prints it and exits with code 2.
#include <string>
#include <vector>

#include "scene/scene.h"

namespace porebox {

struct LoadedScene {
  Scene scene;
  json resolved;  // every key with its value after defaults and overrides
};

// Read `text` (the contents of `file`, named in messages), apply overrides
// ("a.b.c=value", value parsed as JSON, else taken as a string) and validate.
LoadedScene load_scene_text(const std::string& text, const std::string& file,
                            const std::vector<std::string>& overrides = {});
LoadedScene load_scene_file(const std::string& file, const std::vector<std::string>& overrides = {});

// Checks that involve more than one field (min <= max, components that need others,
// a target void ratio no packing of disks reaches, ...). Throws SceneError.
void check_scene(const Scene& s, const std::string& file);

json resolved_json(Scene s);

// `text` (the contents of `file`) as JSON, nested at most 64 levels; SceneError otherwise.
json parse_json_file_text(const std::string& text, const std::string& file);
std::vector<KeyDoc> scene_keys();

// Densest packing of equal disks (hexagonal, packing fraction pi/sqrt(12)):
// no disk packing generated at random gets below this void ratio.
constexpr double kHexagonalVoidRatio = 0.10266;

}  // namespace porebox
