#include "png_plugin.h"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <system_error>
#include <vector>

#include "vh_png_plugin.h"

// Both set by io/CMakeLists.txt from the plugin target.
#ifndef VH_IMAGE_PLUGIN_NAME
#error "VH_IMAGE_PLUGIN_NAME: the plugin's file name, e.g. libvh_image_oiio.so"
#endif
#ifndef VH_IMAGE_PLUGIN_PATH
#error "VH_IMAGE_PLUGIN_PATH: the absolute path of the built plugin"
#endif

namespace vh::io::detail {
namespace {

using WriteFn = decltype(&vh_png_write_v1);

struct Plugin {
  WriteFn write = nullptr;
  std::string error;  // when write is null: what was tried, and why each failed
};

// dlerror() text, without the path it often starts with (the caller names it).
std::string load_error(const std::string& path) {
  const char* e = dlerror();
  std::string s = e ? e : "unknown error";
  if (s.compare(0, path.size() + 2, path + ": ") == 0) s.erase(0, path.size() + 2);
  return s;
}

const char* env_path() {
  const char* env = std::getenv("VH_IMAGE_PLUGIN");
  return env != nullptr && *env != '\0' ? env : nullptr;
}

std::vector<std::string> candidates() {
  if (const char* env = env_path()) return {env};
  std::vector<std::string> out;
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec && exe.has_parent_path()) out.push_back((exe.parent_path() / VH_IMAGE_PLUGIN_NAME).string());
  if (out.empty() || out.front() != VH_IMAGE_PLUGIN_PATH) out.emplace_back(VH_IMAGE_PLUGIN_PATH);
  return out;
}

Plugin load() {
  std::string tried;
  for (const std::string& path : candidates()) {
    // RTLD_LOCAL: OpenImageIO's symbols stay out of the program's namespace.
    // Never closed: the writer is wanted again by the next frame.
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (handle == nullptr) {
      tried += "\n  " + path + ": " + load_error(path);
      continue;
    }
    if (void* fn = dlsym(handle, VH_PNG_WRITE_SYMBOL)) return {reinterpret_cast<WriteFn>(fn), {}};
    tried += "\n  " + path + ": " + load_error(path);
    dlclose(handle);
  }
  return {nullptr, "no PNG writer: cannot load the plugin " VH_IMAGE_PLUGIN_NAME "; tried" + tried +
                       (env_path() ? "\n(from VH_IMAGE_PLUGIN, which when set is the only place tried)"
                                   : "\n(VH_IMAGE_PLUGIN=PATH names the plugin file)")};
}

}  // namespace

void plugin_write_png(const std::string& path, int width, int height, const unsigned char* rgb,
                      std::size_t rgb_size) {
  // Loaded once per process; a static's initialisation is thread-safe.
  static const Plugin plugin = load();
  if (plugin.write == nullptr) throw std::runtime_error(plugin.error);
  char message[512] = "";
  if (plugin.write(width, height, rgb, rgb_size, path.c_str(), message, sizeof message) != 0)
    throw std::runtime_error(*message ? message : "the PNG writer failed without a reason");
}

}  // namespace vh::io::detail
