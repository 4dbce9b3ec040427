#include "viewer/view_navigation.hpp"

#include "viewer/camera_control.hpp"
#include "viewer/light_picking.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>

namespace lightlab {

namespace {

// A marker is easy to grab even when it is drawn a few pixels wide.
constexpr float kMinPickRadiusPx = 10.0f;

}  // namespace

bool ViewNavigation::orbitStartedThisFrame() const {
  return m_drag == Drag::Orbit && ImGui::IsMouseClicked(ImGuiMouseButton_Left);
}

bool ViewNavigation::handleMouse(Scene& scene, UiState& ui, const ViewRect& view, bool lightMarkersShown,
                                 bool panelsWantMouse, const std::function<Camera()>& drawnCamera) {
  const ImGuiIO& io = ImGui::GetIO();
  const glm::vec2 mouse(io.MousePos.x - view.x, io.MousePos.y - view.y);
  const bool inView = mouse.x >= 0 && mouse.y >= 0 && mouse.x < view.width && mouse.y < view.height;
  const Viewport vp{std::max(1, static_cast<int>(std::lround(view.width))),
                    std::max(1, static_cast<int>(std::lround(view.height)))};
  bool changed = false;
  if (m_drag == Drag::None && inView && !panelsWantMouse) {
    if (scene.camera.frame) {
      // Interaction starts from the camera as drawn.
      scene.camera = drawnCamera();
      scene.camera.frame = false;
    }
    std::optional<int> hovered;
    if (lightMarkersShown) {
      hovered = pickLightMarker(scene.lights, scene.camera, vp, mouse, kMinPickRadiusPx);
    }
    if (hovered) {
      ImGui::SetMouseCursor(ImGuiMouseCursor_Hand);
    }
    if (ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
      if (io.KeyShift) {
        m_drag = Drag::Pan;
      } else if (hovered) {
        m_drag = Drag::Light;
        m_light = *hovered;
        m_depth = lightMarkerDepth(scene.lights[static_cast<std::size_t>(m_light)], scene.camera, vp);
        ui.activeLight = m_light;
      } else {
        m_drag = Drag::Orbit;
      }
    } else if (ImGui::IsMouseClicked(ImGuiMouseButton_Middle)) {
      m_drag = Drag::Pan;
    }
    if (io.MouseWheel != 0.0f) {
      scene.camera = camera_control::zoom(scene.camera, io.MouseWheel);
      changed = true;
    }
  }
  const glm::vec2 delta(io.MouseDelta.x, io.MouseDelta.y);
  const bool moved = delta != glm::vec2(0.0f) && io.MousePos.x > -1e30f && io.MousePosPrev.x > -1e30f;
  switch (m_drag) {
    case Drag::Orbit:
      if (moved) {
        scene.camera = camera_control::orbit(scene.camera, delta, vp);
        changed = true;
      }
      if (!ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
        m_drag = Drag::None;
      }
      break;
    case Drag::Pan:
      if (moved) {
        scene.camera = camera_control::pan(scene.camera, delta, vp);
        changed = true;
      }
      if (!ImGui::IsMouseDown(ImGuiMouseButton_Left) && !ImGui::IsMouseDown(ImGuiMouseButton_Middle)) {
        m_drag = Drag::None;
      }
      break;
    case Drag::Light:
      ImGui::SetMouseCursor(ImGuiMouseCursor_Hand);
      if (moved && m_light >= 0 && m_light < static_cast<int>(scene.lights.size())) {
        Light& l = scene.lights[static_cast<std::size_t>(m_light)];
        l = dragLightMarker(l, scene.camera, vp, mouse, m_depth);
        changed = true;
      }
      if (!ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
        m_drag = Drag::None;
        ui.activeLight.reset();
      }
      break;
    case Drag::None: break;
  }
  return changed;
}

}  // namespace lightlab
