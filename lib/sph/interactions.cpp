// The pair loops (see interactions.hpp for the equations), instantiated for the three kernels.
// sweep() is the loop; the pair terms are written once, as the lambdas of each pass, and applied
// to i (and, for a symmetric pair, to j with the signs of x_ji = -x_ij, grad_j W_ji = -g).
#include "sph/interactions.hpp"

#include <cmath>
#include <limits>

#include "boundary/platens.hpp"
#include "physics/artificial_heat.hpp"
#include "physics/artificial_stress.hpp"
#include "physics/artificial_viscosity.hpp"
#include "physics/hourglass_stiffness.hpp"
#include "physics/hourglass_viscosity.hpp"
#include "sph/kernels.hpp"

// The pair terms are lambdas called once per list entry: inlined into the loop, or the call and
// the accumulator's trip through memory cost about a third of the pass.
#if defined(__GNUC__)
#define SPHROCK_INLINE __attribute__((always_inline))
#define SPHROCK_NOINLINE __attribute__((noinline))
#else
#define SPHROCK_INLINE
#define SPHROCK_NOINLINE
#endif

namespace sphrock {

namespace {
inline bool stress_carrier(Kind k) {
  return k != Kind::BoundaryI;
}

// Visits, for every i < n, the list entries i must evaluate and hands them to pair(acc, i, k,
// j, sym) with an accumulator acc = begin(i), then calls commit(i, acc). Particles below
// n_sym = blocks->end() evaluate their pairs with j < n_sym only when j > i (sym = true: the
// pair adds to j too; j < i was done by j), even blocks first, then odd ones (pair_blocks.hpp);
// all other entries are evaluated from both sides (sym = false). No blocks: all gather.
template <class Begin, class Pair, class Commit>
void sweep(const NeighborList& nl, const PairBlocks* blocks, std::size_t n,
           std::size_t parallel_min, Begin begin, Pair pair, Commit commit) {
  const std::size_t n_sym = blocks ? std::min(blocks->end(), n) : 0;
  auto visit = [&](std::size_t i, bool in_sym) SPHROCK_INLINE {
    auto acc = begin(i);
    for (std::size_t k = nl.offset[i]; k < nl.offset[i + 1]; ++k) {
      const std::size_t j = nl.j[k];
      const bool sym = in_sym && j < n_sym;
      if (sym && j < i) continue;
      pair(acc, i, k, j, sym);
    }
    commit(i, acc);
  };
  if (n_sym > 0) {
    const long nb = static_cast<long>(blocks->count());
    // Blocks dealt round-robin (static, 1): equal blocks, and measured 2 % above dynamic
    // scheduling on the 1593-particle plate with 2 threads (bench_solver, interleaved).
    for (long phase = 0; phase < 2; ++phase) {
#pragma omp parallel for schedule(static, 1) if (n_sym > parallel_min)
      for (long c = phase; c < nb; c += 2)
        for (std::size_t i = blocks->start[c]; i < std::min(blocks->start[c + 1], n_sym); ++i)
          visit(i, true);
    }
  }
#pragma omp parallel for schedule(static) if (n - n_sym > parallel_min)
  for (std::size_t i = n_sym; i < n; ++i) visit(i, false);
}

// Accumulators of one particle i, with the values of i that every pair reads (held in
// registers rather than reloaded after each store to j).
struct AccA {
  Mat2 L, B, M, H;
  double near2;
  Vec2 x, v, u;
  double V, m, D;
  Kind kind;
};
struct AccB {
  Vec2 a;
  double de;
  Vec2 x, v;
  Mat2 Q, R;
  double V, m, rho, D, e, q;
  Kind kind;
};
// Pass A's per-particle end: the correction matrix from the raw moment M (held in Lc), then
// L Lc^T, drho = tr(Lc B), div v and the nearest distance (from its square).
inline void finish_velocity_gradient(const PairParams& p, const Mat2& B, Mat2& L, double& drho,
                                     double& divv, double& nearest, Mat2& Lc) {
  Mat2 C = Mat2::Identity();
  if (p.correction) {
    const Mat2 M = Lc;
    const double det = M(0, 0) * M(1, 1) - M(0, 1) * M(1, 0);
    if (std::abs(det) > 1e-12 * M.squaredNorm() && std::isfinite(det)) {
      C << M(1, 1), -M(0, 1), -M(1, 0), M(0, 0);
      C /= det;
      // Cap the spectral norm (corners of free surfaces reach about 4): the time step scales
      // with it (Simulation::Impl::stable_dt), and the few capped particles keep most of the
      // correction.
      const double f2 = C.squaredNorm(), dc = C(0, 0) * C(1, 1) - C(0, 1) * C(1, 0);
      const double s1sq = 0.5 * (f2 + std::sqrt(std::max(0.0, f2 * f2 - 4 * dc * dc)));
      if (s1sq > p.correction_cap * p.correction_cap) C *= p.correction_cap / std::sqrt(s1sq);
    }
    Lc = C;
    L = L * C.transpose();
    drho = (C * B).trace();
  } else {
    Lc.setIdentity();
    drho = B.trace();
  }
  divv = L(0, 0) + L(1, 1);
  nearest = std::sqrt(nearest);
}

}  // namespace

template <class K>
void velocity_gradient(const PairInputs& in, const NeighborList& nl, const PairParams& p,
                       std::size_t n, Mat2* L, double* drho, double* divv, double* nearest,
                       Mat2* Lc, PairKernel* pk, const PairBlocks* blocks, Mat2* scratch) {
  const double rs2 = p.support * p.support;
  const double inv_w_dx = 1.0 / p.w_dx;
  const KernelAt<K> ker(p.h);
  const double inf = std::numeric_limits<double>::infinity();
  if (!scratch) blocks = nullptr;  // the symmetric form needs somewhere to put j's raw B
  // Raw sums with the plain gradient g (L, B = scratch, M = Lc, nearest = squared distance),
  // then the correction applied once per particle, as sum V_j (v_j - v_i) (x) (Lc g) =
  // (sum V_j (v_j - v_i) (x) g) Lc^T, and likewise for drho.
  Mat2* Braw = scratch;
  Mat2* Hd = in.H;  // the displacement gradients, when the hourglass stiffness is on
#pragma omp parallel for schedule(static) if (n > p.parallel_min)
  for (std::size_t i = 0; i < n; ++i) {
    L[i].setZero();
    Lc[i].setZero();
    if (Braw) Braw[i].setZero();
    if (Hd) Hd[i].setZero();
    nearest[i] = inf;
  }
  auto begin = [&](std::size_t i) SPHROCK_INLINE {
    return AccA{Mat2::Zero(),
                Mat2::Zero(),
                Mat2::Zero(),
                Mat2::Zero(),
                inf,
                in.x[i],
                in.v[i],
                Hd ? Vec2(in.x[i] - in.x0[i]) : Vec2::Zero(),
                in.V[i],
                in.m[i],
                p.damage_weight ? in.D[i] : 1.0,
                in.kind[i]};
  };
  auto pair = [&](AccA& acc, std::size_t, std::size_t k, std::size_t j, bool sym) SPHROCK_INLINE {
    const Kind ki = acc.kind, kj = in.kind[j];
    if (pk) pk[k] = PairKernel{};
    // Stress carriers give to every particle of the pass, type I ones to none.
    const bool to_i = stress_carrier(kj), to_j = sym && stress_carrier(ki);
    if (!to_i && !to_j) return;
    const Vec2 xij = acc.x - in.x[j];
    const double r2 = xij.squaredNorm();
    if (ki == Kind::Real && kj == Kind::Real) {
      acc.near2 = std::min(acc.near2, r2);
      if (sym) nearest[j] = std::min(nearest[j], r2);
    }
    if (r2 >= rs2 || r2 == 0.0) return;
    const double r = std::sqrt(r2);
    double w = 0.0, dw = 0.0;
    ker.W_dWdr(r, w, dw);
    const double dw_r = dw / r;
    if (pk && to_i) {
      pk[k].dw_r = dw_r;
      if (p.art_stress) pk[k].fn = artificial_stress_factor(w * inv_w_dx, p.art_n);
    }
    // The pair weight of pass B's stress term (D_i D_j with damage weighting), so that the
    // velocity gradient and the correction see the same pairs as the forces: the momentum
    // equation stays the dual of the velocity gradient, and the stress power balances the
    // work of the stress forces.
    const double wd = p.damage_weight ? acc.D * in.D[j] : 1.0;
    if (wd == 0.0) return;
    const Vec2 g = (wd * dw_r) * xij;
    const Vec2 vji = in.v[j] - acc.v;
    if (to_i) {
      const double Vj = in.V[j];
      acc.L.noalias() += (Vj * vji) * g.transpose();
      acc.B.noalias() -= (in.m[j] * g) * vji.transpose();               // drho = tr(Lc B)
      if (p.correction) acc.M.noalias() -= (Vj * g) * xij.transpose();  // gradW (x) (x_j - x_i)
    }
    if (to_j) {  // j's share: g -> -g, v_ji -> -v_ji, x_ij -> -x_ij
      const double Vi = acc.V;
      L[j].noalias() += (Vi * vji) * g.transpose();
      Braw[j].noalias() -= (acc.m * g) * vji.transpose();
      if (p.correction) Lc[j].noalias() -= (Vi * g) * xij.transpose();
    }
    if (Hd && ki == Kind::Real && kj == Kind::Real) {  // raw displacement gradient, real pairs
      const Vec2 uji = Vec2(in.x[j] - in.x0[j]) - acc.u;
      acc.H.noalias() += (in.V[j] * uji) * g.transpose();
      if (sym) Hd[j].noalias() += (acc.V * uji) * g.transpose();
    }
  };
  // Without scratch the raw B of i stays in its accumulator: finish i right away.
  auto commit = [&](std::size_t i, const AccA& acc) {
    L[i] += acc.L;
    Lc[i] += acc.M;
    nearest[i] = std::min(nearest[i], acc.near2);
    if (Hd) Hd[i] += acc.H;
    if (Braw) {
      Braw[i] += acc.B;
    } else {
      finish_velocity_gradient(p, acc.B, L[i], drho[i], divv[i], nearest[i], Lc[i]);
      if (Hd) Hd[i] = Hd[i] * Lc[i].transpose();
    }
  };
  sweep(nl, blocks, n, p.parallel_min, begin, pair, commit);
  if (Braw) {
#pragma omp parallel for schedule(static) if (n > p.parallel_min)
    for (std::size_t i = 0; i < n; ++i) {
      finish_velocity_gradient(p, Braw[i], L[i], drho[i], divv[i], nearest[i], Lc[i]);
      if (Hd) Hd[i] = Hd[i] * Lc[i].transpose();
    }
  }
}

template <class K>
void momentum_energy(const PairInputs& in, const NeighborList& nl, const PairParams& p,
                     std::size_t n, Vec2* a, double* de, const PairKernel* pk, std::size_t n_pk,
                     const PairBlocks* blocks, bool seeded) {
  const double rs2 = p.support * p.support;
  const double eps_h2 = 0.01 * p.h * p.h;
  const double inv_w_dx = 1.0 / p.w_dx;
  const KernelAt<K> ker(p.h);
  if (!seeded) {
#pragma omp parallel for schedule(static) if (n > p.parallel_min)
    for (std::size_t i = 0; i < n; ++i) {
      a[i].setZero();
      de[i] = 0.0;
    }
  }
  auto begin = [&](std::size_t i) SPHROCK_INLINE {
    return AccB{
        Vec2::Zero(), 0.0,     in.x[i],   in.v[i], in.Q[i], p.art_stress ? in.R[i] : Mat2::Zero(),
        in.V[i],      in.m[i], in.rho[i], in.D[i], in.e[i], p.heat ? in.q[i] : 0.0,
        in.kind[i]};
  };
  // The hourglass viscosity and stiffness between real particles (physics/hourglass_*.hpp), in the
  // units of the pair term t; kept out of line, as they are off by default.
  const bool hourglass = p.hourglass > 0.0 || p.hg_stiffness > 0.0;
  auto hourglass_term = [&](std::size_t i, std::size_t j, const Vec2& xij, const Vec2& vij,
                            double r2, const Vec2& g, double inv_den,
                            double inv_rhobar) SPHROCK_NOINLINE {
    Vec2 t = Vec2::Zero();
    if (p.hourglass > 0.0) {
      const Vec2 dv = vij - 0.5 * ((in.L[i] + in.L[j]) * xij);
      t -= nonaffine_viscosity(dv.dot(xij), p.h, p.c, inv_den, inv_rhobar, p.hourglass) * g;
    }
    if (p.hg_stiffness > 0.0) {
      const Vec2 uij = Vec2(in.x[i] - in.x0[i]) - Vec2(in.x[j] - in.x0[j]);
      const Vec2 d = uij - 0.5 * ((in.H[i] + in.H[j]) * xij);
      t += nonaffine_stiffness(d, xij, r2, ker.W(std::sqrt(r2)), p.hg_stiffness, p.E) /
           (in.rho[i] * in.rho[j]);
    }
    return t;
  };
  auto pair = [&](AccB& acc, std::size_t i, std::size_t k, std::size_t j, bool sym) SPHROCK_INLINE {
    const Kind ki = acc.kind, kj = in.kind[j];
    if (ki == Kind::BoundaryI || kj == Kind::BoundaryI) {
      // Type I platen particles act only by repulsion, and only on real particles (r0 is
      // below the support, and repulsion() is zero beyond r0).
      const Vec2 xij = acc.x - in.x[j];
      if (ki == Kind::Real && kj == Kind::BoundaryI) {
        acc.a += repulsion(xij, p.rep_r0, p.rep_strength);
        if (sym) a[j] += (acc.m / in.m[j]) * repulsion(-xij, p.rep_r0, p.rep_strength);
      } else if (ki == Kind::BoundaryI && kj == Kind::Real) {
        acc.a += (in.m[j] / acc.m) * repulsion(xij, p.rep_r0, p.rep_strength);
        if (sym) a[j] += repulsion(-xij, p.rep_r0, p.rep_strength);
      }
      return;
    }
    // dW/dr / r and f^n of the pair: from pass A (0 outside the support, where the pair adds
    // nothing) or evaluated here for particles pass A did not visit.
    double dw_r, fn = -1.0;
    const Vec2 xij = acc.x - in.x[j];
    const double r2 = xij.squaredNorm();
    if (pk && i < n_pk) {
      dw_r = pk[k].dw_r;
      if (dw_r == 0.0) return;
      fn = pk[k].fn;
    } else {
      if (r2 >= rs2 || r2 == 0.0) return;
      const double r = std::sqrt(r2);
      dw_r = ker.dWdr(r) / r;
      if (p.art_stress) fn = artificial_stress_factor(ker.W(r) * inv_w_dx, p.art_n);
    }
    const Vec2 g = dw_r * xij;
    const Vec2 vij = acc.v - in.v[j];
    const double rhoi = acc.rho, rhoj = in.rho[j];
    const double mi = acc.m, mj = in.m[j];
    const double w = p.damage_weight ? acc.D * in.D[j] : 1.0;
    // Stress (variational, corrected when Lc != I): (Q_i + Q_j) / (rho_i rho_j), Q = sigma Lc;
    // m_j / (rho_i rho_j) = V_j / rho_i.
    const Vec2 s = (w * (acc.Q + in.Q[j])) * g;
    // Viscosity and artificial stress (Monaghan/Gray form, uncorrected gradient); the
    // viscosity and the heat share 1 / (r^2 + 0.01 h^2) and 1 / rhobar.
    const double inv_den = 1.0 / (r2 + eps_h2);
    const double inv_rhobar = 2.0 / (rhoi + rhoj);
    const double pi =
        monaghan_viscosity(vij.dot(xij), p.h, p.c, inv_den, inv_rhobar, p.alpha, p.beta);
    Vec2 t = -pi * g;
    // The hourglass terms are part of the material's stiffness and damping and soften with it,
    // under every rule: weighted by the intact fractions D_i D_j (w under stress_free), so that
    // they neither bridge an opened crack nor act through a failed particle.
    if (hourglass && ki == Kind::Real && kj == Kind::Real)
      t += (acc.D * in.D[j]) * hourglass_term(i, j, xij, vij, r2, g, inv_den, inv_rhobar);
    if (p.art_stress) {
      const Mat2 Rij = acc.R + in.R[j];  // zero unless i or j is in tension
      if (Rij != Mat2::Zero()) t += (w * fn) * (Rij * g);
    }
    const double vt = vij.dot(t);
    const double heat =
        p.heat ? (acc.q + in.q[j]) * (acc.e - in.e[j]) * xij.dot(g) * inv_rhobar * inv_den : 0.0;
    acc.a += (in.V[j] / rhoi) * s + mj * t;
    acc.de -= 0.5 * mj * vt;
    if (p.heat && ki == Kind::Real) acc.de += mj * heat;
    if (sym) {  // j's share: g, x_ij, v_ij change sign; s and t with them, v.t and heat not
      a[j] -= (acc.V / rhoj) * s + mi * t;
      de[j] -= 0.5 * mi * vt;
      if (p.heat && kj == Kind::Real) de[j] -= mi * heat;
    }
  };
  auto commit = [&](std::size_t i, const AccB& acc) {
    a[i] += acc.a;
    de[i] += acc.de;
  };
  sweep(nl, blocks, n, p.parallel_min, begin, pair, commit);
}

#define SPHROCK_INSTANTIATE(K)                                                                  \
  template void velocity_gradient<K>(const PairInputs&, const NeighborList&, const PairParams&, \
                                     std::size_t, Mat2*, double*, double*, double*, Mat2*,      \
                                     PairKernel*, const PairBlocks*, Mat2*);                    \
  template void momentum_energy<K>(const PairInputs&, const NeighborList&, const PairParams&,   \
                                   std::size_t, Vec2*, double*, const PairKernel*, std::size_t, \
                                   const PairBlocks*, bool);
SPHROCK_INSTANTIATE(QuinticSpline<2>)
SPHROCK_INSTANTIATE(CubicSpline<2>)
SPHROCK_INSTANTIATE(WendlandC2<2>)
#undef SPHROCK_INSTANTIATE

}  // namespace sphrock
