# The interactive interface (paper Sec. 4.2): the GLFW window with Dear
# ImGui's panels over a live teleoperation session, drawn by the viewer, and
# the experiment module's runners in its Experiments panel.
find_package(glfw3 3.3 REQUIRED)
find_package(PkgConfig REQUIRED)
# Debian's libimgui.a (1.86) holds the GLFW and OpenGL 3 backends.
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
telenano_add_module(NAME gui DEPS telenano::viewer telenano::runtime telenano::experiment
                    PRIVATE_DEPS glfw PkgConfig::IMGUI fmt::fmt)
