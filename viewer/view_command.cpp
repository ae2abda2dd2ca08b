// view_command.cpp: `linespace view SCENE ...`: the scene in a window, traced
// again whenever the camera or a setting changes.
//
// The loop: collect the input (the script's next step, or the mouse, keys and
// panel), apply it to the session (camera moves from app/session/camera_moves.h,
// settings through ViewSession::set), trace if anything changed, show the
// frame and the panel, and take what was asked of the drawn frame
// (screenshots read back from the window, the camera as a camera file).
// Everything the user can get wrong (a bad script, no display, a bad
// setting in the script) is an ls::Error: the window closes (ViewerWindow's
// destructor) and main prints one line.
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "app/options/backend_options.h"
#include "app/session/camera_moves.h"
#include "app/session/preview.h"
#include "app/commands/commands.h"
#include "app/options/scene_options.h"
#include "app/session/view_script.h"
#include "app/session/view_session.h"
#include "common/scene_input/camera_file.h"
#include "common/error.h"
#include "common/outputs/output_files.h"
#include "view_panel.h"
#include "viewer_window.h"

namespace ls {
namespace {

struct ViewArgs {
  std::string scene = "cornell";
  RenderOptions options;
  SceneOverrides overrides;
  std::string script;
  std::string preview = "auto";  // --preview: the factor while the camera moves
};

// What a moving frame may take with `--preview auto`: 50 ms, 20 frames a second.
constexpr double kMovingFrameMs = 50.0;

// Does this step move the camera (so that the frame it makes may be a preview)?
bool moves_camera(const ScriptStep& step) {
  return step.kind == ScriptStep::orbit || step.kind == ScriptStep::fly || step.kind == ScriptStep::zoom;
}

constexpr double kDegree = M_PI / 180.0;
constexpr double kDragRadiansPerPixel = 0.3 * kDegree;  // mouse orbit
constexpr double kZoomPerClick = 0.9;                    // eye distance per wheel click

// Before a build the panel says so (the build blocks the window; a long
// reference build also prints its progress on the terminal).
void show_building(const ViewSession& session, ViewerWindow& window, const RenderOptions& o) {
  window.begin_panel();
  draw_view_panel(session, window, "building " + describe_build(o) + " ...");
  window.draw();
  window.present();
}

// One step of input, from the script or the user, in the script's terms.
void apply_step(const ScriptStep& step, ViewSession& session, ViewerWindow& window) {
  switch (step.kind) {
    case ScriptStep::orbit:
      session.set_camera(orbit_camera(session.camera(), step.a * kDegree, step.b * kDegree));
      break;
    case ScriptStep::fly:
      session.set_camera(fly_camera(session.camera(), step.a * session.fly_step(), step.b * session.fly_step(),
                                    step.c * session.fly_step()));
      break;
    case ScriptStep::zoom:
      session.set_camera(zoom_camera(session.camera(), std::pow(kZoomPerClick, step.a)));
      break;
    case ScriptStep::reset:
      session.reset_camera();
      break;
    case ScriptStep::window_size:
      window.resize(static_cast<int>(step.a), static_cast<int>(step.b));
      break;
    case ScriptStep::set: {
      const ViewSettings next = with_setting(session.settings(), step.name, step.value);
      if (session.needs_build(next)) show_building(session, window, next.options);
      session.apply(next);
      break;
    }
    default:
      break;  // screenshot, save-camera and quit act on the drawn frame
  }
}

// The steps the mouse and keys asked for.
std::vector<ScriptStep> steps_of(const WindowInput& in) {
  std::vector<ScriptStep> steps;
  if (in.drag_x != 0 || in.drag_y != 0)
    steps.push_back(ScriptStep::move(ScriptStep::orbit, -in.drag_x * kDragRadiansPerPixel / kDegree,
                                     -in.drag_y * kDragRadiansPerPixel / kDegree));
  if (in.scroll != 0) steps.push_back(ScriptStep::move(ScriptStep::zoom, in.scroll));
  if (in.fly_forward != 0 || in.fly_right != 0 || in.fly_up != 0)
    steps.push_back(ScriptStep::move(ScriptStep::fly, in.fly_forward, in.fly_right, in.fly_up));
  if (in.reset) steps.push_back(ScriptStep::move(ScriptStep::reset, 0));
  return steps;
}

// Every setting the script makes, in order, must give settings a backend
// builds: checked before anything is loaded or opened.
void check_script_settings(const std::vector<ScriptStep>& script, const std::string& path, const RenderOptions& options) {
  ViewSettings settings;
  settings.options = options;
  for (const ScriptStep& step : script) {
    if (step.kind != ScriptStep::set) continue;
    try {
      settings = with_setting(settings, step.name, step.value);
      check_render_options(settings.options);
    } catch (const Error& e) {
      throw Error(fmt::format("script {}, line {}: {}", path, step.line, e.what()));
    }
  }
}

void run_view(const ViewArgs& args) {
  // The script and the command line are checked whole before anything
  // opens; then the display, the scene, the window, and the structure.
  const std::vector<ScriptStep> script = args.script.empty() ? std::vector<ScriptStep>{} : read_view_script(args.script);
  const bool scripted = !args.script.empty();
  check_render_options(args.options);
  const int preview = parse_preview_factor(args.preview, true);  // 0: auto
  check_script_settings(script, args.script, args.options);
  require_display();
  ViewSession session(args.scene, args.overrides, args.options);
  ViewerWindow window(session.width(), session.height(), "linespace view: " + session.scene().name);
  show_building(session, window, args.options);  // the first update() builds

  size_t next = 0;         // the script's next step
  int saved = 0;           // files saved from the keys and buttons
  std::string status;      // shown at the bottom of the panel
  double full_frame_ms = 0;  // the last full frame's trace time, for --preview auto
  while (!window.should_close()) {
    // 1. Input: the script's next step, or what the user did.
    const WindowInput input = window.poll(scripted ? 0.0 : 0.05);
    const Camera shown = session.camera();  // the camera of the frame on screen
    int line = 0;                           // the script line being run
    // A script's error ends the run, naming its line; the user's is shown in
    // the panel and what caused it is undone.
    auto fail_or_show = [&](const Error& e) {
      if (scripted) throw Error(fmt::format("script {}, line {}: {}", args.script, line, e.what()));
      status = e.what();
    };
    std::vector<ScriptStep> steps;
    bool screenshot = false, screenshot_window = false, save_camera = false, quit = false;
    std::string screenshot_file, camera_file;
    if (scripted) {
      if (next == script.size()) break;
      const ScriptStep& step = script[next++];
      line = step.line;
      steps.push_back(step);
      screenshot = step.kind == ScriptStep::screenshot;
      screenshot_window = step.kind == ScriptStep::screenshot_window;
      save_camera = step.kind == ScriptStep::save_camera;
      quit = step.kind == ScriptStep::quit;
      screenshot_file = camera_file = step.value;
    } else {
      steps = steps_of(input);
      if (input.toggle_overlay) steps.push_back(ScriptStep::setting("overlay", session.settings().overlay ? "off" : "on"));
      screenshot = input.screenshot;
      save_camera = input.save_camera;
    }
    if (quit) break;
    for (const ScriptStep& step : steps) {
      try {
        apply_step(step, session, window);  // a refused setting leaves the old settings
      } catch (const Error& e) {
        fail_or_show(e);
      }
    }

    // 2. Trace what changed (a camera too far for float rays goes back to the
    // last one), show the frame and the panel. While the camera moves the
    // frame is a preview at 1/F of the size; once it rests, the full frame.
    bool moving = false;
    for (const ScriptStep& step : steps) moving = moving || moves_camera(step);
    const int factor = !moving ? 1 : preview > 0 ? preview : automatic_preview_factor(full_frame_ms, kMovingFrameMs);
    try {
      session.update(factor);
    } catch (const Error& e) {
      fail_or_show(e);
      session.set_camera(shown);
      session.update();
    }
    if (session.shown_preview() == 1) full_frame_ms = session.frame().render_ms;
    window.set_frame(session.displayed_rgb());  // the overlay may change without a trace
    window.begin_panel();
    const PanelRequests panel = draw_view_panel(session, window, status);
    window.draw();

    // 3. What was asked of the drawn frame: a screenshot read back from the
    // window, the camera as a camera file.
    if (!scripted) {
      screenshot = screenshot || panel.screenshot;
      save_camera = save_camera || panel.save_camera;
      if (screenshot || save_camera) ++saved;
      screenshot_file = fmt::format("view_{:04d}.png", saved);
      camera_file = fmt::format("camera_{:04d}.json", saved);
    }
    try {
      if (screenshot) {
        write_image(screenshot_file, session.width(), session.height(), window.read_frame());
        status = "saved " + screenshot_file;
        std::fprintf(stderr, "view: screenshot %s\n", screenshot_file.c_str());
      }
      if (screenshot_window) {
        int width, height;
        const std::vector<uint8_t> rgb = window.read_window(width, height);
        write_image(screenshot_file, width, height, rgb);
        std::fprintf(stderr, "view: window %s\n", screenshot_file.c_str());
      }
      if (save_camera) {
        write_text(camera_file, camera_file_text(session.camera()));
        status = "saved " + camera_file;
        std::fprintf(stderr, "view: camera %s\n", camera_file.c_str());
      }
    } catch (const Error& e) {
      fail_or_show(e);
    }
    window.present();

    // 4. The panel's requests, applied for the next frame.
    if (!scripted) {
      try {
        if (panel.setting) apply_step(ScriptStep::setting(panel.setting->first, panel.setting->second), session, window);
        if (panel.reset) session.reset_camera();
      } catch (const Error& e) {
        fail_or_show(e);
      }
    }
  }
}

}  // namespace

void add_view_command(CLI::App& app) {
  auto args = std::make_shared<ViewArgs>();
  CLI::App* cmd = app.add_subcommand("view", "Show SCENE in a window: move the camera, switch methods, read the frame rate");
  cmd->add_option("scene", args->scene, "Built-in name (cornell), scene .json or mesh file")->capture_default_str();
  add_backend_options(cmd, args->options);
  add_scene_options(cmd, args->overrides);
  cmd->add_option("--script", args->script, "Scripted input instead of the mouse and keys (format: docs/realtime.md)");
  cmd->add_option("--preview", args->preview,
                  "While the camera moves, trace 1/F of the width and height: auto (F for a 50 ms frame, at most 8) "
                  "or F from 1 (never) to 8")
      ->capture_default_str();
  cmd->callback([args] { run_view(*args); });
}

}  // namespace ls
