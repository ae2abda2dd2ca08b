// viewer_window.cpp: see viewer_window.h.
#include "viewer_window.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>

#include <GLFW/glfw3.h>  // with the system's GL/gl.h (OpenGL 1.1 calls: textures, glReadPixels)
#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>

#include "common/error.h"

namespace ls {
namespace {

constexpr int kPanelWidth = 330;   // screen pixels: the panel's column at the right
constexpr int kMinHeight = 620;    // the first window's height at least, so the panel fits
constexpr int kMinFree = 64;       // the smallest free area a resized window keeps, each way

// GLFW reports errors through a callback; the last one names the problem.
std::string g_glfw_error;
void remember_glfw_error(int, const char* description) { g_glfw_error = description ? description : "unknown"; }

// Scroll clicks, collected by the callback between polls (Dear ImGui chains to it).
double g_scroll = 0;
void collect_scroll(GLFWwindow*, double, double y) { g_scroll += y; }

}  // namespace

bool WindowInput::any() const {
  return drag_x != 0 || drag_y != 0 || scroll != 0 || fly_forward != 0 || fly_right != 0 || fly_up != 0 || reset ||
         screenshot || save_camera || toggle_overlay;
}

void require_display() {
  const char* display = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  if ((!display || !*display) && (!wayland || !*wayland))
    throw Error("view needs a display: DISPLAY is not set (on a machine without one, run it under xvfb-run)");
}

ViewerWindow::ViewerWindow(int frame_width, int frame_height, const std::string& title)
    : frame_width_(frame_width), frame_height_(frame_height) {
  // A display first: without one GLFW cannot start (and would say it less plainly).
  require_display();
  glfwSetErrorCallback(remember_glfw_error);
  if (!glfwInit()) throw Error("view cannot open a window: " + g_glfw_error);

  // The first window: the frame at 1:1 and the panel beside it; resizable.
  glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
  glfwWindowHint(GLFW_RED_BITS, 8);
  glfwWindowHint(GLFW_GREEN_BITS, 8);
  glfwWindowHint(GLFW_BLUE_BITS, 8);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 0);
  window_ = glfwCreateWindow(frame_width + kPanelWidth, std::max(frame_height, kMinHeight), title.c_str(), nullptr,
                             nullptr);
  if (!window_) {
    glfwTerminate();
    throw Error("view cannot open an OpenGL 3.0 window: " + g_glfw_error);
  }
  glfwSetWindowSizeLimits(window_, kPanelWidth + kMinFree, kMinFree, GLFW_DONT_CARE, GLFW_DONT_CARE);
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(0);  // trace as fast as it goes; the frame time is the tracer's
  glfwSetScrollCallback(window_, collect_scroll);

  // Dear ImGui on GLFW and OpenGL 3 (its own GL loader); our calls are OpenGL 1.1.
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini left in the working folder
  imgui_glfw_ = ImGui_ImplGlfw_InitForOpenGL(window_, true);
  imgui_gl_ = imgui_glfw_ && ImGui_ImplOpenGL3_Init("#version 130");
  if (!imgui_gl_) {
    close();
    throw Error("view cannot start Dear ImGui on this OpenGL context");
  }

  // The frame's texture: nearest texel, so each framebuffer pixel shows exactly one texel.
  glGenTextures(1, &texture_);
  glBindTexture(GL_TEXTURE_2D, texture_);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, frame_width, frame_height, 0, GL_RGB, GL_UNSIGNED_BYTE, nullptr);
  glfwGetCursorPos(window_, &last_x_, &last_y_);
}

ViewerWindow::~ViewerWindow() { close(); }

void ViewerWindow::close() {
  if (texture_) glDeleteTextures(1, &texture_);
  texture_ = 0;
  if (imgui_gl_) ImGui_ImplOpenGL3_Shutdown();
  if (imgui_glfw_) ImGui_ImplGlfw_Shutdown();
  if (ImGui::GetCurrentContext()) ImGui::DestroyContext();
  imgui_gl_ = imgui_glfw_ = false;
  if (window_) {
    glfwDestroyWindow(window_);
    glfwTerminate();
  }
  window_ = nullptr;
}

bool ViewerWindow::should_close() const { return glfwWindowShouldClose(window_); }

WindowInput ViewerWindow::poll(double wait_seconds) {
  g_scroll = 0;
  if (wait_seconds > 0)
    glfwWaitEventsTimeout(wait_seconds);
  else
    glfwPollEvents();
  WindowInput in;
  const ImGuiIO& io = ImGui::GetIO();
  // The mouse: a drag with the left button orbits, the wheel zooms, unless the panel has it.
  double x, y;
  glfwGetCursorPos(window_, &x, &y);
  if (!io.WantCaptureMouse) {
    if (glfwGetMouseButton(window_, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS) {
      in.drag_x = x - last_x_;
      in.drag_y = y - last_y_;
    }
    in.scroll = g_scroll;
  }
  last_x_ = x;
  last_y_ = y;
  // The keys: WASD/QE fly while held; R, P, C, O act once per press; Escape closes.
  if (!io.WantCaptureKeyboard) {
    auto held = [&](int key) { return glfwGetKey(window_, key) == GLFW_PRESS ? 1.0 : 0.0; };
    in.fly_forward = held(GLFW_KEY_W) - held(GLFW_KEY_S);
    in.fly_right = held(GLFW_KEY_D) - held(GLFW_KEY_A);
    in.fly_up = held(GLFW_KEY_E) - held(GLFW_KEY_Q);
    const int once[4] = {GLFW_KEY_R, GLFW_KEY_P, GLFW_KEY_C, GLFW_KEY_O};
    bool* flags[4] = {&in.reset, &in.screenshot, &in.save_camera, &in.toggle_overlay};
    for (int i = 0; i < 4; ++i) {
      const bool down = held(once[i]) > 0;
      *flags[i] = down && !key_down_[i];
      key_down_[i] = down;
    }
    if (held(GLFW_KEY_ESCAPE) > 0) glfwSetWindowShouldClose(window_, GLFW_TRUE);
  }
  return in;
}

void ViewerWindow::set_frame(const std::vector<uint8_t>& rgb) {
  if (rgb.size() != static_cast<size_t>(frame_width_) * frame_height_ * 3)
    throw Error("view: frame of the wrong size for the window");
  glBindTexture(GL_TEXTURE_2D, texture_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, frame_width_, frame_height_, GL_RGB, GL_UNSIGNED_BYTE, rgb.data());
}

void ViewerWindow::begin_panel() {
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
}

void ViewerWindow::resize(int width, int height) {
  if (width < kPanelWidth + kMinFree || height < kMinFree)
    throw Error("view: the window must be at least " + std::to_string(kPanelWidth + kMinFree) + " x " +
                std::to_string(kMinFree) + " pixels (the panel is " + std::to_string(kPanelWidth) + " wide)");
  glfwSetWindowSize(window_, width, height);
  // Wait (a little) for the window system to apply it; the framebuffer follows.
  for (int tries = 0; tries < 100; ++tries) {
    int w = 0, h = 0;
    glfwGetWindowSize(window_, &w, &h);
    if (w == width && h == height) break;
    glfwWaitEventsTimeout(0.01);
  }
}

float ViewerWindow::panel_x() const { return ImGui::GetIO().DisplaySize.x - panel_width(); }
float ViewerWindow::panel_width() const { return static_cast<float>(kPanelWidth); }
float ViewerWindow::panel_height() const { return ImGui::GetIO().DisplaySize.y; }

ViewerWindow::FrameRect ViewerWindow::frame_rect() const {
  // The free area: the framebuffer left of the panel's column.
  int width, height, window_width, window_height;
  glfwGetFramebufferSize(window_, &width, &height);
  glfwGetWindowSize(window_, &window_width, &window_height);
  const double pixels_per_point = window_width > 0 ? static_cast<double>(width) / window_width : 1.0;
  const int free_width = std::max(1, width - static_cast<int>(std::lround(kPanelWidth * pixels_per_point)));
  // The largest rectangle of the frame's aspect ratio in it, centred.
  const double scale = std::min(static_cast<double>(free_width) / frame_width_, static_cast<double>(height) / frame_height_);
  FrameRect r;
  r.width = std::max(1, std::min(free_width, static_cast<int>(std::lround(frame_width_ * scale))));
  r.height = std::max(1, std::min(height, static_cast<int>(std::lround(frame_height_ * scale))));
  r.x = (free_width - r.width) / 2;
  r.y = (height - r.height) / 2;
  return r;
}

void ViewerWindow::draw() {
  // The frame: a quad over its rectangle of the free area, behind the panel.
  const ImVec2 scale = ImGui::GetIO().DisplayFramebufferScale;
  const FrameRect r = frame_rect();
  ImGui::GetBackgroundDrawList()->AddImage(reinterpret_cast<ImTextureID>(static_cast<intptr_t>(texture_)),
                                           ImVec2(r.x / scale.x, r.y / scale.y),
                                           ImVec2((r.x + r.width) / scale.x, (r.y + r.height) / scale.y));
  ImGui::Render();
  int width, height;
  glfwGetFramebufferSize(window_, &width, &height);
  glViewport(0, 0, width, height);
  glDisable(GL_DITHER);
  glClearColor(0.12f, 0.12f, 0.12f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

std::vector<uint8_t> ViewerWindow::read_pixels(int width, int height) const {
  // GL counts rows from the bottom: read the top-left block, then flip.
  int framebuffer_width, framebuffer_height;
  glfwGetFramebufferSize(window_, &framebuffer_width, &framebuffer_height);
  std::vector<uint8_t> bottom_up(static_cast<size_t>(width) * height * 3);
  while (glGetError() != GL_NO_ERROR) {
  }
  glReadBuffer(GL_BACK);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, framebuffer_height - height, width, height, GL_RGB, GL_UNSIGNED_BYTE, bottom_up.data());
  if (glGetError() != GL_NO_ERROR) throw Error("view: the frame could not be read back from the window");
  std::vector<uint8_t> rgb(bottom_up.size());
  const size_t row = static_cast<size_t>(width) * 3;
  for (int y = 0; y < height; ++y) std::copy_n(&bottom_up[(height - 1 - y) * row], row, &rgb[y * row]);
  return rgb;
}

std::vector<uint8_t> ViewerWindow::read_frame() const {
  // The drawn frame, one pixel per texel: the window's pixel at each texel's
  // centre. Texel i of a frame drawn w pixels wide covers the pixels from
  // i * w / frame_width on, so its centre is pixel floor((i + 0.5) * w / frame_width).
  int window_width, window_height;
  const std::vector<uint8_t> window = read_window(window_width, window_height);
  const FrameRect r = frame_rect();
  std::vector<uint8_t> rgb(static_cast<size_t>(frame_width_) * frame_height_ * 3);
  for (int y = 0; y < frame_height_; ++y) {
    const int wy = r.y + static_cast<int>((y + 0.5) * r.height / frame_height_);
    for (int x = 0; x < frame_width_; ++x) {
      const int wx = r.x + static_cast<int>((x + 0.5) * r.width / frame_width_);
      std::copy_n(&window[(static_cast<size_t>(wy) * window_width + wx) * 3], 3,
                  &rgb[(static_cast<size_t>(y) * frame_width_ + x) * 3]);
    }
  }
  return rgb;
}

std::vector<uint8_t> ViewerWindow::read_window(int& width, int& height) const {
  glfwGetFramebufferSize(window_, &width, &height);
  return read_pixels(width, height);
}

void ViewerWindow::present() { glfwSwapBuffers(window_); }

}  // namespace ls
