#pragma once
// The C ABI between vh_io and the PNG writer plugin (vh_image_oiio, a shared
// library built from png_oiio.cpp and loaded with dlopen the first time an
// image is written). C types only, and no exceptions across it, so the plugin
// and the program need not agree on a C++ standard library build. A change to
// the signature gets a new symbol name (…_v2), so a stale plugin fails to load
// with "undefined symbol" instead of being called wrongly.
#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

// Writes an 8-bit RGB image as a PNG file at `path` (whatever its extension).
// rgb: width × height pixels, rows top to bottom, 3 bytes a pixel, rgb_size
// bytes in all (must be width × height × 3). On failure returns nonzero and
// puts a NUL-terminated reason into `message` (message_size bytes at most,
// truncated); a file that was started may be left at `path`, which the caller
// removes. Returns 0 on success.
int vh_png_write_v1(int width, int height, const unsigned char* rgb, size_t rgb_size, const char* path,
                    char* message, size_t message_size);

#ifdef __cplusplus
}
#endif

// The symbol the loader looks up.
#define VH_PNG_WRITE_SYMBOL "vh_png_write_v1"
