// A headless OpenGL 4.5 core context through EGL: the device platform first (a real GPU when
// there is one), then Mesa's surfaceless platform. It draws nothing itself; the inspector's
// window context comes from GLFW in app/, and the renderers run in either.
#pragma once
#include <memory>
#include <string>

#include "result.h"

namespace gs {

struct DeviceInfo {
    std::string vendor, renderer, version;
    bool software = false;  // llvmpipe, softpipe, swrast: timer queries are not trusted there
};

/// Reads GL_VENDOR/RENDERER/VERSION of the current context.
DeviceInfo currentDeviceInfo();

class HeadlessContext {
public:
    /// Creates and makes current a context; the error says which platforms were tried and why they failed.
    static Result<std::unique_ptr<HeadlessContext>> create();
    ~HeadlessContext();
    HeadlessContext(const HeadlessContext&) = delete;
    HeadlessContext& operator=(const HeadlessContext&) = delete;
    const DeviceInfo& device() const { return device_; }
    const std::string& platform() const { return platform_; }  // "device" or "surfaceless"
    bool robust() const { return robust_; }

private:
    HeadlessContext() = default;
    void* display_ = nullptr;
    void* context_ = nullptr;
    DeviceInfo device_;
    std::string platform_;
    bool robust_ = false;
};

}  // namespace gs
