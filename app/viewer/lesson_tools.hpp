#pragma once

#include "ui/teach_state.hpp"

#include "lightlab/lesson.hpp"

namespace lightlab {

/// The Teach tools as a lesson step sets them. Everything a step can say
/// is set, the rest of `teach` (the explorer's zoom, the tessellation, the
/// labels switch, readings) is left as it was. The probe is placed at the
/// surface point nearest to the step's (TeachTools finds it next frame).
void applyLessonTools(const LessonTools& tools, TeachState& teach);

/// The Teach tools now, as a step would say them (Add the current state as a step).
LessonTools lessonToolsOf(const TeachState& teach);

}  // namespace lightlab
