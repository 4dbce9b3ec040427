#include "lightlab/transform.hpp"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <cmath>

namespace lightlab {

namespace {
struct OpMatrix {
  glm::mat4 operator()(const Translate& t) const { return glm::translate(glm::mat4(1.0f), t.offset); }
  glm::mat4 operator()(const Rotate& r) const {
    // A zero axis (rejected in files) would make glm::rotate produce NaN.
    if (glm::dot(r.axis, r.axis) <= 0.0f) {
      return glm::mat4(1.0f);
    }
    return glm::rotate(glm::mat4(1.0f), glm::radians(r.angleDeg), glm::normalize(r.axis));
  }
  glm::mat4 operator()(const Scale& s) const { return glm::scale(glm::mat4(1.0f), s.factors); }
};

// |det| of a 3x3 below this fraction of the product of its column lengths
// counts as singular: it is the sine-like measure of how flat the basis is,
// independent of the model's units.
constexpr double kSingularTolerance = 1e-9;

bool isSingular(const glm::mat3& m) {
  const double scale = static_cast<double>(glm::length(m[0])) * glm::length(m[1]) * glm::length(m[2]);
  const double det = glm::determinant(m);
  return !(scale > 0.0) || !std::isfinite(det) || std::abs(det) <= kSingularTolerance * scale;
}
}  // namespace

glm::mat4 matrixOf(const TransformOp& op) {
  return std::visit(OpMatrix{}, op);
}

glm::mat4 composeModelMatrix(const TransformStack& stack) {
  glm::mat4 m(1.0f);
  for (const TransformOp& op : stack) {
    m = m * matrixOf(op);  // post-multiply, as Matrix4.translate/rotate/scale do
  }
  return m;
}

std::optional<NormalMatrix> normalMatrixOf(const glm::mat4& model) {
  const glm::mat3 upper(model);
  if (isSingular(upper)) {
    return std::nullopt;
  }
  return NormalMatrix{glm::transpose(glm::inverse(upper))};
}

std::optional<NormalTransform> normalTransformFor(NormalTransformMode mode, const glm::mat4& model) {
  switch (mode) {
    case NormalTransformMode::InverseTranspose:
      if (const auto n = normalMatrixOf(model)) {
        return NormalTransform{n->m, glm::vec3(0.0f)};
      }
      return std::nullopt;
    case NormalTransformMode::ModelMatrix: return NormalTransform{glm::mat3(model), glm::vec3(0.0f)};
    case NormalTransformMode::ModelMatrixW1: return NormalTransform{glm::mat3(model), glm::vec3(model[3])};
  }
  return std::nullopt;
}

std::optional<glm::mat4> inverseOf(const glm::mat4& model) {
  if (isSingular(glm::mat3(model))) {
    return std::nullopt;
  }
  return glm::inverse(model);
}

}  // namespace lightlab
