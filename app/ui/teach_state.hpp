#pragma once

// What the Teach tools remember between frames: which windows are open, the
// lesson switches and the probe. Plain data; the viewer's TeachTools fills in
// the readings, the panels of ui/teach_panels.hpp show and edit it.

#include "render/probe_reading.hpp"
#include "render/term_view.hpp"

#include "lightlab/transform.hpp"

#include <optional>
#include <string>

namespace lightlab {

enum class SplitMode {
  Off,
  Models,   ///< left Phong, right Blinn-Phong
  Shading,  ///< left per vertex, right per fragment
};

struct TeachState {
  bool explorerOpen = false;
  bool probeOpen = false;  ///< also: clicks in the view place the probe
  bool normalsOpen = false;
  bool compareOpen = false;
  bool codeOpen = false;  ///< Show code: the shaders File ▸ Export as WebGL page… writes for this scene

  // Shininess explorer.
  bool explorerExamples = true;  ///< overlay the lecture's example α
  bool explorerZoom = false;     ///< x axis to 4·φ½ instead of 90°

  // Vector probe.
  std::optional<SurfaceAnchor> probe;
  std::optional<ProbeReading> probeReading;  ///< the probe, read this frame
  std::optional<ProbeReading> hoverReading;  ///< the point under the mouse, this frame
  bool hoverReadout = true;
  int probeLight = 0;  ///< whose l, r, h are drawn
  /// The lobe plot's point: the probe, else the centre of the selected object.
  std::optional<ProbeReading> lobeReading;

  // Normal-matrix lesson.
  NormalTransformMode normalMode = NormalTransformMode::InverseTranspose;
  bool vertexNormals = false;
  bool faceNormals = false;

  // Comparisons.
  SplitMode split = SplitMode::Off;
  float divider = 0.5f;      ///< fraction of the view's width
  bool splitMatched = true;  ///< the Blinn-Phong side uses e'(α)
  bool difference = false;   ///< heat map of |Phong − Blinn-Phong|
  float differenceGain = 4.0f;
  bool measureRequested = false;
  /// The probe's button: place it on the surface point nearest the view's centre (the keyboard's way:
  /// Ctrl+arrows turn the camera to bring another point there).
  bool probeAtCentreRequested = false;
  int differenceMax = -1;  ///< last measured, 8-bit steps; -1 none yet
  bool differenceStale = true;
  TermView terms = TermView::All;
  int termLight = 0;
  int sphereSegments = 64;  ///< tessellation of the built-in sphere and torus (rings = segments / 2)

  /// α labels over objects: shown when the scene has several objects, unless turned off.
  bool labels = true;
};

}  // namespace lightlab
