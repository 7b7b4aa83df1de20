"""Your own controller, in Python, under quadsim's scenario tests (docs/python.md).

A cascaded PID with integral action: a position PID (the set point's velocity fed
forward) gives an acceleration, hence the thrust and the tilt set points, and a PD holds
the attitude. quadsim flies it on every scenario given (each scenario's controller
replaced by it), as a suite on `--jobs` threads, with the scenarios' own expectations,
and writes JUnit for CI; the same numbers for any number of jobs.

    PYTHONPATH=build/python python3 examples/python/my_controller.py \
        assets/scenarios/collision --junit junit.xml --jobs 2

Exit code: the suite's (0 every expectation holds, 1 one does not, 2 a bad file).
"""

import argparse
import math
import sys
import xml.etree.ElementTree as ElementTree

import numpy as np

import quadsim

G_M_S2 = 9.81


class Pid:
    """A cascaded PID with integral action (examples/python/my_controller.py)."""

    command = "control"  # it returns U = [thrust N, torques N m]

    # Its parameters: keyword defaults, set in a scenario as controller: {type: pid, ki: 1.5}.
    def __init__(self, kp=4.0, ki=1.0, kd=4.0, integral_limit_m_s2=4.0, tilt_max_rad=0.5, attitude_kp=225.0,
                 attitude_kd=30.0, mass_kg=0.468, inertia_kg_m2=(4.856e-3, 4.856e-3, 8.801e-3),
                 max_feed_forward_m_s=2.0):
        self.kp, self.ki, self.kd = kp, ki, kd
        self.integral_limit = integral_limit_m_s2
        self.tilt_max = tilt_max_rad
        self.attitude_kp, self.attitude_kd = attitude_kp, attitude_kd
        self.mass_kg = mass_kg
        self.inertia = np.asarray(inertia_kg_m2)
        self.max_feed_forward = max_feed_forward_m_s

    def reset(self, seed):
        self.integral = np.zeros(3)
        self.last_reference = None

    def __call__(self, t_s, m):
        e = m.reference_p_W_m - m.p_W_m
        limit = self.integral_limit / self.ki if self.ki > 0 else 0.0
        self.integral = np.clip(self.integral + e * m.dt_s, -limit, limit)  # anti-windup
        v_ref = np.zeros(3) if self.last_reference is None else (m.reference_p_W_m - self.last_reference) / m.dt_s
        if np.linalg.norm(v_ref) > self.max_feed_forward:
            v_ref = np.zeros(3)  # a step: nothing to follow
        self.last_reference = m.reference_p_W_m
        a = self.kp * e + self.ki * self.integral + self.kd * (v_ref - m.v_W_m_s)
        psi = m.eta_rad[2]
        c, s = math.cos(psi), math.sin(psi)
        tilt = np.array([a[0] * s - a[1] * c, a[0] * c + a[1] * s]) / G_M_S2  # (phi_d, theta_d), rotated by yaw
        norm = np.linalg.norm(tilt)
        if norm > self.tilt_max:
            tilt *= self.tilt_max / norm
        eta_d = np.array([tilt[0], tilt[1], m.reference_psi_rad])
        cos_tilt = max(math.cos(m.eta_rad[0]) * math.cos(m.eta_rad[1]), 0.5)
        thrust = self.mass_kg * (G_M_S2 + a[2]) / cos_tilt
        e_eta = np.remainder(eta_d - m.eta_rad + math.pi, 2 * math.pi) - math.pi
        tau = self.inertia * (self.attitude_kp * e_eta - self.attitude_kd * m.w_B_rad_s)
        return [thrust, *tau], eta_d  # the command, and the attitude it asks for (logged as phi_cmd, ...)


def junit_summary(file):
    suite = ElementTree.parse(file).getroot()
    return {key: int(suite.get(key, 0)) for key in ("tests", "failures", "errors")}


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("paths", nargs="+", help="scenario files and folders")
    parser.add_argument("--junit", default="junit.xml", help="the JUnit report [%(default)s]")
    parser.add_argument("--jobs", type=int, default=1, help="threads [%(default)s]")
    parser.add_argument("--out", help="each scenario's telemetry.csv and summary.json in OUT/NAME")
    args = parser.parse_args()
    suite = quadsim.check(args.paths, controllers={"pid": Pid}, overrides={"controller.type": "pid"},
                          jobs=args.jobs, junit=args.junit, out=args.out)
    for entry in suite:
        print(f"{entry['result']:<6} {entry['file']}" + (f": {entry['problem']}" if entry["problem"] else ""))
    print(suite.summary(), "with the Python PID")
    j = junit_summary(args.junit)
    print(f"JUnit {args.junit}: {j['tests']} tests, {j['failures']} failures, {j['errors']} errors")
    return suite.exit_code


if __name__ == "__main__":
    sys.exit(main())
