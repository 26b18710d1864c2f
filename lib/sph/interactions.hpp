// The SPH pair loops. Gather form (each particle i loops over its NeighborList and writes only
// its own rates) or, given PairBlocks, symmetric: a pair of particles below blocks.end() is
// evaluated once and its share added to both (about half the pair work), the blocks run in two
// phases so that no two threads write one particle (pair_blocks.hpp; no atomics, and sums that
// do not depend on the number of threads); all other pairs in gather form. Templated on the kernel
// K (kernels.hpp); the laws they call live in material/artificial/boundary. x_ij = x_i - x_j, v_ij
// = v_i - v_j, grad_i W_ij = dW/dr (r_ij) x_ij / r_ij, V_j = m_j / rho_j.
//
// Kernel gradient correction (Randles & Libersky 1996; Bonet & Lok 1999), switch
// Numerics::kernel_correction: Lc_i = (sum_j V_j grad_i W_ij (x) (x_j - x_i))^-1 (its spectral
// norm capped at Numerics::correction_cap, reached only near corners) and
// corrected gradient Lc_i grad_i W_ij, used in the velocity gradient and continuity only, so
// that the gradient of a linear velocity field is exact (also at free surfaces) while the
// momentum equation keeps its antisymmetric pair form.
//
// Pass A (real particles): continuity, velocity gradient, |div v|, nearest real neighbour
//   drho_i/dt = sum_j m_j v_ij . gradW~_ij,   gradW~_ij = Lc_i grad_i W_ij
//   L_i = (grad v)_i = sum_j V_j (v_j - v_i) (x) gradW~_ij        (L_ab = dv_a/dx_b)
//   and, when PairInputs::H is given (the hourglass stiffness), over real pairs only,
//   H_i = (grad u)_i = sum_j V_j (u_j - u_i) (x) gradW~_ij,   u = x - x0
//   every sum (and the correction matrix's) weighted by pass B's w_ij below, so that both passes
//   see the same pairs (a failed particle under damage weighting is cut off from its neighbours'
//   velocity gradients as it is from their forces)
// Pass B (real and virtual particles): momentum and energy,
//   dv_i/dt = sum_j m_j [ w_ij (sigma_i Lc_i + sigma_j Lc_j) / (rho_i rho_j)
//                         - (Pi_ij + Pi~_ij) I + w_ij f_ij^n (R_i + R_j) ] . grad_i W_ij
//             (+ F~_ij / (m_i m_j), the non-affine stiffness, when on)
//             (+ type I repulsion, boundary.hpp)
//   de_i/dt = sigma_i : L_i / rho_i  (stress power, the caller's seed of de)
//             + 1/2 sum_j m_j v_ij . [ (Pi_ij + Pi~_ij) I - w_ij f_ij^n (R_i + R_j) ] . grad_i W_ij
//             (+ artificial heat)
// The stress term is Ren et al.'s eq. (17), (sigma_i + sigma_j)/(rho_i rho_j), written in the
// variational form of Bonet & Lok (1999): it is the exact dual of the velocity gradient above,
// so it stays antisymmetric in i, j (linear momentum conserved pair by pair, with or without
// correction) and its power cancels the stress power sigma:L/rho exactly (total energy
// conserved). With correction on, a uniform strain gives every particle, free-surface ones
// included, the exact strain, so the discrete stiffness of a body is the continuum one (without
// it a free surface row transmits about half its share of force: a strip of n rows behaves as
// n - 1 rows). w_ij = D_i D_j (Ren et al.'s fracture coefficient: failed particles pass no
// stress) when damage weighting is on, else 1. Viscosity and artificial stress use the plain,
// antisymmetric kernel gradient (Monaghan 1992; Gray et al. 2001, eq. 25). Pi~_ij, the
// non-affine (hourglass) viscosity of physics/hourglass_*.hpp, only between real particles and only
// when Numerics::hourglass > 0 (off by default: not in Ren et al.'s method); it reads pass A's L.
// With Numerics::hourglass_stiffness > 0 the pair term also holds the non-affine stiffness of
// physics/hourglass_*.hpp (divided by rho_i rho_j), which reads pass A's displacement gradients H;
// its work enters de like the viscosity's. Both hourglass terms are weighted by D_i D_j (the
// intact fractions, under every damage rule) and act between real particles only; H leaves the
// platens' mirror particles out, so next to a platen it is not exact for affine displacement (the
// hourglass stiffness is meant for bodies without platens, such as the oscillating plate).
#pragma once

#include "core/particles.hpp"
#include "sph/neighbors.hpp"
#include "sph/pair_blocks.hpp"

namespace sphrock {

struct PairParams {
  double h = 0.0;
  double support = 0.0;                     // support radius [m]
  double alpha = 1.0, beta = 1.0, c = 0.0;  // viscosity and the sound speed in it
  bool heat = true;
  double g1 = 0.1, g2 = 1.0;
  bool art_stress = false;
  double art_n = 4.0, w_dx = 1.0;      // f = W(r)/W(dx)
  double hourglass = 0.0;              // alpha of the non-affine viscosity (0 = off)
  double hg_stiffness = 0.0, E = 0.0;  // gamma of the non-affine stiffness (0 = off), E [Pa]
  bool correction = false;
  double correction_cap = 2.0;  // largest spectral norm of Lc (see velocity_gradient)
  bool damage_weight = false;
  double rep_r0 = 0.0, rep_strength = 0.0;  // type I repulsion (boundary/platens.hpp)
  std::size_t parallel_min = 4096;          // OpenMP over i above this many particles
};

struct PairInputs {
  const Vec2* x = nullptr;
  const Vec2* v = nullptr;
  const double* rho = nullptr;
  const double* m = nullptr;
  const double* V = nullptr;  // volumes m / rho (computed once per evaluation, as rho changes)
  const double* D = nullptr;
  const double* e = nullptr;
  const Kind* kind = nullptr;
  const Mat2* Q = nullptr;    // sigma Lc (pass B; Lc = I without correction)
  const Mat2* R = nullptr;    // artificial stress (pass B, when on)
  const Mat2* Lc = nullptr;   // correction matrices (pass A, when on)
  const double* q = nullptr;  // artificial heat coefficients (pass B, when on)
  const Mat2* L = nullptr;    // velocity gradients of real particles (pass B, hourglass on)
  const Vec2* x0 = nullptr;   // reference positions (hourglass stiffness on)
  Mat2* H = nullptr;          // displacement gradients, written by pass A, read by pass B (same)
};

// What pass A leaves for pass B per list entry (same positions): dW/dr / r and the artificial
// stress factor f^n (when on); both 0 outside the support, at r = 0 or with a type I particle.
struct PairKernel {
  double dw_r = 0.0, fn = 0.0;
};

// Pass A for i < n (with the correction matrices Lc_i when on, the identity when off); real-real
// pairs only enter `nearest` (distance to the nearest real neighbour) and H (in.H, when given:
// written for i < n, the gradients of u = x - in.x0). When pk is given (one per
// list entry, nl.pairs()), it receives the PairKernel of every entry pass A evaluates (in the
// symmetric form the entries of i with j > i or j >= blocks.end(); pass B reads the same ones).
// The symmetric form needs blocks and scratch (n matrices, overwritten); without both, gather.
template <class K>
void velocity_gradient(const PairInputs& in, const NeighborList& nl, const PairParams& p,
                       std::size_t n, Mat2* L, double* drho, double* divv, double* nearest,
                       Mat2* Lc, PairKernel* pk = nullptr, const PairBlocks* blocks = nullptr,
                       Mat2* scratch = nullptr);

// Pass B for i < n (all particles whose force is wanted: real ones and the platens' virtual ones).
// pk: pass A's PairKernel per entry at the same positions, valid for i < n_pk (the kernel and
// the square root are then not evaluated again; the same values, bit for bit); blocks: the
// symmetric form (the same blocks as pass A's when pk is given). The sums are added to a and de,
// zeroed first unless seeded (then they hold the caller's starting values for i < n).
template <class K>
void momentum_energy(const PairInputs& in, const NeighborList& nl, const PairParams& p,
                     std::size_t n, Vec2* a, double* de, const PairKernel* pk = nullptr,
                     std::size_t n_pk = 0, const PairBlocks* blocks = nullptr, bool seeded = false);

}  // namespace sphrock
