#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "vh/data/embedded.h"

namespace vh::data {
namespace {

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
    if (!fs::is_regular_file(p, ec)) continue;
    std::ifstream in(p, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    if (!in && !in.eof()) throw std::runtime_error("--data: cannot read " + p.string());
    overrides().files[std::string(name)] = {p.string(), ss.str()};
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
