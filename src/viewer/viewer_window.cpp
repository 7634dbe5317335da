#include "viewer/viewer_window.h"

#include <cstdint>
#include <iostream>
#include <memory>
#include <vector>

#include <GLFW/glfw3.h>  // with the system's OpenGL 1.x header (glDrawPixels)

#include "viewer/key_bindings.h"
#include "viewer/screenshot_path.h"

namespace urbanray::viewer {
namespace {

// GLFW reports errors through a callback; the last one explains a failed glfwInit or window.
std::string& last_glfw_error() {
  static std::string error;
  return error;
}

void remember_glfw_error(int /*code*/, const char* description) {
  last_glfw_error() = description != nullptr ? description : "unknown error";
}

std::string no_display_message(const std::string& what) {
  return what +
         ": urbanray view needs a window on an X display with OpenGL; set DISPLAY, or run it "
         "under a virtual display: xvfb-run -a urbanray view scene.xml ... (GLFW: " +
         last_glfw_error() + ")";
}

// glfwInit and glfwTerminate, paired.
struct GlfwLibrary {
  GlfwLibrary() {
    glfwSetErrorCallback(remember_glfw_error);
    if (glfwInit() != GLFW_TRUE) throw DisplayUnavailable(no_display_message("no display"));
  }
  ~GlfwLibrary() { glfwTerminate(); }
  GlfwLibrary(const GlfwLibrary&) = delete;
  GlfwLibrary& operator=(const GlfwLibrary&) = delete;
};

struct WindowDeleter {
  void operator()(GLFWwindow* window) const { glfwDestroyWindow(window); }
};

// What the GLFW callbacks reach through the window's user pointer.
struct WindowState {
  ViewerSession* session = nullptr;
  bool screenshot_requested = false;
};

WindowState& state_of(GLFWwindow* window) {
  return *static_cast<WindowState*>(glfwGetWindowUserPointer(window));
}

void on_key(GLFWwindow* window, int key, int /*scancode*/, int action, int /*mods*/) {
  if (action == GLFW_RELEASE) return;
  const std::optional<ViewAction> view_action = action_for_key(key);
  if (!view_action) return;
  // Holding an arrow key steps through time; every other key acts once per press.
  const bool repeats =
      *view_action == ViewAction::previous_step || *view_action == ViewAction::next_step;
  if (action == GLFW_REPEAT && !repeats) return;
  WindowState& state = state_of(window);
  switch (*view_action) {
    case ViewAction::quit: glfwSetWindowShouldClose(window, GLFW_TRUE); return;
    case ViewAction::screenshot: state.screenshot_requested = true; return;
    default: state.session->on_action(*view_action, glfwGetTime()); return;
  }
}

void on_mouse_button(GLFWwindow* window, int button, int action, int /*mods*/) {
  MouseButton which = MouseButton::left;
  if (button == GLFW_MOUSE_BUTTON_RIGHT) {
    which = MouseButton::right;
  } else if (button == GLFW_MOUSE_BUTTON_MIDDLE) {
    which = MouseButton::middle;
  } else if (button != GLFW_MOUSE_BUTTON_LEFT) {
    return;
  }
  double x = 0.0, y = 0.0;
  glfwGetCursorPos(window, &x, &y);
  state_of(window).session->on_mouse_button(which, action == GLFW_PRESS, x, y);
}

void on_cursor(GLFWwindow* window, double x, double y) {
  int width = 0, height = 0;
  glfwGetWindowSize(window, &width, &height);  // the cursor's units: screen coordinates
  state_of(window).session->on_cursor_moved(x, y, height, glfwGetTime());
}

void on_scroll(GLFWwindow* window, double /*x_offset*/, double y_offset) {
  state_of(window).session->on_scroll(y_offset, glfwGetTime());
}

// Shows an image filling the framebuffer: OpenGL's rows run bottom-up, the image's top-down.
void show(const materials::Image& image) {
  std::vector<std::uint8_t> rows(static_cast<std::size_t>(image.width()) *
                                 static_cast<std::size_t>(image.height()) * 3);
  std::size_t i = 0;
  for (int y = image.height() - 1; y >= 0; --y) {
    for (int x = 0; x < image.width(); ++x) {
      const materials::Rgb8 c = image.at(x, y);
      rows[i++] = c.r;
      rows[i++] = c.g;
      rows[i++] = c.b;
    }
  }
  glViewport(0, 0, image.width(), image.height());
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glRasterPos2f(-1.0f, -1.0f);  // the bottom-left corner
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glDrawPixels(image.width(), image.height(), GL_RGB, GL_UNSIGNED_BYTE, rows.data());
}

void save_screenshot(const materials::Image& picture,
                     const std::optional<std::filesystem::path>& given) {
  const std::filesystem::path path = screenshot_path(given);
  picture.write_png(path);
  std::cout << "screenshot: " << path.string() << " (" << picture.width() << "x" << picture.height()
            << ")" << std::endl;
}

}  // namespace

void require_display() { const GlfwLibrary glfw; }

void run_viewer_window(ViewerSession& session, const WindowOptions& options) {
  GlfwLibrary glfw;
  glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
  // Any OpenGL context with the fixed-function pipeline (no version asked: a compatibility
  // context, which Mesa's llvmpipe gives).
  std::unique_ptr<GLFWwindow, WindowDeleter> window(
      glfwCreateWindow(options.width, options.height, options.title.c_str(), nullptr, nullptr));
  if (!window) throw DisplayUnavailable(no_display_message("no OpenGL window"));
  glfwMakeContextCurrent(window.get());
  glfwSwapInterval(0);  // frames are paced by the renderer, not the display's refresh

  WindowState state{.session = &session};
  glfwSetWindowUserPointer(window.get(), &state);
  glfwSetKeyCallback(window.get(), on_key);
  glfwSetMouseButtonCallback(window.get(), on_mouse_button);
  glfwSetCursorPosCallback(window.get(), on_cursor);
  glfwSetScrollCallback(window.get(), on_scroll);

  int frames = 0;
  while (glfwWindowShouldClose(window.get()) == GLFW_FALSE) {
    // Idle (no events, the film at its cap): wait for input instead of spinning.
    if (session.film().complete() && !options.frames && !state.screenshot_requested) {
      glfwWaitEventsTimeout(0.5);
    } else {
      glfwPollEvents();
    }
    int width = 0, height = 0;
    glfwGetFramebufferSize(window.get(), &width, &height);
    if (width < 1 || height < 1) continue;  // minimised
    const FramePictures pictures = session.render_frame(width, height, glfwGetTime());
    show(pictures.displayed);
    glfwSwapBuffers(window.get());
    ++frames;

    const bool last_frame = options.frames && frames >= *options.frames;
    if (state.screenshot_requested || last_frame) {
      state.screenshot_requested = false;
      if (last_frame) {
        save_screenshot(pictures.picture, options.screenshot);  // a failure ends the run
        break;
      }
      try {
        save_screenshot(pictures.picture, options.screenshot);
      } catch (const std::exception& e) {
        std::cerr << "urbanray: screenshot failed: " << e.what() << std::endl;
      }
    }
  }
}

}  // namespace urbanray::viewer
