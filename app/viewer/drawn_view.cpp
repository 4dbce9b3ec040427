#include "viewer/drawn_view.hpp"

namespace lightlab {

bool DrawnView::sameAs(const ViewInputs& now) const {
  // The cheap fields first: a drag changes the scene or the camera every
  // frame, and is told apart before the scenes are compared.
  return m_valid && now.viewport.width == m_viewport.width && now.viewport.height == m_viewport.height &&
         now.renderer == m_renderer && now.rendererRevision == m_rendererRevision && now.detail == m_detail &&
         now.meshRevision == m_meshRevision && now.camera == m_camera && now.options == m_options &&
         now.base == m_base && now.scene == m_scene;
}

void DrawnView::remember(const ViewInputs& now) {
  m_valid = true;
  m_scene = now.scene;
  m_base = now.base;
  m_camera = now.camera;
  m_options = now.options;
  m_viewport = now.viewport;
  m_renderer = now.renderer;
  m_rendererRevision = now.rendererRevision;
  m_detail = now.detail;
  m_meshRevision = now.meshRevision;
}

}  // namespace lightlab
