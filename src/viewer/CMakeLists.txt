# The viewer module: the interactive viewer of `urbanray view` (docs/viewer.md). Everything
# but viewer_window.cpp runs without a window and is unit-tested; the window is GLFW with
# OpenGL 1.x (glDrawPixels).
find_package(glfw3 3.3 REQUIRED)
find_package(OpenGL REQUIRED)
urbanray_module(viewer
  SOURCES
    view_state.cpp
    key_bindings.cpp
    orbit_camera.cpp
    progressive_film.cpp
    interactive_resolution.cpp
    frame_pass.cpp
    display_picture.cpp
    viewer_session.cpp
    screenshot_path.cpp
    viewer_window.cpp
    render_inputs_view_source.cpp
  PUBLIC_DEPS urbanray::render urbanray::mesh urbanray::materials urbanray::core
  PRIVATE_DEPS glfw OpenGL::GL
)
