// viewer_window.h: the window of `linespace view`: GLFW, OpenGL and Dear ImGui.
//
// The window shows the settings panel (drawn by the caller with Dear ImGui
// between begin_panel and draw) in a column of fixed width at its right, and
// the traced frame as a texture in the rest, the free area: scaled to fill it
// with its aspect ratio kept (nearest texel, so every texel is a block of
// pixels of its own colour), centred, the rest of the free area dark. The
// window can be resized; the frame follows. read_frame reads the frame back
// from the framebuffer that was drawn, which is how screenshots are taken:
// what the window shows, not the tracer's buffer, at one pixel per texel
// (the drawn pixel at each texel's centre). Everything GL is in this file;
// only the linespace binary links it.
#ifndef LINESPACE_VIEWER_VIEWER_WINDOW_H
#define LINESPACE_VIEWER_VIEWER_WINDOW_H

#include <cstdint>
#include <string>
#include <vector>

struct GLFWwindow;

namespace ls {

// What the mouse and keys did since the last poll (ignoring what the panel took).
struct WindowInput {
  double drag_x = 0, drag_y = 0;   // cursor motion with the left button held, pixels
  double scroll = 0;               // wheel clicks, positive away from the user
  double fly_forward = 0, fly_right = 0, fly_up = 0;  // W/S, D/A, E/Q held: +1 / -1
  bool reset = false;              // R pressed
  bool screenshot = false;         // P pressed
  bool save_camera = false;        // C pressed
  bool toggle_overlay = false;     // O pressed
  bool any() const;
};

// ls::Error unless there is a display to open a window on (DISPLAY or WAYLAND_DISPLAY).
void require_display();

class ViewerWindow {
 public:
  // A window for a frame of frame_width x frame_height pixels and the panel;
  // ls::Error when there is no display or no OpenGL context.
  ViewerWindow(int frame_width, int frame_height, const std::string& title);
  ~ViewerWindow();
  ViewerWindow(const ViewerWindow&) = delete;
  ViewerWindow& operator=(const ViewerWindow&) = delete;

  // Closed by the user (window button or Escape).
  bool should_close() const;
  // Handle window events (waiting up to `wait_seconds` for one) and collect the input.
  WindowInput poll(double wait_seconds);
  // The frame to show: 8-bit RGB, row-major from the top-left, frame_width x frame_height.
  void set_frame(const std::vector<uint8_t>& rgb);
  // Start the panel's Dear ImGui frame; the caller then draws the panel's widgets.
  void begin_panel();
  // Draw the frame and the panel into the back buffer.
  void draw();
  // The frame's pixels as drawn (read from the back buffer after draw()), RGB from the top-left.
  std::vector<uint8_t> read_frame() const;
  // The whole window as drawn, panel included (for documentation); its size in width, height.
  std::vector<uint8_t> read_window(int& width, int& height) const;
  // Show what draw() drew.
  void present();

  // Resize the window to width x height screen pixels (the script's `window`
  // step; the user drags its border); ls::Error below the smallest size.
  void resize(int width, int height);

  // Where the panel goes: the column at the window's right, in window coordinates.
  float panel_x() const;
  float panel_width() const;
  float panel_height() const;

  // Where the frame is drawn, in framebuffer pixels from the top-left: the
  // largest rectangle of the frame's aspect ratio inside the free area,
  // centred in it (whole pixels).
  struct FrameRect {
    int x, y, width, height;
  };
  FrameRect frame_rect() const;

 private:
  void close();  // the window, Dear ImGui and GLFW, whatever of them was started
  // A width x height block of the back buffer from its top-left corner, RGB rows from the top.
  std::vector<uint8_t> read_pixels(int width, int height) const;

  GLFWwindow* window_ = nullptr;
  int frame_width_, frame_height_;
  unsigned texture_ = 0;
  bool imgui_glfw_ = false, imgui_gl_ = false;
  double last_x_ = 0, last_y_ = 0;
  bool key_down_[4] = {false, false, false, false};  // R, P, C, O: pressed last poll
};

}  // namespace ls

#endif
