// The pair loops (see interactions.hpp for the equations), instantiated for the three kernels.
#include "interactions.hpp"

#include <cmath>
#include <limits>

#include "artificial.hpp"
#include "boundary.hpp"
#include "kernels.hpp"

namespace sphrock {

namespace {
inline bool stress_carrier(Kind k) {
  return k != Kind::BoundaryI;
}
}  // namespace

template <class K>
void velocity_gradient(const PairInputs& in, const NeighborList& nl, const PairParams& p,
                       std::size_t n, Mat2* L, double* drho, double* divv, double* nearest,
                       Mat2* Lc, PairKernel* pk) {
  const double rs2 = p.support * p.support;
  const double inv_w_dx = 1.0 / p.w_dx;
  const KernelAt<K> ker(p.h);
  // One pass: raw sums with the plain gradient g, then the correction applied once, as
  // sum V_j (v_j - v_i) (x) (Lc g) = (sum V_j (v_j - v_i) (x) g) Lc^T, and likewise for drho.
#pragma omp parallel for schedule(static) if (n > p.parallel_min)
  for (std::size_t i = 0; i < n; ++i) {
    Mat2 Li = Mat2::Zero(), B = Mat2::Zero(), M = Mat2::Zero();
    double near2 = std::numeric_limits<double>::infinity();
    const Vec2 xi = in.x[i], vi = in.v[i];
    const bool real_i = in.kind[i] == Kind::Real;
    for (std::size_t k = nl.offset[i]; k < nl.offset[i + 1]; ++k) {
      const Index j = nl.j[k];
      const Kind kj = in.kind[j];
      if (pk) pk[k] = PairKernel{};
      if (!stress_carrier(kj)) continue;
      const Vec2 xij = xi - in.x[j];
      const double r2 = xij.squaredNorm();
      if (real_i && kj == Kind::Real && r2 < near2) near2 = r2;
      if (r2 >= rs2 || r2 == 0.0) continue;
      const double r = std::sqrt(r2);
      double w = 0.0, dw = 0.0;
      ker.W_dWdr(r, w, dw);
      const double dw_r = dw / r;
      if (pk) {
        pk[k].dw_r = dw_r;
        if (p.art_stress) pk[k].fn = artificial_stress_factor(w * inv_w_dx, p.art_n);
      }
      const Vec2 g = dw_r * xij;
      const double Vj = in.V[j];
      const Vec2 vji = in.v[j] - vi;
      Li.noalias() += (Vj * vji) * g.transpose();
      B.noalias() -= (in.m[j] * g) * vji.transpose();               // drho = tr(Lc B)
      if (p.correction) M.noalias() -= (Vj * g) * xij.transpose();  // gradW (x) (x_j - x_i)
    }
    Mat2 C = Mat2::Identity();
    if (p.correction) {
      const double det = M(0, 0) * M(1, 1) - M(0, 1) * M(1, 0);
      if (std::abs(det) > 1e-12 * M.squaredNorm() && std::isfinite(det)) {
        C << M(1, 1), -M(0, 1), -M(1, 0), M(0, 0);
        C /= det;
        // Cap the spectral norm (corners of free surfaces reach about 4): the time step scales
        // with it (simulation.cpp), and the few capped particles keep most of the correction.
        const double f2 = C.squaredNorm(), dc = C(0, 0) * C(1, 1) - C(0, 1) * C(1, 0);
        const double s1sq = 0.5 * (f2 + std::sqrt(std::max(0.0, f2 * f2 - 4 * dc * dc)));
        if (s1sq > p.correction_cap * p.correction_cap) C *= p.correction_cap / std::sqrt(s1sq);
      }
      Lc[i] = C;
      Li = Li * C.transpose();
      drho[i] = (C * B).trace();
    } else {
      drho[i] = B.trace();
    }
    L[i] = Li;
    divv[i] = Li(0, 0) + Li(1, 1);
    nearest[i] = std::sqrt(near2);
  }
}

template <class K>
void momentum_energy(const PairInputs& in, const NeighborList& nl, const PairParams& p,
                     std::size_t n, Vec2* a, double* de, const PairKernel* pk, std::size_t n_pk) {
  const double rs2 = p.support * p.support;
  const double eps_h2 = 0.01 * p.h * p.h;
  const double inv_w_dx = 1.0 / p.w_dx;
  const KernelAt<K> ker(p.h);
#pragma omp parallel for schedule(static) if (n > p.parallel_min)
  for (std::size_t i = 0; i < n; ++i) {
    Vec2 ai = Vec2::Zero();
    double dei = 0.0;
    const Vec2 xi = in.x[i], vi = in.v[i];
    const Kind ki = in.kind[i];
    const double rhoi = in.rho[i], Di = in.D[i], ei = in.e[i];
    const Mat2 Qi = in.Q[i];
    const double inv_rhoi = 1.0 / rhoi;
    const double qi = p.heat ? in.q[i] : 0.0;
    const bool cached = pk && i < n_pk;
    for (std::size_t k = nl.offset[i]; k < nl.offset[i + 1]; ++k) {
      const Index j = nl.j[k];
      const Kind kj = in.kind[j];
      if (ki == Kind::BoundaryI || kj == Kind::BoundaryI) {
        // Type I platen particles act only by repulsion, and only on real particles (r0 is
        // below the support, and repulsion() is zero beyond r0).
        const Vec2 xij = xi - in.x[j];
        if (ki == Kind::Real && kj == Kind::BoundaryI)
          ai += repulsion(xij, p.rep_r0, p.rep_D);
        else if (ki == Kind::BoundaryI && kj == Kind::Real)
          ai += (in.m[j] / in.m[i]) * repulsion(xij, p.rep_r0, p.rep_D);
        continue;
      }
      // dW/dr / r and f^n of the pair: from pass A (0 outside the support, where the pair adds
      // nothing) or evaluated here for particles pass A did not visit.
      double dw_r, fn = -1.0;
      const Vec2 xij = xi - in.x[j];
      const double r2 = xij.squaredNorm();
      if (cached) {
        dw_r = pk[k].dw_r;
        if (dw_r == 0.0) continue;
        fn = pk[k].fn;
      } else {
        if (r2 >= rs2 || r2 == 0.0) continue;
        const double r = std::sqrt(r2);
        dw_r = ker.dWdr(r) / r;
        if (p.art_stress) fn = artificial_stress_factor(ker.W(r) * inv_w_dx, p.art_n);
      }
      const Vec2 g = dw_r * xij;
      const Vec2 vij = vi - in.v[j];
      const double rhoj = in.rho[j];
      const double mj = in.m[j];
      const double w = p.damage_weight ? Di * in.D[j] : 1.0;
      // Stress (variational, corrected when Lc != I): (Q_i + Q_j) / (rho_i rho_j), Q = sigma Lc;
      // m_j / (rho_i rho_j) = V_j / rho_i.
      ai += (w * in.V[j] * inv_rhoi) * ((Qi + in.Q[j]) * g);
      // Viscosity and artificial stress (Monaghan/Gray form, uncorrected gradient); the
      // viscosity and the heat share 1 / (r^2 + 0.01 h^2) and 1 / rhobar.
      const double inv_den = 1.0 / (r2 + eps_h2);
      const double inv_rhobar = 2.0 / (rhoi + rhoj);
      const double pi =
          monaghan_viscosity(vij.dot(xij), p.h, p.c, inv_den, inv_rhobar, p.alpha, p.beta);
      Vec2 t = -pi * g;
      if (p.art_stress) {
        const Mat2 Rij = in.R[i] + in.R[j];  // zero unless i or j is in tension
        if (Rij != Mat2::Zero()) {
          t += (w * fn) * (Rij * g);
        }
      }
      ai += mj * t;
      dei -= 0.5 * mj * vij.dot(t);
      if (p.heat && ki == Kind::Real) {
        dei += mj * (qi + in.q[j]) * (ei - in.e[j]) * xij.dot(g) * inv_rhobar * inv_den;
      }
    }
    a[i] = ai;
    de[i] = dei;
  }
}

#define SPHROCK_INSTANTIATE(K)                                                                  \
  template void velocity_gradient<K>(const PairInputs&, const NeighborList&, const PairParams&, \
                                     std::size_t, Mat2*, double*, double*, double*, Mat2*,      \
                                     PairKernel*);                                              \
  template void momentum_energy<K>(const PairInputs&, const NeighborList&, const PairParams&,   \
                                   std::size_t, Vec2*, double*, const PairKernel*, std::size_t);
SPHROCK_INSTANTIATE(QuinticSpline<2>)
SPHROCK_INSTANTIATE(CubicSpline<2>)
SPHROCK_INSTANTIATE(WendlandC2<2>)
#undef SPHROCK_INSTANTIATE

}  // namespace sphrock
