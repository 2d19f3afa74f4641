# The 3-D Nano Graphics (paper Sec. 4.2), rendering only: the OpenGL 3.3
# renderer of the scan, the tip, the force and the objects, its overlay text (Dear ImGui's
# draw lists), headless EGL stills to PNG and the render benchmark. No
# window, no GUI, no session: the gui module sits on top of it.
# No GL loader: the GL entry points come from GLVND's libOpenGL, which
# dispatches to whichever context (EGL or GLX) is current.
set(OpenGL_GL_PREFERENCE GLVND)
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
find_package(PkgConfig REQUIRED)
# Debian's libimgui.a (1.86) has no CMake config, only pkg-config; the
# viewer uses its core and OpenGL 3 backend (the GLFW backend is the gui's).
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
telenano_add_module(NAME viewer DEPS telenano::surface telenano::deformation telenano::objects
                    PRIVATE_DEPS OpenGL::OpenGL OpenGL::EGL PkgConfig::IMGUI PNG::PNG fmt::fmt)
