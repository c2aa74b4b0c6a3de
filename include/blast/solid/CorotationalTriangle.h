#pragma once
// The linear co-rotational triangle of the combined finite-discrete element method (Munjiza, The
// Combined Finite-Discrete Element Method, Wiley 2004, ch. 4): one kernel for the nodal forces,
// the stresses and the strain energy, so that the three cannot drift apart.
//   F = [x1 - x0, x2 - x0] [X1 - X0, X2 - X0]^-1 (in-plane), F_zz = r / R at the centroid (axisymmetric);
//   F = R U with R the closest rotation (2D polar decomposition: cos, sin proportional to
//   F11 + F22, F21 - F12), co-rotational (Biot) strain e = U - I;
//   Hooke's law T = lambda tr(e) I + 2 mu e, first Piola-Kirchhoff P = R T, Cauchy sigma = P F^T / J;
//   nodal forces f_a = -V P grad N_a (V the reference area x thickness, or 2 pi R area), plus the hoop
//   term -V T_zz / (3 R) on each node's radial component in axisymmetry;
//   strain energy V (lambda tr(e)^2 / 2 + mu e:e).
#include <array>
#include <cmath>

namespace blast::solid {

struct CorotationalTriangle {
  double F11 = 1.0, F12 = 0.0, F21 = 0.0, F22 = 1.0, Fzz = 1.0;
  double cos = 1.0, sin = 0.0;
  double e11 = 0.0, e22 = 0.0, e12 = 0.0, ezz = 0.0;

  // From the edges e1 = x1 - x0, e2 = x2 - x0, the inverse reference edge matrix [a b; c d] and the
  // hoop stretch (1 in plane strain).
  [[nodiscard]] static CorotationalTriangle of(double e1x, double e1y, double e2x, double e2y,
                                               const std::array<double, 4> &inverseShape, double hoop) {
    CorotationalTriangle k;
    const double a = inverseShape[0], b = inverseShape[1], c = inverseShape[2], d = inverseShape[3];
    k.F11 = e1x * a + e2x * c;
    k.F12 = e1x * b + e2x * d;
    k.F21 = e1y * a + e2y * c;
    k.F22 = e1y * b + e2y * d;
    const double cs = k.F11 + k.F22, sn = k.F21 - k.F12;
    const double inv = 1.0 / std::sqrt(cs * cs + sn * sn);
    k.cos = cs * inv;
    k.sin = sn * inv;
    k.e11 = k.cos * k.F11 + k.sin * k.F21 - 1.0;
    k.e22 = -k.sin * k.F12 + k.cos * k.F22 - 1.0;
    k.e12 = k.cos * k.F12 + k.sin * k.F22; // equals -sin F11 + cos F21 by the choice of R
    k.Fzz = hoop;
    k.ezz = hoop - 1.0;
    return k;
  }

  [[nodiscard]] double planeJacobian() const { return F11 * F22 - F12 * F21; }

  struct Stress {
    double T11, T22, T12, Tzz; // Biot stress (co-rotated frame), Pa
    double P11, P12, P21, P22; // first Piola-Kirchhoff, P = R T, Pa
  };
  // Hooke's law with the Lame constants lambda and 2 mu.
  [[nodiscard]] Stress stress(double lambda, double twoMu) const {
    Stress s{};
    const double volumetric = lambda * (e11 + e22 + ezz);
    s.T11 = volumetric + twoMu * e11;
    s.T22 = volumetric + twoMu * e22;
    s.T12 = twoMu * e12;
    s.Tzz = volumetric + twoMu * ezz;
    s.P11 = cos * s.T11 - sin * s.T12;
    s.P12 = cos * s.T12 - sin * s.T22;
    s.P21 = sin * s.T11 + cos * s.T12;
    s.P22 = sin * s.T12 + cos * s.T22;
    return s;
  }

  // Cauchy stress xx, yy, xy and the hoop zz (Pa).
  [[nodiscard]] std::array<double, 4> cauchy(const Stress &s) const {
    const double invJ = 1.0 / (planeJacobian() * Fzz);
    return {(s.P11 * F11 + s.P12 * F12) * invJ, (s.P21 * F21 + s.P22 * F22) * invJ,
            (s.P11 * F21 + s.P12 * F22) * invJ, s.Tzz * Fzz * invJ};
  }

  // J with V the element's reference volume.
  [[nodiscard]] double strainEnergy(double lambda, double mu, double volume) const {
    const double trace = e11 + e22 + ezz;
    return volume *
           (0.5 * lambda * trace * trace + mu * (e11 * e11 + e22 * e22 + 2.0 * e12 * e12 + ezz * ezz));
  }
};

} // namespace blast::solid
