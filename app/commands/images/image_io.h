// PNG files through OpenImageIO, loaded on first use from glyphscope-imageio.so beside the
// executable (app/commands/images/image_io.cpp); glyphscope-bench writes JSON only.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "result.h"

namespace gs {

/// Writes 8-bit pixels, `channels` 1 (grey), 3 (RGB) or 4 (RGBA), top row first.
Result<void> writePng(const std::string& path, int width, int height, int channels, const std::vector<uint8_t>& pixels);

/// Writes 16-bit pixels (`channels` 1 grey, 2 grey + alpha, 3 RGB or 4 RGBA), top row first.
Result<void> writePng16(const std::string& path, int width, int height, int channels,
                        const std::vector<uint16_t>& pixels);

struct LoadedImage {
    int width = 0, height = 0, channels = 0;
    std::vector<uint8_t> pixels;
};
Result<LoadedImage> readImage(const std::string& path);

}  // namespace gs
