#pragma once

// Comparisons with readable failure messages for the core tests: vectors and
// matrices are printed whole, and expected matrices are written row by row as
// on the slides (glm stores them column by column).

#include <gtest/gtest.h>

#include <glm/gtx/string_cast.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <array>
#include <cmath>
#include <sstream>

namespace lightlab::test {

/// A 4×4 matrix from its rows, as a reader writes it down.
inline glm::mat4 rows4(const std::array<float, 16>& r) {
  glm::mat4 m(0.0f);
  for (int row = 0; row < 4; ++row) {
    for (int col = 0; col < 4; ++col) {
      m[col][row] = r[static_cast<std::size_t>(row) * 4 + static_cast<std::size_t>(col)];
    }
  }
  return m;
}

/// A 3×3 matrix from its rows.
inline glm::mat3 rows3(const std::array<float, 9>& r) {
  glm::mat3 m(0.0f);
  for (int row = 0; row < 3; ++row) {
    for (int col = 0; col < 3; ++col) {
      m[col][row] = r[static_cast<std::size_t>(row) * 3 + static_cast<std::size_t>(col)];
    }
  }
  return m;
}

template <int C, int R>
std::string printRows(const glm::mat<C, R, float, glm::defaultp>& m) {
  std::ostringstream out;
  for (int row = 0; row < R; ++row) {
    out << "\n  [";
    for (int col = 0; col < C; ++col) {
      out << (col ? ", " : "") << m[col][row];
    }
    out << "]";
  }
  return out.str();
}

/// Element by element within `tol`; the failure names the first element off.
template <int C, int R>
::testing::AssertionResult matNear(const glm::mat<C, R, float, glm::defaultp>& actual,
                                   const glm::mat<C, R, float, glm::defaultp>& expected, float tol) {
  for (int col = 0; col < C; ++col) {
    for (int row = 0; row < R; ++row) {
      const float a = actual[col][row], e = expected[col][row];
      if (!(std::abs(a - e) <= tol)) {
        return ::testing::AssertionFailure()
               << "element (row " << row << ", column " << col << ") is " << a << ", expected " << e << " (tolerance "
               << tol << ")\nactual:" << printRows(actual) << "\nexpected:" << printRows(expected);
      }
    }
  }
  return ::testing::AssertionSuccess();
}

inline ::testing::AssertionResult vecNear(const glm::vec3& actual, const glm::vec3& expected, float tol) {
  for (int i = 0; i < 3; ++i) {
    if (!(std::abs(actual[i] - expected[i]) <= tol)) {
      return ::testing::AssertionFailure()
             << glm::to_string(actual) << " differs from expected " << glm::to_string(expected) << " in component " << i
             << " (tolerance " << tol << ")";
    }
  }
  return ::testing::AssertionSuccess();
}

inline bool isFinite(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

}  // namespace lightlab::test
