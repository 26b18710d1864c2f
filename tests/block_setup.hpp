// A rock block on a square lattice (dx = 1 mm, E = 10 GPa, nu = 0.25, rho = 2500 kg/m^3), the
// set-up of the solver's unit tests; the platens are off unless a test turns them on.
#pragma once

#include "simulation.hpp"

namespace sphrock::testing_support {

inline Setup block(int nx, int ny) {
  Setup s;
  s.dx = 1e-3;
  s.material.E = 10e9;
  s.material.nu = 0.25;
  s.material.rho0 = 2500.0;
  const double m = s.material.rho0 * s.dx * s.dx;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      s.particles.add(Vec2((i + 0.5) * s.dx, (j + 0.5) * s.dx), m, s.material.rho0, Kind::Real);
  s.loading.platens = false;
  return s;
}

}  // namespace sphrock::testing_support
