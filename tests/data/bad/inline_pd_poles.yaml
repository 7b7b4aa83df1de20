# A PD design inline in the scenario: its errors are at the scenario's lines.
controller:
  type: pd
  config:
    loops:
      x: {poles_rad_s: [1.2, 3.0], derivative_filter_rad_s: 30.0}
      y: {poles_rad_s: [1.2, 3.0], derivative_filter_rad_s: 30.0}
      z: {poles_rad_s: [25.0, 2.5], derivative_filter_rad_s: 30.0}
      phi: {poles_rad_s: [8.0, 25.0], derivative_filter_rad_s: 100.0}
      theta: {poles_rad_s: [8.0, 25.0], derivative_filter_rad_s: 100.0}
      psi: {poles_rad_s: [4.0, 15.0], derivative_filter_rad_s: 100.0}
