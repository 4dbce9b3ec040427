#pragma once

// The lighting programs by variant (render/lighting_variant.hpp): each built
// from the lit shader files on first use, or ahead of need one at a time,
// and kept until the shader text changes. Needs the GL context current that
// the programs are used in.

#include "gl/program.hpp"
#include "render/lighting_variant.hpp"
#include "render/shader_source.hpp"

#include <cstddef>
#include <deque>
#include <map>
#include <optional>
#include <string>

namespace lightlab {

class ProgramCache {
 public:
  ProgramCache(ShaderFileSource shaders, std::string vertexFile, std::string fragmentFile);

  /// The program of `v`, built now if it is not in the cache. When it does
  /// not build, the last good program of `v` from before the latest clear()
  /// (if any) and `error` saying why; nullptr and `error` when there is none.
  /// A variant that failed is not tried again until the next clear().
  const gl::Program* get(const LightingVariant& v, std::string* error);

  /// Builds `v` now into a program the cache does not keep: the check that
  /// new shader text compiles before the cache is cleared for it.
  gl::Program buildUncached(const LightingVariant& v, std::string* error) const;

  /// Empties the cache (the shader text changed): every variant is built
  /// again from the files on its next use. The programs it held stay as the
  /// last good ones that get() falls back to. `keep` (built from the new
  /// text, e.g. by buildUncached) goes straight in as `v`'s program.
  void clear(const LightingVariant& v, gl::Program keep);

  /// Asks for the variants likely to be needed after `v`
  /// (likelyNextVariants) to be built ahead of need, by buildOneAhead().
  void planAhead(const LightingVariant& v);
  /// Builds the first planned variant not yet in the cache; false when
  /// nothing was left to build.
  bool buildOneAhead();
  bool hasPlannedWork() const;

  std::size_t size() const { return m_programs.size(); }
  /// How many programs this cache has compiled and linked, successes and failures.
  std::size_t buildCount() const { return m_builds; }
  bool contains(const LightingVariant& v) const { return m_programs.contains(v); }

  const ShaderFileSource& shaders() const { return m_shaders; }
  const std::string& vertexFile() const { return m_vertexFile; }
  const std::string& fragmentFile() const { return m_fragmentFile; }

 private:
  ShaderFileSource m_shaders;
  std::string m_vertexFile;
  std::string m_fragmentFile;
  std::map<LightingVariant, gl::Program> m_programs;
  std::map<LightingVariant, gl::Program> m_lastGood;  // from before the latest clear()
  std::map<LightingVariant, std::string> m_failures;  // since the latest clear()
  std::deque<LightingVariant> m_planned;
  std::optional<LightingVariant> m_plannedFor;
  mutable std::size_t m_builds = 0;
};

}  // namespace lightlab
