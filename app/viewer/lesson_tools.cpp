#include "viewer/lesson_tools.hpp"

namespace lightlab {

namespace {

SplitMode splitMode(LessonSplit s) {
  switch (s) {
    case LessonSplit::Models: return SplitMode::Models;
    case LessonSplit::Shading: return SplitMode::Shading;
    case LessonSplit::Off: break;
  }
  return SplitMode::Off;
}

LessonSplit lessonSplit(SplitMode s) {
  switch (s) {
    case SplitMode::Models: return LessonSplit::Models;
    case SplitMode::Shading: return LessonSplit::Shading;
    case SplitMode::Off: break;
  }
  return LessonSplit::Off;
}

TermView termView(LessonTerms t) {
  switch (t) {
    case LessonTerms::Ambient: return TermView::Ambient;
    case LessonTerms::Diffuse: return TermView::Diffuse;
    case LessonTerms::Specular: return TermView::Specular;
    case LessonTerms::Attenuation: return TermView::Attenuation;
    case LessonTerms::All: break;
  }
  return TermView::All;
}

LessonTerms lessonTerms(TermView t) {
  switch (t) {
    case TermView::Ambient: return LessonTerms::Ambient;
    case TermView::Diffuse: return LessonTerms::Diffuse;
    case TermView::Specular: return LessonTerms::Specular;
    case TermView::Attenuation: return LessonTerms::Attenuation;
    case TermView::All: break;
  }
  return LessonTerms::All;
}

}  // namespace

void applyLessonTools(const LessonTools& tools, TeachState& teach) {
  teach.explorerOpen = tools.explorer;
  teach.probeOpen = tools.probe;
  teach.normalsOpen = tools.normals;
  teach.compareOpen = tools.compare;
  teach.codeOpen = tools.code;
  teach.split = splitMode(tools.split);
  teach.splitMatched = tools.matched;
  teach.difference = tools.difference;
  teach.divider = tools.divider;
  teach.differenceMax = -1;
  teach.differenceStale = true;
  teach.probe.reset();
  teach.probeReading.reset();
  teach.hoverReading.reset();
  teach.lobeReading.reset();
  if (tools.probePoint) {
    // No mesh key: followSurface() takes the nearest point of the object's
    // mesh as it is now (builtin or glTF, any tessellation).
    SurfaceAnchor anchor;
    anchor.object = tools.probePoint->object;
    anchor.partPosition = tools.probePoint->point;
    teach.probe = anchor;
  }
  teach.probeLight = tools.probeLight;
  teach.normalMode = tools.normalMatrix;
  teach.vertexNormals = tools.vertexNormals;
  teach.faceNormals = tools.faceNormals;
  teach.terms = termView(tools.terms);
  teach.termLight = tools.termLight;
}

LessonTools lessonToolsOf(const TeachState& teach) {
  LessonTools t;
  t.explorer = teach.explorerOpen;
  t.probe = teach.probeOpen;
  t.normals = teach.normalsOpen;
  t.compare = teach.compareOpen;
  t.code = teach.codeOpen;
  t.split = lessonSplit(teach.split);
  t.matched = teach.splitMatched;
  t.difference = teach.difference;
  t.divider = teach.divider;
  if (teach.probe) {
    t.probePoint = LessonTools::ProbePoint{teach.probe->object, teach.probe->partPosition};
  }
  t.probeLight = teach.probeLight;
  t.normalMatrix = teach.normalMode;
  t.vertexNormals = teach.vertexNormals;
  t.faceNormals = teach.faceNormals;
  t.terms = lessonTerms(teach.terms);
  t.termLight = teach.termLight;
  return t;
}

}  // namespace lightlab
