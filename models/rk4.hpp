#pragma once
// One generic classical Runge-Kutta 4 step. `f(s, x)` is the time derivative at time
// offset s in [0, dt] from the start of the step; State needs + and scalar *.

namespace quadsim {

template <class State, class Derivative>
State rk4_step(const Derivative& f, const State& x, double dt) {
  const double h = 0.5 * dt;
  const State k1 = f(0.0, x);
  const State k2 = f(h, State(x + h * k1));
  const State k3 = f(h, State(x + h * k2));
  const State k4 = f(dt, State(x + dt * k3));
  return x + (dt / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

}  // namespace quadsim
