// Oscillating plate with the hourglass control (issue 3, item 3; ../shared/REFERENCES.md section
// 4): the plate of verify_oscillating_plate (plate_problem.hpp: L = 0.2 m, H = 0.02 m, 10 rows at
// dx = 2 mm, clamped over L/4, first bending mode with V_f = 0.05; h = 1.3 dx cubic, 1.0 dx
// quintic) with the tensile instability held by the non-affine (hourglass) viscosity, alpha_hg =
// 1, and stiffness, gamma = 10 (lib/artificial.hpp, after Ganzenmueller 2015), in place of Gray
// et al.'s artificial stress (eps = 0). Not the seed's method (both are off by default); the
// seed's numerics stay judged in verify_oscillating_plate, which misses the 5 % target.
//
// Run:   build/verification/verify_oscillating_plate_hourglass [--quick] [--out DIR]
//        [--kernel quintic|cubic] [--periods P] [--dx D] [--vf V] [--hourglass-stiffness G]
//        [--hourglass A] (studies)
// Shows: with the quintic and with the cubic kernel, the period within 5 % of the reference
//        (0.2565 s: the thin-plate 0.2541 s corrected for shear and rotary inertia, see
//        plate_problem.hpp) and closer to it than PySPH's 0.29 s, at least 5 periods with the
//        smallest pair distance above dx/2; amplitude decay per period and energy drift reported.
// Measured (full 5.6-period runs, dx = 2 mm, 2026-12-13): cubic 0.2582 s (+0.67 %), smallest pair
//        distance 0.91 dx, energy drift 2.7e-7; quintic 0.2584 s (+0.76 %), 0.918 dx, decay
//        0.00093 per period, drift 1.7e-7.
// What the value depends on: gamma. At V_f = 0.05 (cubic, 2.1 periods: --kernel cubic
//        --periods 2.1 --hourglass-stiffness G) gamma = 2 / 5 / 20 give 0.2671 / 0.2635 / 0.2492 s
//        (+4.1 / +2.7 / -2.8 %; smallest pair distance 0.89 / 0.91 / 0.90 dx; gamma = 10, the
//        full run: 0.2582 s, +0.7 %): the 5 % target holds over a factor of 10 in gamma, not at one
//        tuned value; gamma = 40 clumps (t = 0.048 s: the time step does not count the hourglass
//        spring's stiffness). At small amplitude (verify_convergence --plate-linear-study,
//        V_f = 0.002, H/dx = 10) gamma = 0 / 2 / 10 / 20 give +5.7 / +4.4 / +0.9 / -2.8 %: the
//        stiffness also acts on the free-surface rows, where the corrected gradients are only
//        first order; at gamma = 10 the error falls with dx (+1.2 / +0.9 / +0.6 / +0.3 % at
//        H/dx = 8 / 10 / 12 / 16, order 1.9), as it does at gamma = 0 (order 1.8, from +8.6 %):
//        gamma moves the error at one resolution, not the limit. With the artificial stress kept
//        (eps 0.3) the cubic gives 0.2639 s (+2.9 %); the stiffness alone (alpha_hg = 0) clumps
//        at t = 0.040 s.
// --quick: dx = 4 mm (5 rows), 0.8 of a period, a regression guard only (twice the first zero
//        crossing, bounded by what that resolution reached, and the pair distance).
#include <cstdio>
#include <string>

#include "common.hpp"
#include "plate_run.hpp"

using namespace sphrock;
using namespace sphrock::verify;

int main(int argc, char** argv) {
  if (has_flag(argc, argv, "--help")) {
    std::printf(
        "usage: verify_oscillating_plate_hourglass [--quick] [--out DIR] [--kernel "
        "quintic|cubic] [--periods P] [--dx D] [--vf V] [--hourglass-stiffness G] "
        "[--hourglass A]\n");
    return 0;
  }
  const bool quick = has_flag(argc, argv, "--quick");
  Results res("oscillating_plate_hourglass");
  const double dx = std::stod(option_value(argc, argv, "--dx", quick ? "0.004" : "0.002"));
  const double periods = std::stod(option_value(argc, argv, "--periods", quick ? "0.8" : "5.6"));
  const std::string only = option_value(argc, argv, "--kernel", "");
  Study st;
  st.eps = 0.0;  // no artificial stress
  st.hourglass = std::stod(option_value(argc, argv, "--hourglass", "1"));
  st.hg_stiffness = std::stod(option_value(argc, argv, "--hourglass-stiffness", "10"));
  const std::string vf = option_value(argc, argv, "--vf", "");
  if (!vf.empty()) res.meta("study_vf", vf), st.vf = std::stod(vf);
  res.meta("hourglass_viscosity_alpha", std::to_string(st.hourglass));
  res.meta("hourglass_stiffness_gamma", std::to_string(st.hg_stiffness));
  res.meta("artificial_stress", "off");
  res.meta("dx", std::to_string(dx));
  res.meta("periods_run", std::to_string(periods));
  // Quick guard: twice the first crossing at dx = 4 mm, measured 0.2614 s (cubic) and 0.2627 s
  // (quintic); bound 5 % above the larger.
  const double quick_bound = 0.276;
  for (KernelKind k : {KernelKind::Quintic, KernelKind::Cubic})
    if (only.empty() || only == kernel_name(k))
      run_case(res, k, dx, periods, quick, st, quick_bound);
  res.info("pysph_1.0b1_period", kT_pysph, "s").note =
      "PySPH oscillating_plate.py on its own set-up, REFERENCES.md section 4 (measured again by "
      "make bench: reports/bench_pysph.py)";
  return res.write(argc, argv);
}
