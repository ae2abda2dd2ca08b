// view_panel.h: the settings and statistics panel of `linespace view` (Dear ImGui).
//
// Widgets for the backend, structure, sort, trace method, k, min-candidates,
// plane, shadows and the difference overlay; the frame time, rays per
// second and triangle tests per ray of the last frame; for an approximate
// method its live error against Embree (wrong ids, holes); buttons for a
// screenshot, saving the camera and resetting it. The panel only reports
// what the user asked for; view_command.cpp applies it like a script step.
#ifndef LINESPACE_VIEWER_VIEW_PANEL_H
#define LINESPACE_VIEWER_VIEW_PANEL_H

#include <optional>
#include <string>
#include <utility>

#include "app/session/view_session.h"
#include "viewer_window.h"

namespace ls {

struct PanelRequests {
  std::optional<std::pair<std::string, std::string>> setting;  // set NAME VALUE
  bool screenshot = false, save_camera = false, reset = false;
};

// Draw the panel right of the frame; `status` is the last message (a saved
// file, a setting refused) shown at its bottom.
PanelRequests draw_view_panel(const ViewSession& session, const ViewerWindow& window, const std::string& status);

}  // namespace ls

#endif
