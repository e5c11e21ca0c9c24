#pragma once
// Reference frames of model.md "Frames": the cable frame (t, n, b) from the angles
// (theta, phi) [model.md M11] and the vehicle rotation [E] [model.md M12].
#include <cmath>

#include "core/fast_trig.hpp"
#include "core/vec3.hpp"

namespace cablenet {

/// Cable frame vectors in the cable's angle reference frame (model.md M11):
/// t = (c_th c_ph, s_th c_ph, s_ph), n = (-c_th s_ph, -s_th s_ph, c_ph), b = (s_th, -c_th, 0).
template <class S>
struct CableFrame {
  V3<S> t, n, b;
};

template <class S>
CableFrame<S> cable_frame(const S& theta, const S& phi) {
  S st, ct, sp, cp;
  sincos(theta, st, ct);  // core/fast_trig.hpp (double) or core/dual.hpp (Dual): one reduction each
  sincos(phi, sp, cp);
  return {{ct * cp, st * cp, sp}, {-(ct * sp), -(st * sp), cp}, {st, -ct, S(0.0)}};
}

/// Inclination |phi| beyond which a tangent counts as near its angle frame's pole, where the
/// azimuth theta is undefined and the box scheme's angle differences break down (docs/model.md
/// 5.1, "The angle frame").
inline constexpr double kNearPoleInclination = 80.0 * 3.14159265358979323846 / 180.0;

/// Local (t, n, b) components -> vector in the angle reference frame: [D] (a_t, a_n, a_b).
template <class S>
V3<S> from_local(const CableFrame<S>& f, const S& at, const S& an, const S& ab) {
  return at * f.t + an * f.n + ab * f.b;
}

/// Vehicle inertial-to-body rotation [E] (model.md M12) applied to an inertial vector.
template <class S>
V3<S> inertial_to_body(const S& phi, const S& theta, const S& psi, const V3<S>& a) {
  S sph, cph, sth, cth, sps, cps;
  sincos(phi, sph, cph);
  sincos(theta, sth, cth);
  sincos(psi, sps, cps);
  return {cth * cps * a.x + cth * sps * a.y - sth * a.z,
          (sph * sth * cps - sps * cph) * a.x + (cph * cps + sph * sth * sps) * a.y + sph * cth * a.z,
          (sph * sps + cph * cps * sth) * a.x + (cph * sth * sps - sph * cps) * a.y + cph * cth * a.z};
}

/// [E]^T applied to a body-frame vector (body -> inertial).
template <class S>
V3<S> body_to_inertial(const S& phi, const S& theta, const S& psi, const V3<S>& a) {
  S sph, cph, sth, cth, sps, cps;
  sincos(phi, sph, cph);
  sincos(theta, sth, cth);
  sincos(psi, sps, cps);
  return {cth * cps * a.x + (sph * sth * cps - sps * cph) * a.y + (sph * sps + cph * cps * sth) * a.z,
          cth * sps * a.x + (cph * cps + sph * sth * sps) * a.y + (cph * sth * sps - sph * cps) * a.z,
          -sth * a.x + sph * cth * a.y + cph * cth * a.z};
}

}  // namespace cablenet
