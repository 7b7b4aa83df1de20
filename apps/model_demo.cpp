// quadsim-models: flies one open-loop manoeuvre through the four analytical models and
// prints how far models 2-4 stray from the Newton-Euler reference. Writes the time series
// as CSV for plotting.
//   usage: quadsim-models [OUT_DIR]      (default quadsim-out)
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "quadsim/models/euler_lagrange.hpp"
#include "quadsim/models/hover_linear.hpp"
#include "quadsim/models/newton_euler.hpp"
#include "quadsim/models/quasi_lpv.hpp"
#include "quadsim/models/rk4.hpp"
#include "quadsim/scenario/run/exit_codes.hpp"

namespace {

using namespace quadsim;

constexpr double kG = 9.81;
constexpr double kDt_s = 1e-3;
constexpr int kSteps = 3000;

// Hover at 5 m plus a small roll and pitch doublet through the mixer.
ControlInput manoeuvre(const AirframeParams& p, double t) {
  const double doublet = (t < 0.5) ? 1.0 : (t < 1.0 ? -1.0 : 0.0);
  return {p.mass_kg * kG, 2e-4 * doublet, -1e-4 * doublet, 5e-5};
}

struct Row {
  double t, z_ne, phi_ne, y_ne, dev_el, dev_lin, dev_lpv;
};

int run(const std::filesystem::path& out_dir) {
  AirframeParams p = luukkonen2011();
  validate(p);
  const Eigen::Vector3d g_W(0.0, 0.0, -kG);
  const hover_linear::Model linear = hover_linear::linearize(p, kG);

  RigidBodyState ne;
  ne.p_W.z() = 5.0;
  euler_lagrange::StateVector el = euler_lagrange::from_rigid_body(ne);
  PaperStateVector X_lpv = paper_state_from_rigid_body(ne);
  PaperStateVector X_lin = X_lpv;
  X_lin[10] -= 5.0;  // the linear model is relative to the hover point

  std::error_code error;
  std::filesystem::create_directories(out_dir, error);
  const std::filesystem::path csv_path = out_dir / "models.csv";
  std::ofstream csv(csv_path);
  if (!csv) {
    std::cerr << "quadsim-models: cannot write " << csv_path.string() << "\n";
    return quadsim::code(quadsim::ExitCode::bad_input);
  }
  csv << "t,x_ne,y_ne,z_ne,phi_ne,theta_ne,psi_ne,dev_el,dev_linear,dev_lpv\n";
  double worst[3] = {0, 0, 0};
  for (int i = 0; i < kSteps; ++i) {
    const double t = i * kDt_s;
    const ControlInput U = manoeuvre(p, t);
    const RotorState rotors{mix(p, U).w_cmd_rad_s, RotorVector::Zero()};
    const double h = rotor_angular_momentum(p, rotors.w_rad_s);
    ne = newton_euler::step(p, g_W, ne, rotors, kDt_s, AirOverStep{});
    el = euler_lagrange::step(p, g_W, el, rotors, kDt_s);
    X_lin = rk4_step(
        [&](double, const PaperStateVector& X) { return PaperStateVector(hover_linear::derivative(linear, X, U)); },
        X_lin, kDt_s);
    X_lpv = rk4_step(
        [&](double, const PaperStateVector& X) { return PaperStateVector(quasi_lpv::derivative(p, kG, X, U, h)); },
        X_lpv, kDt_s);
    PaperStateVector X_ne = paper_state_from_rigid_body(ne);
    PaperStateVector X_el = paper_state_from_rigid_body(euler_lagrange::to_rigid_body(el));
    PaperStateVector X_lin_abs = X_lin;
    X_lin_abs[10] += 5.0;
    const double dev[3] = {(X_el - X_ne).cwiseAbs().maxCoeff(), (X_lin_abs - X_ne).cwiseAbs().maxCoeff(),
                           (X_lpv - X_ne).cwiseAbs().maxCoeff()};
    for (int k = 0; k < 3; ++k) worst[k] = std::max(worst[k], dev[k]);
    const EulerAngles eta = euler_from_rotation(ne.q_WB.toRotationMatrix());
    csv << t + kDt_s << ',' << ne.p_W.x() << ',' << ne.p_W.y() << ',' << ne.p_W.z() << ',' << eta[0] << ',' << eta[1]
        << ',' << eta[2] << ',' << dev[0] << ',' << dev[1] << ',' << dev[2] << '\n';
  }
  csv.close();
  std::printf("quadsim-models: %d steps of %.0f ms, roll/pitch doublet from hover at 5 m\n", kSteps, kDt_s * 1e3);
  std::printf("  max |X - X_newton_euler| over the 12 states of Eq. (33):\n");
  std::printf("    euler-lagrange   %.3e\n    linear hover     %.3e\n    quasi-LPV        %.3e\n", worst[0], worst[1],
              worst[2]);
  std::printf("  time series: %s\n", csv_path.string().c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"quadsim-models: one open-loop roll/pitch doublet from hover through the four analytical models "
               "(Newton-Euler, Euler-Lagrange, linear hover, quasi-LPV); prints how far the last three stray from "
               "Newton-Euler and writes OUT_DIR/models.csv"};
  std::filesystem::path out_dir = "quadsim-out";
  app.add_option("out_dir", out_dir, "Output directory [default: quadsim-out]")->type_name("OUT_DIR");
  app.footer(exit_codes_help({ExitCode::ok, ExitCode::bad_input}, ""));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? code(ExitCode::ok) : code(ExitCode::bad_input);
  }
  return run(out_dir);
}
