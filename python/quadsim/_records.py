"""Small records the simulator returns."""

from typing import NamedTuple

import numpy as np


class Contact(NamedTuple):
    """One contact event of the last tick (docs/engine.md)."""

    t_s: float  #: end of the tick [s]
    phase: str  #: 'begin', 'persist' or 'end'
    vehicle: int  #: the vehicle's index
    other: str  #: the other body: an obstacle's name, 'ground', or a vehicle's
    part: str  #: the vehicle's mesh part, e.g. 'rotor_1'
    other_part: str  #: the other vehicle's part ('' if not a vehicle)
    p_W_m: np.ndarray  #: contact point on the other body, world frame [m]
    n_W: np.ndarray  #: unit normal from the other body toward the vehicle
    normal_impulse_N_s: float  #: total normal impulse over the tick [N s]
    relative_speed_m_s: float  #: relative speed at the start of the tick [m/s]
