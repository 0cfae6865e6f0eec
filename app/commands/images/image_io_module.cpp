// glyphscope-imageio.so: image files through OpenImageIO, behind the C interface of
// app/commands/images/image_io_abi.h. Debian's OpenImageIO pulls in ~265 shared libraries (GDAL, OpenCV, …),
// so `glyphscope` opens this module only when it first reads or writes an image (app/commands/images/image_io.cpp).
#include <OpenImageIO/imageio.h>

#include <cstdio>
#include <string>

#include "image_io_abi.h"

namespace {

int failWith(const std::string& message, char* err, size_t errSize) {
    if (err && errSize > 0) std::snprintf(err, errSize, "%s", message.c_str());
    return 1;
}

int writeImage(const char* path, int width, int height, int channels, int bitsPerChannel, const void* pixels, char* err,
               size_t errSize) {
    if (bitsPerChannel != 8 && bitsPerChannel != 16)
        return failWith(std::string(path) + ": " + std::to_string(bitsPerChannel) + " bits a channel cannot be written.", err,
                        errSize);
    const OIIO::TypeDesc type = bitsPerChannel == 16 ? OIIO::TypeDesc::UINT16 : OIIO::TypeDesc::UINT8;
    auto out = OIIO::ImageOutput::create(path);
    if (!out) return failWith(std::string(path) + ": cannot create an image file of this type.", err, errSize);
    OIIO::ImageSpec spec(width, height, channels, type);
    // The pixels are data (distance fields, selectors), not colour over alpha: stored as given,
    // never un-premultiplied by the alpha channel on the way.
    spec.attribute("oiio:UnassociatedAlpha", 1);
    if (!out->open(path, spec)) return failWith(std::string(path) + ": cannot be written (" + out->geterror() + ").", err, errSize);
    bool ok = out->write_image(type, pixels);
    ok = out->close() && ok;
    if (!ok) return failWith(std::string(path) + ": write failed (" + out->geterror() + ").", err, errSize);
    return 0;
}

int readImage(const char* path, int* width, int* height, int* channels, unsigned char* (*alloc)(void*, size_t),
              void* ctx, char* err, size_t errSize) {
    auto in = OIIO::ImageInput::open(path);
    if (!in) return failWith(std::string(path) + ": cannot be read as an image.", err, errSize);
    const OIIO::ImageSpec& spec = in->spec();
    *width = spec.width;
    *height = spec.height;
    *channels = spec.nchannels;
    unsigned char* pixels = alloc(ctx, static_cast<size_t>(spec.width) * spec.height * spec.nchannels);
    if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, pixels))
        return failWith(std::string(path) + ": read failed (" + in->geterror() + ").", err, errSize);
    in->close();
    return 0;
}

const GsImageIoApi kApi = {GS_IMAGEIO_ABI_VERSION, writeImage, readImage};

}  // namespace

extern "C" __attribute__((visibility("default"))) const GsImageIoApi* gsImageIoApi(void) { return &kApi; }
