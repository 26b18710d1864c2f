// The Kirsch problem as a solver run, shared by verify_kirsch,
// verify_kirsch_kernels and verify_kirsch_finite_plate: a plate with a central circular hole
// (radius a) under uniaxial compression p along y, driven by the exact Kirsch displacement
// (lib/analytic.hpp) imposed on an outer band at least one kernel support wide, ramped up smoothly
// and relaxed to static equilibrium with velocity damping; then the particle stresses are compared
// with the exact field (../shared/REFERENCES.md section 2).
//
// Particles (Layout): concentric rings at r = a + (k + 1/2) dx (default), or a square lattice
// with nodes at integer multiples of dx about the hole centre; a = (n_edge + 1/2) dx, so in
// both the first particle on each axis sits half a spacing from the hole edge (as at any free
// surface). The staircase edge of the cut lattice leaves O(1) stress errors in the edge
// particles at every resolution; the rings give a smooth edge.
// Hole-edge values: the hoop stress along the axis rows, extrapolated to r = a by a least-squares
// quadratic in u = (a / r)^2 through the first five particles. On both axes the exact hoop
// stress is such a quadratic (s_tt = -p (1 + u/2 + 3u^2/2) across, p (3u^2 - u)/2 along the load
// axis), so the extrapolation adds no error of its own; the same fit through the exact values is
// recorded to show it.
// What limits the hole-edge values: the free-surface row. The corrected gradient (exact for
// linear fields) is one-sided there and carries an O(h |grad grad u|) error; applied to the
// exact displacement (verify_kirsch --n N --exact-u-only; records *_first_particle_exact_u) it
// gives the hoop stress of about one spacing further in: side wall 6.0 / 3.4 / 1.9 / 1.0 % low,
// roof 11.6 / 6.6 / 3.6 / 1.9 % low at a/dx 8.5 / 18.5 / 36.5 / 72.5 (first order in dx). At
// a/dx 18.5 the relaxed first particles read the same (-2.719 p against -2.727 p, 0.817 p
// against 0.817 p): as far as this operator sees it the relaxed displacement is right, and the
// row's stress is the operator's. The recovered stress (lib/stress_recovery.hpp: the gradient
// of the same relaxed displacement made exact for quadratic fields; records *_recovered,
// diagnostic) moves the hoop edge values to -2.928 p and 0.958 p at a/dx 18.5 (-2.951 p and
// 1.034 p at 8.5) but raises the surface rows' sigma_rr and sigma_rt errors (L2 0.015 ->
// 0.038): the relaxed displacement has an O(h) layer in its normal derivative at the free
// surface (from the exact displacement the recovery is accurate in all three components;
// records first_ring_rms_*), so the recovery is not used for the judged values. (Using a
// curvature-corrected gradient in the dynamics instead is not variational and a surface
// flutter grows: tried, a run of a/dx 8.5 fails at step 1693.)
// What closes it: free-surface ghosts across the edge (Case::ghosts, lib/hole_ghosts.hpp; not
// the seed's method): the edge rows then see a centred support and the traction-free condition
// sits on the edge. verify_kirsch --n N --ghosts: a/dx 8.5 side -3.010 p, roof 1.001 p, L2
// 0.0173; 18.5: -3.005 p, 1.005 p, 0.0046 (free edge: -2.761 / 0.911 / 0.0397 and -2.831 /
// 0.905 / 0.0149); the check kirsch_ghosts judges them at a/dx 24.5.
// The particles behind it are within 2 % of exact, and the fit through particles 2 to 6
// (records *_fit_particles_2_6, diagnostic) gives -2.978 p and 1.016 p; the judged fit through
// particles 1 to 5 gives the free-surface row the largest weight and amplifies its error.
#pragma once

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "kirsch_case.hpp"
#include "kirsch_measure.hpp"

namespace sphrock::kirsch {
// Builds, ramps, relaxes and measures one case.
inline Measured run(const Case& c, const std::string& series_prefix = "") {
  const auto t0 = std::chrono::steady_clock::now();
  Setup setup = make_setup(c);
  const analytic::Kirsch k = exact_of(c);
  std::vector<Mat2> s_band(setup.particles.size(), Mat2::Zero());
  std::vector<double> szz_band(setup.particles.size(), 0.0);
  std::vector<bool> is_band(setup.particles.size(), false);
  for (Index i : setup.imposed[0].particles) {
    is_band[i] = true;
    s_band[i] = k.stress(setup.particles.x0[i]);
    szz_band[i] = k.sigma_zz(setup.particles.x0[i]);
  }
  Simulation sim(std::move(setup));
  const double L = c.outer_size();
  const double cs = analytic::s_wave_speed(c.material.E, c.material.nu, c.material.rho0);
  const double t_end = (c.ramp_transits + c.relax_transits) * 2 * L / cs;
  const double t_max =
      (c.ramp_transits + std::max(c.relax_transits, c.relax_max_transits)) * 2 * L / cs;
  long steps = 0;
  auto holding = [&]() {
    const StepReport& r = sim.report();
    return r.time < t_end || (r.energy_ratio > c.static_ratio && r.time < t_max);
  };
  while (holding()) {
    sim.step();
    ++steps;
    if (c.band_stress) {
      const double f = ramp(c, sim.report().time);
      Particles& P = sim.particles();
      for (std::size_t i = 0; i < sim.real_count(); ++i) {
        const Index s = sim.setup_index(i);
        if (!is_band[s]) continue;
        P.sigma[i] = f * s_band[s];
        P.sigma_zz[i] = f * szz_band[s];
      }
    }
    if (c.trace_every > 0 && steps % c.trace_every == 0) {
      const Measured t = measure(sim, c, "");
      std::printf("  step %6ld t/transit %6.3f  Ek/Es %9.2e  L2 %.4f  side %.4f  roof %.4f\n",
                  steps, sim.report().time * cs / (2 * L), sim.report().energy_ratio, t.l2,
                  t.side_wall, t.roof);
    }
  }
  Measured m = measure(sim, c, series_prefix);
  m.steps = steps;
  m.energy_ratio = sim.report().energy_ratio;
  m.threads = omp_get_max_threads();
  m.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return m;
}

}  // namespace sphrock::kirsch
