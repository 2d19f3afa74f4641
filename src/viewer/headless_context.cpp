#include "telenano/viewer/headless_context.hpp"

#include <cstring>
#include <string_view>

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <fmt/format.h>

#include "gl.hpp"
#include "telenano/core/error.hpp"

namespace telenano::viewer {
namespace {

[[noreturn]] void fail(std::string_view step) {
  throw Error(
      fmt::format("EGL: {} failed (EGL error 0x{:04x}); a headless OpenGL 3.3 context needs Mesa's EGL "
                  "(Debian packages libegl-mesa0, libgl1-mesa-dri)",
                  step, static_cast<unsigned>(eglGetError())));
}

bool has_extension(const char* list, std::string_view name) {
  if (list == nullptr) return false;
  std::string_view all(list);
  for (std::size_t pos = 0; pos < all.size();) {
    const std::size_t end = std::min(all.find(' ', pos), all.size());
    if (all.substr(pos, end - pos) == name) return true;
    pos = end + 1;
  }
  return false;
}

EGLDisplay open_display() {
  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (has_extension(client, "EGL_MESA_platform_surfaceless") && has_extension(client, "EGL_EXT_platform_base")) {
    auto get_platform_display =
        reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (get_platform_display != nullptr) {
      EGLDisplay d = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
      if (d != EGL_NO_DISPLAY) return d;
    }
  }
  // Without the surfaceless platform: EGL's default display (with
  // EGL_PLATFORM=surfaceless in the environment Mesa picks the same one).
  EGLDisplay d = eglGetDisplay(EGL_DEFAULT_DISPLAY);
  if (d == EGL_NO_DISPLAY) fail("eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA) and eglGetDisplay");
  return d;
}

}  // namespace

HeadlessContext::HeadlessContext() {
  EGLDisplay d = open_display();
  EGLint major = 0, minor = 0;
  if (eglInitialize(d, &major, &minor) == EGL_FALSE) fail("eglInitialize");
  if (eglBindAPI(EGL_OPENGL_API) == EGL_FALSE) fail("eglBindAPI(EGL_OPENGL_API)");
  const char* ext = eglQueryString(d, EGL_EXTENSIONS);
  if (!has_extension(ext, "EGL_KHR_surfaceless_context"))
    throw Error("EGL: the display has no EGL_KHR_surfaceless_context: cannot render without a window");

  const EGLint attribs[] = {
      EGL_CONTEXT_MAJOR_VERSION,           3,       EGL_CONTEXT_MINOR_VERSION, 3, EGL_CONTEXT_OPENGL_PROFILE_MASK,
      EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
  EGLConfig config = nullptr;  // EGL_NO_CONFIG_KHR: the context never draws to an EGL surface
  if (!has_extension(ext, "EGL_KHR_no_config_context")) {
    const EGLint want[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    EGLint count = 0;
    if (eglChooseConfig(d, want, &config, 1, &count) == EGL_FALSE || count < 1) fail("eglChooseConfig");
  }
  EGLContext c = eglCreateContext(d, config, EGL_NO_CONTEXT, attribs);
  if (c == EGL_NO_CONTEXT) fail("eglCreateContext (OpenGL 3.3 core)");
  display_ = d;
  context_ = c;
  make_current();
  const auto* r = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const auto* v = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  renderer_ = r != nullptr ? r : "";
  version_ = v != nullptr ? v : "";
}

HeadlessContext::~HeadlessContext() {
  if (eglGetCurrentContext() == static_cast<EGLContext>(context_))
    eglMakeCurrent(static_cast<EGLDisplay>(display_), EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  eglDestroyContext(static_cast<EGLDisplay>(display_), static_cast<EGLContext>(context_));
}

void HeadlessContext::make_current() {
  if (eglMakeCurrent(static_cast<EGLDisplay>(display_), EGL_NO_SURFACE, EGL_NO_SURFACE,
                     static_cast<EGLContext>(context_)) == EGL_FALSE)
    fail("eglMakeCurrent (surfaceless)");
}

}  // namespace telenano::viewer
