#include <filesystem>
#include <map>
#include <stdexcept>

#include "vh/data/embedded.h"
#include "vh/data/read_file.h"

namespace vh::data {
namespace {

// Largest replacement, bytes: the default scene as any scene file, the other
// files (lexicon, Actionary, gestures, demo story) 4 MiB, over a hundred times
// the built-in ones (a 40 MB lexicon took 300 MB of memory).
constexpr std::size_t kMaxSceneBytes = 16 * 1024 * 1024;
constexpr std::size_t kMaxDataBytes = 4 * 1024 * 1024;

// Override file contents by name, loaded once by set_override_dir and never
// changed after, so the views file() hands out stay valid.
struct Overrides {
  std::map<std::string, std::pair<std::string, std::string>, std::less<>> files;  // name → (path, bytes)
};

Overrides& overrides() {
  static Overrides o;
  return o;
}

}  // namespace

void set_override_dir(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw std::runtime_error("--data: " + dir + " is not a folder");
  for (std::string_view name : names()) {
    fs::path p = fs::path(dir) / std::string(name);
    if (!fs::exists(fs::symlink_status(p, ec))) continue;
    // The default scene may be as large as any scene file; the rest are word
    // lists and tables of tens of kilobytes.
    const std::size_t limit = name == "default_scene.json" ? kMaxSceneBytes : kMaxDataBytes;
    FileBytes f = read_regular_file(p.string(), limit);
    switch (f.problem) {
      case FileProblem::None: break;
      case FileProblem::CannotOpen:
      case FileProblem::CannotRead: throw DataFileError(p.string(), "cannot read the file; expected a readable file");
      case FileProblem::NotRegular:
        throw DataFileError(p.string(), "not a regular file (a folder, a device or a pipe); expected a data file");
      case FileProblem::TooLarge:
        throw DataFileError(p.string(), "the file is larger than " + std::to_string(limit >> 20) +
                                            " MiB; expected a data file of at most " + std::to_string(limit >> 20) +
                                            " MiB");
    }
    overrides().files[std::string(name)] = {p.string(), std::move(f.bytes)};
  }
}

std::optional<std::string_view> file(std::string_view name) {
  auto it = overrides().files.find(name);
  if (it != overrides().files.end()) return std::string_view(it->second.second);
  return embedded_file(name);
}

std::string origin(std::string_view name) {
  auto it = overrides().files.find(name);
  return it != overrides().files.end() ? it->second.first : std::string(name);
}

}  // namespace vh::data
