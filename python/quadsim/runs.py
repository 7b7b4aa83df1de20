"""Your own controller under quadsim's scenario tests (docs/python.md, "Your own controller").

A controller is any object with ``__call__(t_s, measurement) -> command`` and, optionally,
``reset(seed)`` (called before each run with the run's seed)::

    class Hover:
        command = "control"                # or "rotor_speeds" (the default), "thrust_rates"
        def __init__(self, kp=4.0):        # keyword defaults: its parameters, set in a scenario
            self.kp = kp                   # as controller: {type: hover, kp: 6}
        def reset(self, seed):
            ...
        def __call__(self, t_s, m):        # m: quadsim.Measurement (p_W_m, v_W_m_s, eta_rad, ...)
            return [thrust_N, tau_x, tau_y, tau_z]

    report = quadsim.run("gap.yaml", controllers={"hover": Hover}, overrides={"controller.type": "hover"})
    suite = quadsim.check(["assets/scenarios/collision"], controllers={"hover": Hover},
                          overrides={"controller.type": "hover"}, jobs=2, junit="junit.xml")

Give a class or a function (a factory: each run calls it with the parameters, for a
controller of its own), or an object (each run flies a deep copy of it). Runs are
deterministic for any number of jobs: every run has its own controller, and the GIL is
taken for each call of it only.
"""

import copy
import inspect
import json
import os

from . import _quadsim

_COMMANDS = ("rotor_speeds", "thrust_rates", "control")


def _type_of(name, obj):
    """(name, factory, params, command, doc) for the C++ registry."""
    factory = obj if inspect.isclass(obj) or inspect.isfunction(obj) else None
    params = {}
    if factory is not None:
        init = obj.__init__ if inspect.isclass(obj) else obj
        for p in inspect.signature(init).parameters.values():
            if p.default is not inspect.Parameter.empty and p.kind is not p.VAR_KEYWORD:
                params[p.name] = list(p.default) if isinstance(p.default, tuple) else p.default
    else:
        if not callable(obj):
            raise TypeError(f"controller '{name}' must be callable as (t_s, measurement), got {obj!r}")

        def factory(_obj=obj):
            return copy.deepcopy(_obj)

    command = getattr(obj, "command", "rotor_speeds")
    if command not in _COMMANDS:
        raise ValueError(f"controller '{name}': command must be one of {_COMMANDS}, got {command!r}")
    doc = (inspect.getdoc(obj) or "a controller written in Python").split("\n")[0]
    return (name, factory, params, command, doc)


def controllers(types=None):
    """The controller types a scenario may name: the built-ins (pd, fuzzy, open_loop) and
    `types`, a mapping of names to controllers (classes, functions or objects)."""
    return _quadsim._registry([_type_of(n, c) for n, c in (types or {}).items()])


def read_spec(path, overrides=None, controllers=None):
    """A scenario file as a quadsim.Spec, to edit by key path and compile. `controllers`:
    the types it may name (a mapping, or quadsim.controllers(...)). Raises ScenarioError."""
    return _quadsim.read_spec(os.fspath(path), dict(overrides or {}), _registry(controllers))


def _registry(types):
    if types is None or isinstance(types, _quadsim.ControllerRegistry):
        return types
    return controllers(types)


def _compiled(scenario, controllers, overrides):
    if isinstance(scenario, _quadsim.Scenario):
        if controllers or overrides:
            raise ValueError("a compiled Scenario takes no controllers or overrides: give them to read_spec")
        return scenario
    if isinstance(scenario, _quadsim.Spec):
        if controllers or overrides:
            raise ValueError("a Spec takes no controllers or overrides here: give them to read_spec, or edit it")
        return scenario.compile()
    return read_spec(scenario, overrides, controllers).compile()


def run(scenario, controllers=None, overrides=None, out=None):
    """Flies one scenario (a file, a quadsim.Spec or a quadsim.Scenario) as `quadsim run`
    does and returns its report: summary.json's contents (status, exit_code, expectations,
    metrics, collisions). With `out`, telemetry.csv and summary.json are written there."""
    compiled = _compiled(scenario, controllers, overrides)
    return json.loads(_quadsim.run_scenario(compiled, None if out is None else os.fspath(out)))


class SuiteResult(list):
    """check()'s results, one dict per scenario (file, result: PASS, FAIL, DIVERGED,
    INTERRUPTED or ERROR, problem, report), with the suite's exit code."""

    def __init__(self, entries, exit_code):
        super().__init__(entries)
        self.exit_code = exit_code

    @property
    def passed(self):
        return sum(e["result"] == "PASS" for e in self)

    def summary(self):
        """The command line's last line: "N of M scenarios passed"."""
        return f"{self.passed} of {len(self)} scenarios passed"


def check(paths, controllers=None, overrides=None, jobs=1, junit=None, out=None):
    """Runs scenario files and folders (searched for *.yaml, *.yml) as a suite, as
    `quadsim check` does, with `jobs` threads; writes JUnit XML to `junit` and each run's
    outputs to out/NAME. Every file is read first: a bad one raises ScenarioError."""
    registry = _registry(controllers)
    paths = [paths] if isinstance(paths, (str, os.PathLike)) else paths
    files = _quadsim.collect_scenario_files([os.fspath(p) for p in paths])
    scenarios = [read_spec(f, overrides, registry).compile() for f in files]
    entries, code = _quadsim.run_suite(scenarios, jobs, None if junit is None else os.fspath(junit),
                                       None if out is None else os.fspath(out))
    for e in entries:
        summary = e.pop("summary")
        e["report"] = None if summary is None else json.loads(summary)
    return SuiteResult(entries, code)


def sweep(spec, out, controllers=None, jobs=1, samples=None):
    """Runs a Monte Carlo sweep (docs/sweeps.md) as `quadsim sweep` does, into `out`
    (samples.csv, summary.json, report.md, junit.xml: the same bytes for any `jobs`), and
    returns summary.json's contents with the exit code."""
    code = _quadsim.run_sweep(os.fspath(spec), _registry(controllers), jobs, os.fspath(out), samples)
    with open(os.path.join(os.fspath(out), "summary.json")) as f:
        summary = json.load(f)
    summary["exit_code"] = code
    return summary
