#include "gl_context.h"

#include <epoxy/egl.h>
#include <epoxy/gl.h>

#include <cstdlib>
#include <cstring>
#include <vector>

namespace gs {

DeviceInfo currentDeviceInfo() {
    DeviceInfo d;
    auto str = [](GLenum e) {
        const GLubyte* s = glGetString(e);
        return s ? std::string(reinterpret_cast<const char*>(s)) : std::string();
    };
    d.vendor = str(GL_VENDOR);
    d.renderer = str(GL_RENDERER);
    d.version = str(GL_VERSION);
    for (const char* sw : {"llvmpipe", "softpipe", "swrast", "SVGA3D", "Software"})
        if (d.renderer.find(sw) != std::string::npos) d.software = true;
    return d;
}

namespace {

bool hasExtension(const char* list, const char* name) {
    if (!list) return false;
    std::size_t n = std::strlen(name);
    for (const char* p = list; (p = std::strstr(p, name)); p += n)
        if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
    return false;
}

// Initializes `dpy` and makes a 4.5 core context current on it; on failure the reason.
std::string tryDisplay(EGLDisplay dpy, EGLContext& ctx, bool& robust) {
    if (dpy == EGL_NO_DISPLAY) return "no display";
    EGLint major = 0, minor = 0;
    if (!eglInitialize(dpy, &major, &minor)) return "eglInitialize failed (0x" + std::to_string(eglGetError()) + ")";
    const char* exts = eglQueryString(dpy, EGL_EXTENSIONS);
    if (!eglBindAPI(EGL_OPENGL_API)) {
        eglTerminate(dpy);
        return "no desktop OpenGL API";
    }
    EGLConfig config = EGL_NO_CONFIG_KHR;
    if (!hasExtension(exts, "EGL_KHR_no_config_context")) {
        const EGLint attribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
        EGLint count = 0;
        if (!eglChooseConfig(dpy, attribs, &config, 1, &count) || count == 0) {
            eglTerminate(dpy);
            return "no OpenGL-renderable config";
        }
    }
    if (!hasExtension(exts, "EGL_KHR_surfaceless_context")) {
        eglTerminate(dpy);
        return "no EGL_KHR_surfaceless_context";
    }
    // Ask for reset notification first, so a GPU reset during a benchmark is detected.
    const EGLint robustAttribs[] = {EGL_CONTEXT_MAJOR_VERSION, 4, EGL_CONTEXT_MINOR_VERSION, 5,
                                    EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                    EGL_CONTEXT_OPENGL_ROBUST_ACCESS, EGL_TRUE,
                                    EGL_CONTEXT_OPENGL_RESET_NOTIFICATION_STRATEGY, EGL_LOSE_CONTEXT_ON_RESET,
                                    EGL_NONE};
    const EGLint plainAttribs[] = {EGL_CONTEXT_MAJOR_VERSION, 4, EGL_CONTEXT_MINOR_VERSION, 5,
                                   EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
    robust = true;
    ctx = eglCreateContext(dpy, config, EGL_NO_CONTEXT, robustAttribs);
    if (ctx == EGL_NO_CONTEXT) {
        robust = false;
        ctx = eglCreateContext(dpy, config, EGL_NO_CONTEXT, plainAttribs);
    }
    if (ctx == EGL_NO_CONTEXT) {
        eglTerminate(dpy);
        return "cannot create an OpenGL 4.5 core context (0x" + std::to_string(eglGetError()) + ")";
    }
    if (!eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx)) {
        eglDestroyContext(dpy, ctx);
        eglTerminate(dpy);
        return "eglMakeCurrent failed";
    }
    return {};
}

}  // namespace

Result<std::unique_ptr<HeadlessContext>> HeadlessContext::create() {
    std::unique_ptr<HeadlessContext> hc(new HeadlessContext());
    std::string why;
    const char* clientExts = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (!clientExts) return makeError("No OpenGL context: EGL is not available (no EGL client extensions).");
    // GLYPHSCOPE_EGL_PLATFORM=surfaceless skips the device platform (to force Mesa on a GPU machine).
    const char* only = std::getenv("GLYPHSCOPE_EGL_PLATFORM");
    bool tryDevice = !only || std::strcmp(only, "device") == 0;
    bool trySurfaceless = !only || std::strcmp(only, "surfaceless") == 0;
    EGLContext ctx = EGL_NO_CONTEXT;
    bool robust = false;
    if (tryDevice && hasExtension(clientExts, "EGL_EXT_device_enumeration") &&
        hasExtension(clientExts, "EGL_EXT_platform_device")) {
        EGLDeviceEXT devices[16];
        EGLint n = 0;
        if (eglQueryDevicesEXT(16, devices, &n)) {
            // Hardware devices first: a software device is only the surfaceless fallback again.
            std::vector<EGLDeviceEXT> order;
            for (int pass = 0; pass < 2; ++pass)
                for (EGLint i = 0; i < n; ++i) {
                    const char* dexts = eglQueryDeviceStringEXT(devices[i], EGL_EXTENSIONS);
                    bool sw = hasExtension(dexts, "EGL_MESA_device_software");
                    if (sw == (pass == 1)) order.push_back(devices[i]);
                }
            for (EGLDeviceEXT dev : order) {
                EGLDisplay dpy = eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, dev, nullptr);
                std::string r = tryDisplay(dpy, ctx, robust);
                if (r.empty()) {
                    hc->display_ = dpy;
                    hc->platform_ = "device";
                    break;
                }
                why += "device: " + r + "; ";
            }
        } else {
            why += "device: eglQueryDevicesEXT failed; ";
        }
    }
    if (ctx == EGL_NO_CONTEXT && trySurfaceless && hasExtension(clientExts, "EGL_MESA_platform_surfaceless")) {
        EGLDisplay dpy = eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
        std::string r = tryDisplay(dpy, ctx, robust);
        if (r.empty()) {
            hc->display_ = dpy;
            hc->platform_ = "surfaceless";
        } else {
            why += "surfaceless: " + r + "; ";
        }
    }
    if (ctx == EGL_NO_CONTEXT) {
        if (why.empty()) why = "no usable EGL platform; ";
        why.resize(why.size() - 2);
        return makeError("No OpenGL 4.5 context could be made through EGL (" + why + ").");
    }
    hc->context_ = ctx;
    hc->robust_ = robust;
    hc->device_ = currentDeviceInfo();
    return hc;
}

HeadlessContext::~HeadlessContext() {
    if (display_) {
        eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        if (context_) eglDestroyContext(display_, context_);
        eglTerminate(display_);
    }
}

}  // namespace gs
