#pragma once
// The project's data files (default scene, lexicon, Actionary, gestures, demo
// story), embedded in the binary at build time so vhuman runs from any folder.
#include <optional>
#include <string_view>
#include <vector>

namespace vh::data {

// The bytes of the embedded file with this name (e.g. "default_scene.json"), or
// nullopt. The view stays valid for the life of the program.
std::optional<std::string_view> file(std::string_view name);

// Names of every embedded file, in the order they were listed at build time.
std::vector<std::string_view> names();

}  // namespace vh::data
