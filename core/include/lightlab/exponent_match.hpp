#pragma once

namespace lightlab {

/// Matching Phong's highlight size with Blinn-Phong.
///
/// In the coplanar case the slides draw, the angle ψ between n and h is half
/// the angle φ between r and v. Phong's (cos φ)^e falls to one half at
/// φ0 = arccos(2^(−1/e)). Blinn-Phong's (cos ψ)^e' reaches one half at the same
/// φ0 (ψ = φ0/2) when e' = ln(1/2) / ln(cos(φ0/2)). For large e this tends to
/// 4e (e' ≈ 4e + ln 2 is within 0.15 for every e ≥ 1): e = 1 → 4.819,
/// 8 → 32.708, 32 → 128.697.

/// φ0 in radians: where (cos φ)^e = 1/2. Requires e > 0.
double phongHalfIntensityAngle(double phongExponent);

/// e' such that Blinn-Phong's lobe has Phong's half-intensity angle.
/// Returns 0 for e ≤ 0 (a flat lobe matches a flat lobe).
double matchedBlinnPhongExponent(double phongExponent);

}  // namespace lightlab
