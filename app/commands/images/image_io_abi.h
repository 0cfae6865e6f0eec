// The plain C interface between `glyphscope` and its image module, glyphscope-imageio.so
// (app/commands/images/image_io_module.cpp, the one file that uses OpenImageIO). Only C types cross it, so the
// executable need not load OpenImageIO's libraries until an image is read or written.
#pragma once
#include <stddef.h>

extern "C" {

/// Bumped whenever a member changes; the loader refuses a module of another version.
#define GS_IMAGEIO_ABI_VERSION 2
/// The module's one exported symbol: `const GsImageIoApi* gsImageIoApi(void)`.
#define GS_IMAGEIO_ENTRY "gsImageIoApi"

struct GsImageIoApi {
    int version;  // GS_IMAGEIO_ABI_VERSION
    /// Writes pixels of `bitsPerChannel` 8 (bytes) or 16 (host-order uint16), `channels` 1–4,
    /// top row first, to `path`, format from its extension; the channels are stored as given (an
    /// alpha channel is data, nothing is un-premultiplied). 0 on success; otherwise 1 and one
    /// sentence naming the file in `err`.
    int (*writeImage)(const char* path, int width, int height, int channels, int bitsPerChannel, const void* pixels,
                      char* err, size_t errSize);
    /// Reads `path` as 8-bit pixels: sets the size, then calls `alloc(ctx, bytes)` once for the
    /// buffer to fill. 0 on success; otherwise 1 and one sentence in `err`.
    int (*readImage)(const char* path, int* width, int* height, int* channels,
                     unsigned char* (*alloc)(void* ctx, size_t bytes), void* ctx, char* err, size_t errSize);
};

typedef const GsImageIoApi* (*GsImageIoEntry)(void);

}  // extern "C"
