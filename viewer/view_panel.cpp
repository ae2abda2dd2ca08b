// view_panel.cpp: see view_panel.h.
#include "view_panel.h"

#include <vector>

#include <imgui.h>

#include "app/options/backend_options.h"
#include "app/options/trace_option.h"

namespace ls {
namespace {

// A section's title (Dear ImGui 1.86 has no SeparatorText).
void heading(const char* title) {
  ImGui::Separator();
  ImGui::TextUnformatted(title);
}

// A combo box over `choices`; a new choice becomes the request `set name choice`.
void choose(const char* label, const char* name, const std::string& current, const std::vector<const char*>& choices,
            PanelRequests& requests) {
  if (!ImGui::BeginCombo(label, current.c_str())) return;
  for (const char* choice : choices) {
    const bool selected = current == choice;
    if (ImGui::Selectable(choice, selected) && !selected) requests.setting = {{name, choice}};
  }
  ImGui::EndCombo();
}

void toggle(const char* label, const char* name, bool current, PanelRequests& requests) {
  bool value = current;
  if (ImGui::Checkbox(label, &value)) requests.setting = {{name, value ? "on" : "off"}};
}

void count(const char* label, const char* name, int current, PanelRequests& requests) {
  int value = current;
  if (ImGui::InputInt(label, &value) && value >= 1 && value != current)
    requests.setting = {{name, std::to_string(value)}};
}

}  // namespace

PanelRequests draw_view_panel(const ViewSession& session, const ViewerWindow& window, const std::string& status) {
  PanelRequests requests;
  const ViewSettings& s = session.settings();
  const RenderOptions& o = s.options;
  ImGui::SetNextWindowPos(ImVec2(window.panel_x(), 0));
  ImGui::SetNextWindowSize(ImVec2(window.panel_width(), window.panel_height()));
  ImGui::Begin("linespace", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
  ImGui::Text("%s, %d x %d", session.scene().name.c_str(), session.width(), session.height());

  // The method.
  heading("Method");
  choose("backend", "backend", backend_name(o.backend), {"reference", "opencl", "embree"}, requests);
  choose("structure", "structure", structure_name(o.structure), {"linespace", "grid"}, requests);
  choose("sort", "sort", sort_method_name(o.sort), {"none", "intersection", "projection", "mean-projection", "depth-bound"},
         requests);
  choose("trace", "trace", trace_method_name(o.trace.method),
         {"closest", "first-candidate", "first-nk", "first-hit", "exact-early-out"}, requests);
  count("k", "k", o.trace.k, requests);
  count("min-candidates", "min-candidates", o.trace.min_candidates, requests);
  toggle("plane", "plane", o.trace.plane != 0, requests);
  toggle("shadows", "shadows", s.shadows, requests);

  // The last frame.
  heading("Frame");
  const Frame& f = session.frame();
  const double tests_per_ray = f.counters.rays ? static_cast<double>(f.counters.triangle_tests) / f.counters.rays : 0;
  ImGui::Text("frame   %.2f ms (%.1f fps)", f.render_ms, f.render_ms > 0 ? 1000.0 / f.render_ms : 0.0);
  if (session.shown_preview() > 1)
    ImGui::Text("preview %d x %d (1/%d while moving)", f.width, f.height, session.shown_preview());
  ImGui::Text("rays/s  %.3g", f.render_ms > 0 ? f.counters.rays / (f.render_ms / 1000.0) : 0.0);
  ImGui::Text("tests/ray %.2f", tests_per_ray);
  ImGui::Text("build   %.1f ms", session.build_ms());

  // The error of an approximate method against Embree at this camera.
  heading("Error against Embree");
  if (session.approximate() && session.error()) {
    const FrameError& e = *session.error();
    ImGui::Text("wrong ids %llu (%.2f%%)", static_cast<unsigned long long>(e.wrong_id), e.pct(e.wrong_id));
    ImGui::Text("holes     %llu (%.2f%%)", static_cast<unsigned long long>(e.holes), e.pct(e.holes));
    toggle("difference overlay (O)", "overlay", s.overlay, requests);
    ImGui::TextWrapped("red: wrong id, blue: hole, yellow: false hit, magenta: wrong shadow");
  } else {
    ImGui::TextWrapped("exact method: no error to show");
  }

  // Actions.
  heading("Save");
  requests.screenshot = ImGui::Button("Screenshot (P)");
  ImGui::SameLine();
  requests.save_camera = ImGui::Button("Save camera (C)");
  ImGui::SameLine();
  requests.reset = ImGui::Button("Reset (R)");
  ImGui::TextWrapped("drag: orbit, wheel: zoom, WASD/QE: fly");
  if (!status.empty()) ImGui::TextWrapped("%s", status.c_str());
  ImGui::End();
  return requests;
}

}  // namespace ls
