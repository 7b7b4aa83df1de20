"""quadsim: quadcopter flight simulation, from Python (docs/python.md).

    import quadsim
    scenario = quadsim.load_scenario("assets/scenarios/hover.yaml")
    sim = quadsim.Sim(scenario)
    sim.run(scenario.duration_s)             # the scenario's own pilot
    columns = sim.telemetry()                # telemetry.csv's columns as NumPy arrays

    sim.reset(seed=3)
    for _ in range(1000):
        sim.step(w_cmd=[620.6] * 4)          # your own rotor speed commands [rad/s]

    spec = quadsim.read_spec("assets/scenarios/hover.yaml")   # a scenario as data
    spec["airframe.mass_kg"] = 0.5                            # typed values by key path
    scenario = spec.compile()

    quadsim.check(["assets/scenarios/collision"], controllers={"mine": MyController},
                  overrides={"controller.type": "mine"}, junit="junit.xml")   # your controller

Scenarios are validated as the command line validates them: a bad one raises
quadsim.ScenarioError with the same "file:line:column: message".
"""

from ._paths import ASSET_ROOT  # the shipped assets: meshes, rules, scenarios
from ._quadsim import Measurement, ScenarioError, Scenario, Sim, Spec, load_scenario, set_asset_root
from ._records import Contact

set_asset_root(ASSET_ROOT)

from .runs import check, controllers, read_spec, run, sweep  # noqa: E402
from . import envs  # noqa: E402  (after the asset root: it loads the shipped scenarios)
from .vec_env import VecEnv  # noqa: E402
from .multi_agent import MultiAgentEnv, MultiAgentVecEnv  # noqa: E402

__all__ = ["ASSET_ROOT", "Contact", "Measurement", "MultiAgentEnv", "MultiAgentVecEnv", "Scenario", "ScenarioError", "Sim", "Spec", "VecEnv", "check",
           "controllers", "envs", "load_scenario", "read_spec", "run", "set_asset_root", "sweep"]
