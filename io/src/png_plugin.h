#pragma once
// The PNG writer plugin (plugin/vh_png_plugin.h), loaded with dlopen the first
// time an image is written, so that a process that writes none never maps
// OpenImageIO and its ~270 libraries. Where it is looked for, first found wins:
//   1. $VH_IMAGE_PLUGIN, the plugin file's path; when set, the only place tried;
//   2. the folder of the running executable (/proc/self/exe), where the build
//      puts it beside vhuman;
//   3. the absolute path the build wrote it to (VH_IMAGE_PLUGIN_PATH).
// A plugin that cannot be found or loaded is an error of the write, naming
// every path tried and why each failed, and is not retried in that process.
#include <cstddef>
#include <string>

namespace vh::io::detail {

// Writes width × height RGB pixels (rgb_size bytes) as a PNG file at `path`;
// throws std::runtime_error with the plugin's or the loader's reason (the
// caller adds the file name). A file left half-written is the caller's to remove.
void plugin_write_png(const std::string& path, int width, int height, const unsigned char* rgb,
                      std::size_t rgb_size);

}  // namespace vh::io::detail
