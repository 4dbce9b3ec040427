#pragma once

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <optional>
#include <variant>
#include <vector>

namespace lightlab {

struct Translate {
  glm::vec3 offset{0.0f};
  friend bool operator==(const Translate&, const Translate&) = default;
};

/// Rotation by `angleDeg` degrees about `axis` (any non-zero length;
/// counter-clockwise looking down the axis, right-handed, as setRotate).
struct Rotate {
  float angleDeg = 0.0f;
  glm::vec3 axis{0.0f, 1.0f, 0.0f};
  friend bool operator==(const Rotate&, const Rotate&) = default;
};

/// Scale per axis; may be non-uniform. A zero component makes M singular.
struct Scale {
  glm::vec3 factors{1.0f};
  friend bool operator==(const Scale&, const Scale&) = default;
};

using TransformOp = std::variant<Translate, Rotate, Scale>;

/// An ordered list of operations, composed like the slides' Matrix4: start
/// from the identity and post-multiply each in turn. [translate t, rotate r]
/// is setTranslate(t); rotate(r), i.e. M = T·R: the last op listed acts on the
/// vertices first.
using TransformStack = std::vector<TransformOp>;

glm::mat4 matrixOf(const TransformOp& op);
glm::mat4 composeModelMatrix(const TransformStack& stack);

/// The matrix that carries object-space normals to world space: the inverse
/// transpose of the upper-left 3×3 of M. A distinct type so a model matrix is
/// never applied to a normal by accident.
///
/// Why the inverse transpose: a tangent t transforms as M·t; for the normal to
/// stay perpendicular, (N·n)·(M·t) = nᵀ(NᵀM)t must vanish for every t with
/// nᵀt = 0, which holds when NᵀM = I, i.e. N = (M⁻¹)ᵀ.
///
/// Mirroring (det M < 0): we keep the inverse transpose itself, not the
/// cofactor matrix (= det·(M⁻¹)ᵀ). The inverse transpose maps an outward
/// normal to the outward normal of the mirrored surface, so shading stays
/// right; the cofactor form would flip it inwards under a reflection.
struct NormalMatrix {
  glm::mat3 m{1.0f};
  glm::vec3 apply(const glm::vec3& objectNormal) const { return m * objectNormal; }
  friend bool operator==(const NormalMatrix&, const NormalMatrix&) = default;
};

/// The normal matrix of `model`, or nullopt when its 3×3 part is singular
/// (|det| below a relative tolerance): a zero scale has no normal matrix, and
/// we say so instead of silently returning the identity.
std::optional<NormalMatrix> normalMatrixOf(const glm::mat4& model);

/// How normals are carried to world space, for the normal-matrix lesson: the
/// right way, and the two wrong ways the slides (Figure 8.15) discuss.
enum class NormalTransformMode {
  InverseTranspose,  ///< N = (M⁻¹)ᵀ: correct under any invertible M
  ModelMatrix,       ///< the 3×3 of M itself: wrong under non-uniform scale
  ModelMatrixW1,     ///< M·(n, 1): also adds M's translation to the normal
};

/// n_world = linear · n_object + offset (offset is non-zero only for ModelMatrixW1).
struct NormalTransform {
  glm::mat3 linear{1.0f};
  glm::vec3 offset{0.0f};
};

/// The transform for `mode`; nullopt when M is singular and the mode needs
/// the inverse.
std::optional<NormalTransform> normalTransformFor(NormalTransformMode mode, const glm::mat4& model);

/// The inverse of `model`, or nullopt when it is singular.
std::optional<glm::mat4> inverseOf(const glm::mat4& model);

}  // namespace lightlab
