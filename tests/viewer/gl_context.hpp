// The headless OpenGL context of the viewer tests, or the reason there is
// none. A test that draws starts with TELENANO_REQUIRE_GL(): without an EGL
// device it fails under CI (CI set) and is skipped with the reason elsewhere,
// like TELENANO_REQUIRE_SAMPLES does for the sample scans.
#pragma once

#include <string>

#include <gtest/gtest.h>

#include "samples.hpp"
#include "telenano/core/error.hpp"
#include "telenano/viewer/headless_context.hpp"

namespace telenano::viewer::test {

// One context per test process, never destroyed (Mesa's own exit handlers
// may run before static destructors), made current on the calling thread at
// every call: a context of a test's own (render_still makes one) leaves none
// current when it goes.
inline HeadlessContext* gl_context(std::string& why) {
  static std::string reason;
  static HeadlessContext* context = [] {
    try {
      return new HeadlessContext();
    } catch (const Error& e) {
      reason = e.what();
      return static_cast<HeadlessContext*>(nullptr);
    }
  }();
  why = reason;
  if (context != nullptr) context->make_current();
  return context;
}

}  // namespace telenano::viewer::test

#define TELENANO_REQUIRE_GL()                                                              \
  do {                                                                                     \
    std::string why_gl_;                                                                   \
    if (::telenano::viewer::test::gl_context(why_gl_) == nullptr) {                        \
      if (::telenano::test::running_in_ci()) {                                             \
        FAIL() << "no headless OpenGL context: " << why_gl_;                               \
      } else {                                                                             \
        GTEST_SKIP() << "no headless OpenGL context: " << why_gl_;                         \
      }                                                                                    \
    }                                                                                      \
  } while (false)
