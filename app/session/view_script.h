// view_script.h: the scripted input of `linespace view --script FILE`.
//
// A script is a text file, one step per line; `#` starts a comment, blank
// lines are skipped. The viewer runs the steps in order, one per displayed
// frame, exactly as the mouse, keys and panel would, and quits after the last
// step (or at `quit`):
//
//   orbit YAW PITCH        turn the eye about the target by YAW degrees about
//                          the camera's up and PITCH degrees about its right
//                          axis (a mouse drag)
//   fly FORWARD RIGHT UP   move eye and target by that many fly steps along the
//                          view's forward, right and up axes (W/S, D/A, E/Q; a
//                          step is 1/50 of the diagonal of the scene's bounds)
//   zoom CLICKS            CLICKS scroll-wheel clicks: the eye's distance to the
//                          target times 0.9^CLICKS (positive: closer)
//   reset                  back to the scene's camera (R)
//   set NAME VALUE         a panel setting: backend (reference | embree |
//                          opencl), structure (linespace | grid), line-space,
//                          layout, sort, trace, k, min-candidates (the values of
//                          `render`'s options), plane, shadows, overlay (on | off)
//   window WIDTH HEIGHT    resize the window to WIDTH x HEIGHT pixels (a drag
//                          of its border): the frame fills the new free area
//   screenshot FILE.png    the frame as displayed, read back from the window
//   screenshot-window FILE.png  the whole window, panel included (for documentation)
//   save-camera FILE.json  the current camera as a camera file ({"camera": ...},
//                          what `render --camera` takes)
//   quit                   close the window and exit
//
// The whole script is read and checked before the window opens: a bad line
// is one error naming the file, the line and the problem.
#ifndef LINESPACE_APP_VIEW_SCRIPT_H
#define LINESPACE_APP_VIEW_SCRIPT_H

#include <string>
#include <vector>

namespace ls {

struct ScriptStep {
  enum Kind { orbit, fly, zoom, reset, set, window_size, screenshot, screenshot_window, save_camera, quit };
  Kind kind = quit;
  double a = 0, b = 0, c = 0;  // orbit: yaw, pitch (degrees); fly: forward, right, up; zoom: clicks;
                               // window: width, height (whole pixels)
  std::string name, value;     // set: NAME VALUE; screenshot, save-camera: the file in `value`
  int line = 0;                // in the script, for messages

  static ScriptStep move(Kind kind, double a, double b = 0, double c = 0) {
    ScriptStep s;
    s.kind = kind;
    s.a = a, s.b = b, s.c = c;
    return s;
  }
  static ScriptStep setting(const std::string& name, const std::string& value) {
    ScriptStep s;
    s.kind = set;
    s.name = name, s.value = value;
    return s;
  }
};

std::vector<ScriptStep> read_view_script(const std::string& path);

}  // namespace ls

#endif
