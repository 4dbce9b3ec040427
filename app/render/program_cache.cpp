#include "render/program_cache.hpp"

#include "render/shader_program.hpp"

namespace lightlab {

ProgramCache::ProgramCache(ShaderFileSource shaders, std::string vertexFile, std::string fragmentFile)
    : m_shaders(std::move(shaders)), m_vertexFile(std::move(vertexFile)), m_fragmentFile(std::move(fragmentFile)) {}

gl::Program ProgramCache::buildUncached(const LightingVariant& v, std::string* error) const {
  ++m_builds;
  std::string problem;
  gl::Program p = buildProgram(m_shaders, {m_vertexFile, m_fragmentFile, lightingDefines(v)}, &problem);
  if (!p.valid()) {
    *error = "the lighting program (" + describe(v) + ") did not build:\n" + problem;
  }
  return p;
}

const gl::Program* ProgramCache::get(const LightingVariant& v, std::string* error) {
  if (const auto it = m_programs.find(v); it != m_programs.end()) {
    return &it->second;
  }
  auto failed = m_failures.find(v);
  if (failed == m_failures.end()) {
    std::string problem;
    gl::Program p = buildUncached(v, &problem);
    if (p.valid()) {
      return &m_programs.emplace(v, std::move(p)).first->second;
    }
    failed = m_failures.emplace(v, std::move(problem)).first;
  }
  *error = failed->second;
  const auto good = m_lastGood.find(v);
  return good != m_lastGood.end() ? &good->second : nullptr;
}

void ProgramCache::clear(const LightingVariant& v, gl::Program keep) {
  // The newest good program of each variant stays as its fallback.
  for (auto& [variant, program] : m_programs) {
    m_lastGood.insert_or_assign(variant, std::move(program));
  }
  m_programs.clear();
  m_failures.clear();
  m_plannedFor.reset();
  if (keep.valid()) {
    m_programs.emplace(v, std::move(keep));
  }
  planAhead(v);
}

void ProgramCache::planAhead(const LightingVariant& v) {
  if (v == m_plannedFor) {
    return;  // planned already (and perhaps built): nothing to allocate on every draw
  }
  m_plannedFor = v;
  m_planned.clear();
  m_planned.push_back(v);
  for (const LightingVariant& n : likelyNextVariants(v)) {
    m_planned.push_back(n);
  }
}

bool ProgramCache::buildOneAhead() {
  while (!m_planned.empty()) {
    const LightingVariant v = m_planned.front();
    m_planned.pop_front();
    if (!m_programs.contains(v) && !m_failures.contains(v)) {
      std::string ignored;  // get() reports it when the variant is drawn
      (void)get(v, &ignored);
      return true;
    }
  }
  return false;
}

bool ProgramCache::hasPlannedWork() const {
  for (const LightingVariant& v : m_planned) {
    if (!m_programs.contains(v) && !m_failures.contains(v)) {
      return true;
    }
  }
  return false;
}

}  // namespace lightlab
