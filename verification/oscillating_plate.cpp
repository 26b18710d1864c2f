// Oscillating plate (Gray, Monaghan & Swift 2001; issue 3, item 3; ../shared/REFERENCES.md
// section 4): the set-up of plate_problem.hpp (a cantilever L = 0.2 m, H = 0.02 m, 10 rows of
// particles at dx = 2 mm, clamped over L/4, moving with the first bending mode v_y(x) =
// V_f c0 f(x), V_f = 0.05, c0 = sqrt(K/rho); h = 1.3 dx (cubic) or 1.0 dx (quintic: the same
// kernel reach, see plate_problem.hpp), artificial stress on (eps 0.3, n 4), viscosity
// alpha = beta = 1).
//
// Run:   build/verification/verify_oscillating_plate [--help] [--quick] [--out DIR] [--periods P]
//        [--kernel quintic|cubic] [--h-over-dx H] [--artificial-stress-eps E] [--vf V] [--dx D]
//        [--hourglass A] [--hourglass-stiffness G] [--alpha A] [--correction-cap C]
//        [--no-correction] (studies)
// Shows: the period (twice the mean spacing of the zero crossings of the tip's mean vertical
//        displacement) within 5 % of the reference, with the quintic and with the cubic kernel,
//        and closer to it than PySPH 1.0b1 on its own set-up (about 0.29 s, measured here,
//        REFERENCES.md section 4); at least 5 periods with the smallest pair distance above dx/2
//        (no tensile instability); amplitude decay per period and total-energy drift (kinetic +
//        internal, which holds the stress work and the heat) reported.
//        Reference: the thin-plate value 0.2541 s (the 0.254 s) corrected for shear
//        deformation and rotary inertia, the first mode of a plane-strain Timoshenko cantilever,
//        0.2565 s (+0.95 %; plate_problem.hpp, lib/beam_modes.hpp). The clamp needs no
//        correction: its particles are held at u = 0, a rigid clamp as the theory assumes.
// Measured (full 5.6-period runs, dx = 2 mm): cubic 0.2765 s (+7.8 % of 0.2565 s, +8.9 % of
//        0.254 s; smallest pair distance 0.65 dx); quintic at h = 1.0 dx 0.2750 s (+7.2 %, +8.3 %;
//        0.86 dx; at h = 1.3 dx it clumped: 0.265 dx). The 5 % target is missed, though both
//        are closer than PySPH's 0.29 s. What the excess is made of (cubic, 1.6-period runs at
//        dx = 2 mm unless said; commands: this program with --periods 1.6 and the study flags):
//        - resolution: verify_convergence's half periods 0.2761 / 0.2728 / 0.2714 s at H/dx =
//          10 / 12 / 16 level off near +5.8 %: most of the excess does not fall with dx;
//        - artificial stress: at V_f = 0.002, where the plate stays stable without it (smallest
//          pair distance 0.98 dx), --artificial-stress-eps 0 gives 0.2712 s and the default 0.3
//          gives 0.2809 s: Gray et al.'s artificial stress lengthens the period by 3.6 % at any
//          resolution (its pair weight f^n is set in units of dx; it lowers the tensile
//          stiffness near the nearest neighbours), and without it the plate clumps at V_f =
//          0.05 (0.15: smallest pair distance 0.24 dx; 0.2: 0.2793 s, 0.70 dx);
//        - amplitude: V_f = 0.01 / 0.025 / 0.05 (first amplitudes 0.025 / 0.061 / 0.114 m, up to
//          0.57 L) give 0.2803 / 0.2787 / 0.2767 s: the large swing shortens the period a little
//          (the nonlinear cantilever hardens), so it hides part of the excess rather than adds;
//        - the discretisation alone (V_f = 0.002, --artificial-stress-eps 0 --periods 0.7,
//          twice the first crossing): 0.2786 / 0.2712 / 0.2676 / 0.2770 s at H/dx = 8 / 10 / 12
//          / 16 (--dx 0.0025 / 0.002 / 0.0016667 / 0.00125): the finest goes back up as odd-even
//          rows grow (smallest pair distance 0.994 / 0.991 / 0.961 / 0.882 dx). With
//          --hourglass 1 (artificial.hpp) they stay near dx (0.994 / 0.994 / 0.994 / 0.991 dx)
//          and the period converges (verify_convergence's plate_linear series, the same runs):
//          0.2785 / 0.2711 / 0.2669 / 0.2627 s, +8.6 / 5.7 / 4.1 / 2.4 %, fitted order 1.83;
//        - other switches at V_f = 0.002, eps 0, H/dx = 10, 1.6 periods: --no-correction 0.2909 s
//          (PySPH's 0.29 s); --alpha 0.5 / 0.2 (viscosity alpha = beta) 0.2755 / 0.2872 s, the
//          odd-even rows growing (0.92 / 0.90 dx), --alpha 0 clumps (t = 0.074 s);
//          --correction-cap 4 unchanged (0.2712 s);
//        - at V_f = 0.05 the hourglass term does not shorten the period: --hourglass 1 gives
//          0.2763 s (2.1 periods; smallest pair distance 0.85 dx against 0.65 dx without), with
//          eps 0.2 0.2760 s (0.82 dx), and eps 0.1 / 0.05 still clump (t = 0.25 / 0.059 s); at
//          H/dx = 16 (--dx 0.00125 --periods 1.1 --hourglass 1) 0.2699 s (+5.2 %) but the
//          tensile instability comes back (0.47 dx), and eps 0.2 fails there (t = 0.086 s).
//          The large-amplitude plate needs Gray et al.'s artificial stress, and its softening
//          stays: the 5 % target is not reached at either resolution.
// Hourglass control: the same plate with the hourglass viscosity and stiffness in place of the
//        artificial stress meets the targets with both kernels: verify_oscillating_plate_hourglass
//        (its own check, oscillating_plate_hourglass, in make verify; plate_run.hpp is the run
//        both programs share).
// --quick: dx = 4 mm (5 rows), 0.8 of a period, a regression guard only (the half period from
//        the first zero crossing, bounded by what that resolution reached, and the pair distance);
//        full: dx = 2 mm, 5.6 periods, judged against the targets above.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "common.hpp"
#include "plate_run.hpp"

using namespace sphrock;
using namespace sphrock::verify;

int main(int argc, char** argv) {
  if (has_flag(argc, argv, "--help")) {
    std::printf(
        "usage: verify_oscillating_plate [--quick] [--out DIR] [--periods P] [--kernel "
        "quintic|cubic] [--dx D] [--vf V] [--h-over-dx H] [--artificial-stress-eps E] "
        "[--alpha A] [--correction-cap C] [--hourglass A] [--hourglass-stiffness G] "
        "[--no-correction]\n(see the file's header; the hourglass-controlled plate is "
        "verify_oscillating_plate_hourglass)\n");
    return 0;
  }
  const bool quick = has_flag(argc, argv, "--quick");
  Results res("oscillating_plate");
  // --dx D: another spacing (a study; the records say so in their meta).
  const double dx = std::stod(option_value(argc, argv, "--dx", quick ? "0.004" : "0.002"));
  // --periods P shortens a full run (the >= 5 periods record then fails honestly);
  // --kernel quintic|cubic runs one kernel.
  const double periods = std::stod(option_value(argc, argv, "--periods", quick ? "0.8" : "5.6"));
  const std::string only = option_value(argc, argv, "--kernel", "");
  Study st;  // --h-over-dx H, --artificial-stress-eps E: studies only (the records say so)
  st.h_over_dx = std::stod(option_value(argc, argv, "--h-over-dx", "0"));
  st.eps = std::stod(option_value(argc, argv, "--artificial-stress-eps", "-1"));
  st.alpha = std::stod(option_value(argc, argv, "--alpha", "-1"));
  st.cap = std::stod(option_value(argc, argv, "--correction-cap", "-1"));
  st.hourglass = std::stod(option_value(argc, argv, "--hourglass", "-1"));
  if (st.hourglass >= 0) res.meta("study_hourglass", std::to_string(st.hourglass));
  st.hg_stiffness = std::stod(option_value(argc, argv, "--hourglass-stiffness", "-1"));
  if (st.hg_stiffness >= 0) res.meta("study_hourglass_stiffness", std::to_string(st.hg_stiffness));
  st.correction = !has_flag(argc, argv, "--no-correction");
  if (st.alpha >= 0) res.meta("study_alpha_beta", std::to_string(st.alpha));
  if (st.cap > 0) res.meta("study_correction_cap", std::to_string(st.cap));
  if (!st.correction) res.meta("study_correction", "off");
  const std::string vf = option_value(argc, argv, "--vf", "");
  if (!vf.empty()) res.meta("study_vf", vf), st.vf = std::stod(vf);
  if (st.h_over_dx > 0) res.meta("study_h_over_dx", std::to_string(st.h_over_dx));
  if (st.eps >= 0) res.meta("study_artificial_stress_eps", std::to_string(st.eps));
  res.meta("dx", std::to_string(dx));
  res.meta("periods_run", std::to_string(periods));
  for (KernelKind k : {KernelKind::Quintic, KernelKind::Cubic})
    if (only.empty() || only == kernel_name(k)) run_case(res, k, dx, periods, quick, st);
  res.info("pysph_1.0b1_period", kT_pysph, "s").note =
      "PySPH oscillating_plate.py on its own set-up, REFERENCES.md section 4 (measured again by "
      "make bench: reports/bench_pysph.py)";
  return res.write(argc, argv);
}
