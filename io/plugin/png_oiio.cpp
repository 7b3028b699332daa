// vh_image_oiio: the PNG writer, through OpenImageIO, as a plugin. OpenImageIO
// pulls in some 270 shared libraries (OpenCV, ffmpeg, DCMTK, GStreamer…), which
// cost every vhuman process about 0.2 s and 100 MB at start-up when linked in;
// as a plugin they are loaded only by a run that writes an image.
#include <algorithm>
#include <cstring>
#include <exception>
#include <string>

#include <OpenImageIO/imageio.h>

#include "vh_png_plugin.h"

namespace {

// Two positive ints' product times 3 fits, so the size check cannot overflow.
static_assert(sizeof(size_t) >= 8);

void set_message(char* message, size_t message_size, const std::string& text) {
  if (message == nullptr || message_size == 0) return;
  const size_t n = std::min(message_size - 1, text.size());
  std::memcpy(message, text.data(), n);
  message[n] = '\0';
}

int write(int width, int height, const unsigned char* rgb, size_t rgb_size, const char* path, char* message,
          size_t message_size) {
  if (path == nullptr || *path == '\0') {
    set_message(message, message_size, "no file name");
    return 1;
  }
  if (width <= 0 || height <= 0 || rgb == nullptr ||
      rgb_size != static_cast<size_t>(width) * static_cast<size_t>(height) * 3) {
    set_message(message, message_size, "expected width × height × 3 bytes of RGB, " + std::to_string(width) +
                                           " × " + std::to_string(height) + " pixels, got " +
                                           std::to_string(rgb_size) + " bytes");
    return 1;
  }
  // By format name, not by the path's extension: the caller's temporary file
  // need not end in ".png".
  auto out = OIIO::ImageOutput::create("png");
  if (!out) {
    const std::string e = OIIO::geterror();
    set_message(message, message_size, "OpenImageIO has no PNG writer" + (e.empty() ? "" : ": " + e));
    return 1;
  }
  const OIIO::ImageSpec spec(width, height, 3, OIIO::TypeDesc::UINT8);
  bool ok = out->open(path, spec) && out->write_image(OIIO::TypeDesc::UINT8, rgb);
  ok = out->close() && ok;
  if (!ok) {
    const std::string e = out->geterror();
    set_message(message, message_size, e.empty() ? "OpenImageIO could not write the file" : e);
    return 1;
  }
  return 0;
}

}  // namespace

extern "C" __attribute__((visibility("default"))) int vh_png_write_v1(int width, int height,
                                                                       const unsigned char* rgb, size_t rgb_size,
                                                                       const char* path, char* message,
                                                                       size_t message_size) {
  // Nothing may unwind into the C caller.
  try {
    return write(width, height, rgb, rgb_size, path, message, message_size);
  } catch (const std::exception& e) {
    set_message(message, message_size, e.what());
  } catch (...) {
    set_message(message, message_size, "unknown error in the PNG writer");
  }
  return 1;
}
