// Reading the PNGs the binaries write, for the tests that run them (test_export.cpp,
// test_inspector.cpp), through stb_image: each file that includes this has its own static copy.
// It compares no images.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wshadow"
#include <stb/stb_image.h>
#pragma GCC diagnostic pop

namespace gs::test {

struct PngImage {
    int width = 0, height = 0, channels = 0;
    std::vector<uint8_t> px;  // row-major, top row first, `channels` bytes a pixel
    const uint8_t* at(int x, int y) const { return &px[(static_cast<std::size_t>(y) * width + x) * channels]; }
};

/// The PNG at `path` with `channels` bytes a pixel (1 grey, 3 RGB: stb_image converts, 16-bit
/// samples to 8); an empty image where it cannot be read.
inline PngImage loadPng(const std::string& path, int channels) {
    PngImage img;
    int n = 0;
    unsigned char* p = stbi_load(path.c_str(), &img.width, &img.height, &n, channels);
    if (!p) return {};
    img.channels = channels;
    img.px.assign(p, p + static_cast<std::size_t>(img.width) * img.height * channels);
    stbi_image_free(p);
    return img;
}

}  // namespace gs::test
