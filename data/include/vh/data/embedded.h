#pragma once
// The project's data files (default scene, lexicon, Actionary, gestures, demo
// story), embedded in the binary at build time so vhuman runs from any folder.
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace vh::data {

// The bytes of the data file with this name (e.g. "default_scene.json"): the
// override's if one was set, else the embedded one; nullopt if neither exists.
// The view stays valid for the life of the program.
std::optional<std::string_view> file(std::string_view name);

// The embedded bytes only, ignoring overrides.
std::optional<std::string_view> embedded_file(std::string_view name);

// A replacement that cannot be used: not a regular file, unreadable, or over
// its size limit (16 MiB for default_scene.json, 4 MiB for the others).
struct DataFileError : std::runtime_error {
  DataFileError(std::string path, const std::string& message) : std::runtime_error(message), path(std::move(path)) {}
  std::string path;
};

// Files in `dir` whose names match embedded files replace them (vhuman
// --data DIR). Call before anything reads its data. Throws std::runtime_error
// if dir is not a folder, DataFileError for a matching file it cannot use.
void set_override_dir(const std::string& dir);

// Where file(name) comes from, for messages: the override's path, or the bare
// name for the embedded copy.
std::string origin(std::string_view name);

// Names of every embedded file, in the order they were listed at build time.
std::vector<std::string_view> names();

}  // namespace vh::data
