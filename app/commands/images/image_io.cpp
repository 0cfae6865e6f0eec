// Image files for `glyphscope`: the OpenImageIO code lives in the module glyphscope-imageio.so
// beside the executable (app/commands/images/image_io_module.cpp), opened with dlopen on the first read or write,
// so commands that write no image (and --help) never load OpenImageIO's ~265 libraries.
#include "image_io.h"

#include <dlfcn.h>

#include <filesystem>
#include <string>

#include "image_io_abi.h"

namespace gs {

namespace {

constexpr const char* kModuleName = "glyphscope-imageio.so";

struct ImageModule {
    const GsImageIoApi* api = nullptr;
    std::string error;  // why api is null
};

// The directory of the running executable (/proc/self/exe), where the build and an install put
// the module.
std::filesystem::path executableDir() {
    std::error_code ec;
    auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    return ec ? std::filesystem::path() : exe.parent_path();
}

ImageModule openModule() {
    ImageModule m;
    std::filesystem::path dir = executableDir();
    if (dir.empty()) {
        m.error = std::string("cannot find ") + kModuleName + ": /proc/self/exe does not name the executable.";
        return m;
    }
    std::string path = (dir / kModuleName).string();
    // Never closed: OpenImageIO keeps threads and plugins until the process ends.
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
        const char* why = dlerror();
        m.error = "cannot open the image module " + path + " (" + (why ? why : "unknown reason") +
                  "); image files need it beside the glyphscope executable.";
        return m;
    }
    auto entry = reinterpret_cast<GsImageIoEntry>(dlsym(handle, GS_IMAGEIO_ENTRY));
    const GsImageIoApi* api = entry ? entry() : nullptr;
    if (!api || api->version != GS_IMAGEIO_ABI_VERSION) {
        m.error = path + " is not this glyphscope's image module (" +
                  (api ? "interface version " + std::to_string(api->version) : std::string("no ") + GS_IMAGEIO_ENTRY) +
                  ", expected " + std::to_string(GS_IMAGEIO_ABI_VERSION) + "); rebuild it with glyphscope.";
        return m;
    }
    m.api = api;
    return m;
}

const ImageModule& imageModule() {
    static const ImageModule m = openModule();  // thread-safe, once
    return m;
}

}  // namespace

Result<void> writePng(const std::string& path, int width, int height, int channels, const std::vector<uint8_t>& pixels) {
    const ImageModule& m = imageModule();
    if (!m.api) return makeError(m.error);
    char err[1024] = "";
    if (m.api->writeImage(path.c_str(), width, height, channels, 8, pixels.data(), err, sizeof err) != 0)
        return makeError(err);
    return {};
}

Result<void> writePng16(const std::string& path, int width, int height, int channels,
                        const std::vector<uint16_t>& pixels) {
    const ImageModule& m = imageModule();
    if (!m.api) return makeError(m.error);
    char err[1024] = "";
    if (m.api->writeImage(path.c_str(), width, height, channels, 16, pixels.data(), err, sizeof err) != 0)
        return makeError(err);
    return {};
}

Result<LoadedImage> readImage(const std::string& path) {
    const ImageModule& m = imageModule();
    if (!m.api) return makeError(m.error);
    LoadedImage img;
    char err[1024] = "";
    auto alloc = [](void* ctx, size_t bytes) -> unsigned char* {
        auto* pixels = static_cast<std::vector<uint8_t>*>(ctx);
        pixels->resize(bytes);
        return pixels->data();
    };
    if (m.api->readImage(path.c_str(), &img.width, &img.height, &img.channels, alloc, &img.pixels, err, sizeof err) != 0)
        return makeError(err);
    return img;
}

}  // namespace gs
