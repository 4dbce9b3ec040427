#pragma once

namespace lightlab {

/// Term isolation: which part of the equation the image shows. Each view is
/// its own specialised program (render/lighting_variant.hpp: the shader's
/// LIGHTLAB_TERMS), so the default programs carry no term code. The values
/// are named in the shaders LIGHTLAB_TERM_* (render/shader_constants.hpp).
enum class TermView {
  All = 0,          ///< the whole equation (the contract's image)
  Ambient = 1,      ///< Σ ka·La only
  Diffuse = 2,      ///< Σ att·kd·Ld·max(n·l,0) only
  Specular = 3,     ///< Σ att·ks·Ls·s^α only
  Attenuation = 4,  ///< att of one light as a heat map (0 black … 1 white)
};

}  // namespace lightlab
