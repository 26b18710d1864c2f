// The solver's switches, each shown changing what it should (artificial stress, kernel
// correction, artificial viscosity), the integrators compared on one SPH run, the stability
// limit refusal and the numerical-failure messages (lib/solver/simulation and the pair loops).
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "block_setup.hpp"
#include "solver/simulation.hpp"

using namespace sphrock;

namespace {

using testing_support::block;

std::size_t corner(const Simulation& sim) {
  std::size_t best = 0;
  for (std::size_t i = 0; i < sim.real_count(); ++i)
    if (sim.particles().x0[i].norm() < sim.particles().x0[best].norm()) best = i;
  return best;
}

std::string what_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Solver, KernelCorrectionMakesLinearVelocityGradientExactAtACorner) {
  // v = A x; after one step sigma = dt (2G D + lambda tr D I) exactly where the gradient is.
  for (bool corr : {true, false}) {
    sphrock::Setup s = block(8, 8);
    s.numerics.kernel_correction = corr;
    s.numerics.correction_cap = 10.0;  // uncapped: a lattice corner needs |Lc| of about 4
    s.numerics.alpha = s.numerics.beta = 0.0;
    s.numerics.artificial_stress = false;
    Mat2 A;
    A << 10.0, 4.0, -2.0, -6.0;
    for (std::size_t i = 0; i < s.particles.size(); ++i) s.particles.v[i] = A * s.particles.x[i];
    Simulation sim(s);
    sim.step();
    const double dt = sim.report().dt, G = 4e9, lam = 4e9;
    const Mat2 D = 0.5 * (A + A.transpose());
    const Mat2 ref = dt * (2 * G * D + lam * D.trace() * Mat2::Identity());
    const double err = (sim.particles().sigma[corner(sim)] - ref).norm() / ref.norm();
    if (corr)
      EXPECT_LT(err, 1e-6) << "corrected gradient not exact at a corner";
    else
      EXPECT_GT(err, 0.1) << "uncorrected gradient unexpectedly exact at a corner";
  }
}

TEST(Solver, ArtificialStressActsOnlyUnderTension) {
  // A block under uniform initial stress: the edge particles' accelerations differ with the
  // artificial stress on and off in tension, and are identical in compression.
  for (double s0 : {5e6, -5e6}) {
    double ax[2];
    for (int on = 0; on < 2; ++on) {
      sphrock::Setup s = block(8, 8);
      s.numerics.artificial_stress = on == 1;
      for (auto& sg : s.particles.sigma) sg = s0 * Mat2::Identity();
      Simulation sim(s);
      sim.step();
      const std::size_t c = corner(sim);
      ax[on] = sim.particles().v[c].x();
    }
    if (s0 > 0)
      EXPECT_GT(std::abs(ax[1] - ax[0]), 1e-3 * std::abs(ax[0])) << "no effect in tension";
    else
      EXPECT_EQ(ax[1], ax[0]) << "artificial stress acted in compression";
  }
}

TEST(Solver, ViscosityDampsApproachingPairsOnly) {
  // Uniform expansion (all pairs separate): viscosity changes nothing. Random motion: viscosity
  // turns kinetic energy into internal energy.
  double ke0 = 0.0;
  auto run = [&ke0](bool visc, bool expand) {
    sphrock::Setup s = block(8, 8);
    s.numerics.alpha = s.numerics.beta = visc ? 1.0 : 0.0;
    s.numerics.artificial_heat = false;
    unsigned r = 12345;
    for (std::size_t i = 0; i < s.particles.size(); ++i) {
      if (expand) {
        s.particles.v[i] = 50.0 * s.particles.x[i];
      } else {
        r = r * 1103515245u + 12345u;
        const double u1 = ((r >> 8) & 0xffff) / 65536.0 - 0.5;
        r = r * 1103515245u + 12345u;
        const double u2 = ((r >> 8) & 0xffff) / 65536.0 - 0.5;
        s.particles.v[i] = Vec2(u1, u2);
      }
    }
    ke0 = 0.0;
    for (std::size_t i = 0; i < s.particles.size(); ++i)
      ke0 += 0.5 * s.particles.m[i] * s.particles.v[i].squaredNorm();
    Simulation sim(s);
    sim.run(expand ? 1 : 100);
    return sim.report();
  };
  const StepReport a = run(true, true), b = run(false, true);
  EXPECT_EQ(a.kinetic_energy, b.kinetic_energy);
  const StepReport c = run(true, false), d = run(false, false);
  EXPECT_LT(c.kinetic_energy + c.strain_energy, 0.9 * (d.kinetic_energy + d.strain_energy));
  // Internal energy holds the stress work and the heat: the heat (internal - strain energy)
  // grows with viscosity, and kinetic + internal energy is conserved either way.
  EXPECT_GT(c.internal_energy - c.strain_energy, d.internal_energy - d.strain_energy + 1e-6);
  // (to the time-integration error: about 1 % for this violent random start without viscosity)
  EXPECT_NEAR(c.kinetic_energy + c.internal_energy, ke0, 1e-3 * ke0);
  EXPECT_NEAR(d.kinetic_energy + d.internal_energy, ke0, 2e-2 * ke0);
}

TEST(Solver, HourglassViscosityLeavesAffineMotionAndDampsOddEvenRows) {
  // Numerics::hourglass (physics/hourglass_*.hpp: viscosity on the part of v_ij that L_i, L_j do
  // not explain). Affine motion v = A x: with the corrected gradient L is exact, so the step is the
  // same with and without it. Rows moving alternately up and down (v_y = V (-1)^row: no interior
  // strain, SPH's zero-energy motion): the standard viscosity is off, and only the hourglass term
  // takes the kinetic energy out.
  auto run = [](bool affine, double hg, long steps) {
    sphrock::Setup s = block(12, 12);
    s.numerics.correction_cap = 10.0;
    s.numerics.alpha = s.numerics.beta = 0.0;
    s.numerics.artificial_stress = false;
    s.numerics.artificial_heat = false;
    s.numerics.hourglass = hg;
    Mat2 A;
    A << 10.0, 4.0, -2.0, -6.0;
    for (std::size_t i = 0; i < s.particles.size(); ++i) {
      const Vec2& x = s.particles.x[i];
      const long row = std::lround(x.y() / s.dx - 0.5);
      s.particles.v[i] = affine ? Vec2(A * x) : Vec2(0.0, row % 2 == 0 ? 0.05 : -0.05);
    }
    Simulation sim(s);
    sim.run(steps);
    return std::make_pair(sim.report(), sim.particles().v);
  };
  const auto a0 = run(true, 0.0, 1), a1 = run(true, 1.0, 1);
  double dv = 0.0, vmax = 0.0;
  for (std::size_t i = 0; i < a0.second.size(); ++i) {
    dv = std::max(dv, (a0.second[i] - a1.second[i]).norm());
    vmax = std::max(vmax, a0.second[i].norm());
  }
  EXPECT_LT(dv, 1e-10 * vmax) << "the hourglass term acted on affine motion";
  const StepReport z0 = run(false, 0.0, 200).first, z1 = run(false, 1.0, 200).first;
  // Without it no energy leaves the motion (nothing dissipates); with it nearly all of it does.
  const double ke0 = 0.5 * 144 * (2500 * 1e-6) * 0.05 * 0.05;  // 144 particles of 2.5e-3 kg
  const double e0 = z0.kinetic_energy + z0.strain_energy, e1 = z1.kinetic_energy + z1.strain_energy;
  EXPECT_GT(e0, 0.95 * ke0) << "energy lost without any damping term";
  EXPECT_LT(e1, 0.1 * e0) << "odd-even rows not damped";
}

TEST(Solver, HourglassStiffnessIgnoresAffineDisplacementAndRestoresOddEvenRows) {
  // Numerics::hourglass_stiffness (physics/hourglass_*.hpp: a central spring on the pair
  // displacement that the displacement gradients do not explain). Particles displaced from x0 with
  // no stress and no velocity: an affine displacement (stretch, shear and a rotation) gets no force
  // from it; rows displaced alternately up and down get pushed back, and only with it. The spring
  // softens with the material: with every particle half intact (D = 0.5, damage itself off) each
  // pair carries D_i D_j = 1/4 of it, so that it cannot bridge an opened crack.
  auto first_velocity = [](bool affine, double gamma, double intact = 1.0) {
    sphrock::Setup s = block(12, 12);
    s.numerics.correction_cap = 10.0;
    s.numerics.alpha = s.numerics.beta = 0.0;
    s.numerics.artificial_stress = false;
    s.numerics.hourglass_stiffness = gamma;
    std::fill(s.particles.D.begin(), s.particles.D.end(), intact);
    Mat2 A;
    A << 0.02, 0.01, -0.015, -0.01;
    for (std::size_t i = 0; i < s.particles.size(); ++i) {
      const Vec2 x0 = s.particles.x0[i];
      const long row = std::lround(x0.y() / s.dx - 0.5);
      s.particles.x[i] =
          affine ? Vec2(x0 + A * x0) : Vec2(x0 + Vec2(0.0, (row % 2 == 0 ? 0.01 : -0.01) * s.dx));
    }
    Simulation sim(s);
    sim.step();
    std::vector<double> vy(sim.real_count());
    double vmax = 0.0;
    for (std::size_t i = 0; i < sim.real_count(); ++i) {
      const Vec2 x0 = sim.particles().x0[i];
      const long row = std::lround(x0.y() / s.dx - 0.5);
      vy[i] = sim.particles().v[i].y() * (row % 2 == 0 ? 1.0 : -1.0);  // along the row's offset
      vmax = std::max(vmax, sim.particles().v[i].norm());
    }
    return std::make_pair(vmax, vy);
  };
  // No stress anywhere: the affine case moves only through the hourglass term, if at all.
  EXPECT_LT(first_velocity(true, 10.0).first, 1e-12) << "affine displacement was resisted";
  EXPECT_EQ(first_velocity(false, 0.0).first, 0.0);
  const auto oe = first_velocity(false, 10.0);
  EXPECT_GT(oe.first, 0.0);
  std::size_t back = 0;
  for (double v : oe.second) back += v < 0.0;
  EXPECT_GT(back, oe.second.size() * 9 / 10) << "odd-even rows not pushed back";
  const auto half = first_velocity(false, 10.0, 0.5);
  for (std::size_t i = 0; i < oe.second.size(); ++i)
    EXPECT_NEAR(half.second[i], 0.25 * oe.second[i], 1e-9 * oe.first) << "particle " << i;
}

TEST(Solver, StepsAreTheSameWithOneAndTwoThreads) {
  // Every stage threaded (parallel_min 0): the pair blocks, the leapfrog update, the list
  // build and the report's chunked sums give the same bits with 1 and 2 threads, platens,
  // damage and a reorder included.
  auto run = [](int threads) {
    const int saved = omp_get_max_threads();
    omp_set_num_threads(threads);
    sphrock::Setup s = block(16, 24);
    s.loading.platens = true;
    s.loading.velocity = 0.5;
    s.material.enable_damage = true;
    s.numerics.parallel_min = 0;
    s.numerics.reorder_every = 10;
    Simulation sim(s);
    sim.run(40);
    omp_set_num_threads(saved);
    return std::make_pair(sim.report(), sim.particles().x);
  };
  const auto a = run(1), b = run(2);
  EXPECT_EQ(a.first.kinetic_energy, b.first.kinetic_energy);
  EXPECT_EQ(a.first.strain_energy, b.first.strain_energy);
  EXPECT_EQ(a.first.force_top, b.first.force_top);
  EXPECT_EQ(a.first.min_pair_distance, b.first.min_pair_distance);
  ASSERT_EQ(a.second.size(), b.second.size());
  for (std::size_t i = 0; i < a.second.size(); ++i) ASSERT_EQ(a.second[i], b.second[i]) << i;
  EXPECT_GT(a.first.kinetic_energy, 0.0);
}

TEST(Solver, IntegratorsAgreeOnAVibratingBlock) {
  // A pre-compressed free block springs open: kinetic energy after 150 steps, leapfrog and
  // odeint velocity Verlet, within 1 % of each other.
  double ke[2];
  for (int k = 0; k < 2; ++k) {
    sphrock::Setup s = block(8, 8);
    s.numerics.integrator = k == 0 ? IntegratorKind::Leapfrog : IntegratorKind::OdeintVerlet;
    for (auto& sg : s.particles.sigma) sg = -2e6 * Mat2::Identity();
    Simulation sim(s);
    sim.run(150);
    ke[k] = sim.report().kinetic_energy;
  }
  EXPECT_GT(ke[0], 0.0);
  EXPECT_NEAR(ke[1] / ke[0], 1.0, 0.01);
}

TEST(Solver, FixedStepAboveTheStabilityLimitIsRefused) {
  sphrock::Setup s = block(5, 5);
  const double limit = Simulation(s).stable_dt();
  s.numerics.dt = 2.0 * limit;
  const std::string msg = what_of([&] { Simulation sim(s); });
  EXPECT_NE(msg.find("numerics.dt"), std::string::npos) << msg;
  EXPECT_NE(msg.find("stability limit"), std::string::npos) << msg;
  s.numerics.dt = 0.5 * limit;
  EXPECT_NO_THROW(Simulation sim(s));
}

TEST(Solver, BadInputNamesTheKey) {
  sphrock::Setup s = block(3, 3);
  s.numerics.cfl = 2.0;
  EXPECT_NE(what_of([&] { Simulation sim(s); }).find("numerics.cfl"), std::string::npos);
  s = block(3, 3);
  s.loading.velocity = 1.0;
  s.loading.displacement_per_step = 1e-8;
  EXPECT_NE(what_of([&] { Simulation sim(s); }).find("loading.displacement_per_step"),
            std::string::npos);
  s = block(3, 3);
  s.imposed.push_back({{99}, [](const Vec2&, double) { return Vec2(0, 0); }});
  EXPECT_NE(what_of([&] { Simulation sim(s); }).find("imposed[0].particles"), std::string::npos);
}

TEST(Solver, NaNIsReportedWithParticleStepAndTime) {
  sphrock::Setup s = block(6, 6);
  s.particles.sigma[14](0, 0) = std::numeric_limits<double>::quiet_NaN();
  Simulation sim(s);
  const std::string msg = what_of([&] { sim.step(); });
  EXPECT_NE(msg.find("numerical failure: particle"), std::string::npos) << msg;
  EXPECT_NE(msg.find("non-finite"), std::string::npos) << msg;
  EXPECT_NE(msg.find("step 1"), std::string::npos) << msg;
  EXPECT_NE(msg.find("t = "), std::string::npos) << msg;
}

TEST(Solver, OverlappingParticlesAreReported) {
  sphrock::Setup s = block(6, 6);
  s.particles.x[7] = s.particles.x[8] + Vec2(0.05 * s.dx, 0.0);
  s.particles.x0[7] = s.particles.x[7];
  Simulation sim(s);
  const std::string msg = what_of([&] { sim.step(); });
  EXPECT_NE(msg.find("came within"), std::string::npos) << msg;
  EXPECT_NE(msg.find("particle 7"), std::string::npos) << msg;
}

TEST(Solver, PlatenReactionsBalanceAndReorderingKeepsIdentity) {
  sphrock::Setup s = block(6, 12);
  s.loading.platens = true;
  s.loading.velocity = 0.01;
  s.numerics.reorder_every = 5;
  Simulation sim(s);
  sim.run(60);
  const StepReport& r = sim.report();
  EXPECT_GT(r.force_top, 0.0);
  EXPECT_GT(r.virtual_particles, 0u);
  // Every current particle's reference position is that of its Setup index.
  for (std::size_t i = 0; i < sim.real_count(); ++i) {
    const Index k = sim.setup_index(i);
    EXPECT_EQ(sim.current_index(k), i);
    EXPECT_EQ(sim.particles().x0[i], s.particles.x0[k]);
  }
  EXPECT_TRUE(sim.setup().particles.x.empty());  // moved into the solver, not held twice
  EXPECT_NEAR(r.platen_displacement, 2 * 0.01 * r.time, 1e-12);
}

TEST(Solver, DamageStageRecordsModeAndPlatenDisplacement) {
  // A weak bar between platens: particles fail in shear (Mohr-Coulomb) as the platens advance;
  // each failed particle has D = 0, its mode, the platen displacement at failure, and (the
  // stress_free rule) zero stress. With damage off the same run has no failure.
  for (bool on : {true, false}) {
    sphrock::Setup s = block(6, 12);
    s.loading.platens = true;
    s.loading.velocity = 1.0;
    s.material.enable_damage = on;
    s.material.cohesion = 0.2e6;
    s.material.tensile_strength = 50e6;  // shear only
    Simulation sim(s);
    sim.run(150);
    const StepReport& r = sim.report();
    if (!on) {
      EXPECT_EQ(r.damaged, 0u);
      continue;
    }
    ASSERT_GT(r.damaged, 0u);
    EXPECT_EQ(r.shear_failures, r.damaged);
    const Particles& p = sim.particles();
    for (std::size_t i = 0; i < sim.real_count(); ++i) {
      if (p.D[i] != 0.0) continue;
      EXPECT_EQ(p.mode[i], FailureMode::Shear);
      EXPECT_GT(p.fail_disp[i], 0.0);
      EXPECT_LE(p.fail_disp[i], r.platen_displacement);
      EXPECT_EQ(p.sigma[i], Mat2::Zero());
    }
  }
}

TEST(Solver, ReusedNeighbourListsMatchRebuildingEveryStep) {
  // Two soft blocks, 4 spacings apart (beyond the list radius 3.6 h + 0.2 h = 3.84 dx), run
  // toward each other between advancing platens, so that pairs across the gap come from beyond
  // the list radius into the kernel support (3.6 dx): lists kept with the skin
  // (rebuilt when a particle has moved half the skin) give the run of lists rebuilt every step
  // (skin 0), up to round-off. A list kept too long would miss the pairs across the gap.
  auto run = [](double skin) {
    sphrock::Setup s = block(6, 6);
    const std::size_t n = s.particles.size();
    for (std::size_t i = 0; i < n; ++i)
      s.particles.add(s.particles.x[i] + Vec2(9e-3, 0.0), s.particles.m[i], 2500.0, Kind::Real);
    s.material.E = 2e6;
    s.material.rho0 = 1000.0;
    for (std::size_t i = 0; i < s.particles.size(); ++i) {
      s.particles.m[i] = 1000.0 * s.dx * s.dx;
      s.particles.rho[i] = 1000.0;
      s.particles.v[i] = Vec2(i < n ? 4.0 : -4.0, 0.0);
    }
    s.loading.platens = true;
    s.loading.velocity = 0.2;
    s.numerics.skin = skin;
    s.numerics.reorder_every = 0;
    Simulation sim(s);
    sim.run(150);
    return sim;
  };
  const Simulation kept = run(0.2), fresh = run(0.0);
  EXPECT_EQ(fresh.report().neighbor_builds, 150);
  EXPECT_LT(kept.report().neighbor_builds, 50);
  EXPECT_GT(kept.report().neighbor_builds, 3);
  double worst = 0.0, gap = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < kept.real_count(); ++i) {
    worst = std::max(worst, (kept.particles().x[i] - fresh.particles().x[i]).norm());
    for (std::size_t j = 0; j < kept.real_count(); ++j)
      if ((kept.particles().x0[i].x() < 7.5e-3) != (kept.particles().x0[j].x() < 7.5e-3))
        gap = std::min(gap, (fresh.particles().x[i] - fresh.particles().x[j]).norm());
  }
  EXPECT_LT(gap, 3.5e-3);  // pairs across the gap entered the support
  EXPECT_LT(worst, 1e-9 * 1e-3) << "kept lists: " << kept.report().neighbor_builds << " builds";
}

// Setup::imposed_stress: the stressed particles carry the function's value at the end of every
// step, through reorders; the others integrate; a bad index is refused naming the key.
TEST(ImposedStress, SetAtEveryStepsEndAndValidated) {
  using sphrock::testing_support::block;
  sphrock::Setup s = block(12, 12);
  s.numerics.reorder_every = 3;
  ImposedStress band;
  for (Index i = 0; i < 12; ++i) band.particles.push_back(i);  // the bottom row
  band.stress = [](const Vec2& x0, double t) -> Mat2 {
    return (Mat2() << -1e6 * t / 1e-6, 0.0, 0.0, x0.x()).finished();
  };
  band.stress_zz = [](const Vec2&, double t) { return 2e5 * t / 1e-6; };
  s.imposed_stress.push_back(band);
  const Particles p0 = s.particles;
  Simulation sim(s);
  for (int k = 0; k < 7; ++k) sim.step();
  const double t = sim.report().time;
  for (Index si = 0; si < 12; ++si) {
    const std::size_t i = sim.current_index(si);
    EXPECT_DOUBLE_EQ(sim.particles().sigma[i](0, 0), -1e6 * t / 1e-6);
    EXPECT_DOUBLE_EQ(sim.particles().sigma[i](1, 1), p0.x0[si].x());
    EXPECT_DOUBLE_EQ(sim.particles().sigma_zz[i], 2e5 * t / 1e-6);
  }
  // The band's neighbours above felt it: they are no longer unstressed.
  EXPECT_NE(sim.particles().sigma[sim.current_index(12 + 5)](0, 0), 0.0);

  sphrock::Setup bad = block(6, 6);
  ImposedStress outside;
  outside.particles = {36};
  outside.stress = band.stress;
  bad.imposed_stress.push_back(outside);
  try {
    Simulation fails(bad);
    FAIL() << "an index beyond the specimen was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("imposed_stress[0].particles"), std::string::npos);
  }
}

TEST(Solver, HoldTimeKeepsThePlatensAtTheTargetThenEnds) {
  // loading.hold_time: the target is reached after 10 steps; the run then goes on with the
  // platens still (their shortening stays at the target) until hold_time has passed.
  sphrock::Setup s = block(8, 12);
  s.loading.platens = true;
  s.loading.displacement_per_step = 1e-9;
  s.loading.target_displacement = 2e-8;  // 10 steps of 2 x 1e-9 m
  s.numerics.damping = 1e4;
  const double dt = 0.9 * Simulation(s).stable_dt();
  s.numerics.dt = dt;  // a fixed step: the step count below is exact
  s.loading.hold_time = 25.5 * dt;
  Simulation sim(s);
  long steps = 0;
  double t_target = -1.0;
  while (!sim.finished() && steps < 1000) {
    sim.step();
    ++steps;
    if (sim.target_reached() && t_target < 0) t_target = sim.report().time;
    EXPECT_LE(sim.report().platen_displacement, 2e-8 * (1 + 1e-9));
  }
  EXPECT_EQ(t_target > 0 ? std::lround(t_target / dt) : -1, 10);
  EXPECT_NEAR(sim.report().platen_displacement, 2e-8, 1e-20);
  EXPECT_GE(sim.report().time, t_target + 25.5 * dt * (1 - 1e-9));
  EXPECT_EQ(steps, 10 + 26);  // the hold ends at the first step past 25.5 dt
}
