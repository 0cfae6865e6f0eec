#include "image_io.h"

#include <OpenImageIO/imageio.h>

namespace gs {

namespace {

Result<void> writeImage(const std::string& path, int width, int height, int channels, OIIO::TypeDesc type,
                        const void* pixels) {
    auto out = OIIO::ImageOutput::create(path);
    if (!out) return makeError(path + ": cannot create an image file of this type.");
    OIIO::ImageSpec spec(width, height, channels, type);
    // The pixels are data (distance fields, selectors), not colour over alpha: stored as given,
    // never un-premultiplied by the alpha channel on the way.
    spec.attribute("oiio:UnassociatedAlpha", 1);
    if (!out->open(path, spec)) return makeError(path + ": cannot be written (" + out->geterror() + ").");
    bool ok = out->write_image(type, pixels);
    ok = out->close() && ok;
    if (!ok) return makeError(path + ": write failed (" + out->geterror() + ").");
    return {};
}

}  // namespace

Result<void> writePng(const std::string& path, int width, int height, int channels, const std::vector<uint8_t>& pixels) {
    return writeImage(path, width, height, channels, OIIO::TypeDesc::UINT8, pixels.data());
}

Result<void> writePng16(const std::string& path, int width, int height, int channels,
                        const std::vector<uint16_t>& pixels) {
    return writeImage(path, width, height, channels, OIIO::TypeDesc::UINT16, pixels.data());
}

Result<LoadedImage> readImage(const std::string& path) {
    auto in = OIIO::ImageInput::open(path);
    if (!in) return makeError(path + ": cannot be read as an image.");
    const OIIO::ImageSpec& spec = in->spec();
    LoadedImage img;
    img.width = spec.width;
    img.height = spec.height;
    img.channels = spec.nchannels;
    img.pixels.resize(static_cast<std::size_t>(img.width) * img.height * img.channels);
    if (!in->read_image(0, 0, 0, img.channels, OIIO::TypeDesc::UINT8, img.pixels.data()))
        return makeError(path + ": read failed (" + in->geterror() + ").");
    in->close();
    return img;
}

}  // namespace gs
