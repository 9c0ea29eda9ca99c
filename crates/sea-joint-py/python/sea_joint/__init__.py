"""Series elastic actuator (SEA) joints for physics engines.

The model is the Rust crate ``sea-joint`` (M. Williamson, *Series Elastic Actuators*, MIT 1995):
a geared DC motor, a gearbox with backlash and direction-dependent efficiency, a torsion spring,
motor-side friction, strain-gauge and encoder sensors and an embedded torque controller that
runs at its own rate whatever step the host engine takes. Units are SI everywhere: rad, rad/s,
N·m, s, J, A.

- :class:`ActuatorParams` -- what an actuator is (immutable, validated, TOML, picklable).
- :class:`SeaJoint` -- one steppable joint: ``torque = joint.step(dt, q, qd)``, or the
  energy-consistent ``joint.step_coupled(dt, q, qd, inv_inertia, dv_other)``.
- Commands: :class:`Off`, :class:`MotorTorque`, :class:`Torque`, :class:`Impedance`,
  :class:`Position` (all subclasses of :class:`Command`).
- :class:`SeaBank` -- an ``(envs, joints)`` grid of joints stepped on NumPy arrays, GIL
  released, in parallel.
- :func:`coupled_step` / :class:`Coupler` -- the coupled step of several joints on one
  articulated body (with the body's inverse mass matrix block).
- :mod:`sea_joint.mujoco` -- :class:`~sea_joint.mujoco.SeaActuators`, SEA joints on MuJoCo
  hinges (imports ``mujoco`` only when used).

Every bad input raises :class:`SeaError` (a :class:`ValueError`, with the Rust error's
message) or :class:`TypeError`; nothing aborts the interpreter.
"""

from ._sea_joint import (
    PRESET_NAMES,
    STATE_LEN,
    ActuatorParams,
    Command,
    Coupler,
    DofOutput,
    EnergyLedger,
    Impedance,
    MotorTorque,
    Off,
    Position,
    SeaBank,
    SeaError,
    SeaJoint,
    Torque,
    __version__,
    coupled_step,
)

__all__ = [
    "PRESET_NAMES",
    "STATE_LEN",
    "ActuatorParams",
    "Command",
    "Coupler",
    "DofOutput",
    "EnergyLedger",
    "Impedance",
    "MotorTorque",
    "Off",
    "Position",
    "SeaBank",
    "SeaError",
    "SeaJoint",
    "Torque",
    "__version__",
    "coupled_step",
]

# The MuJoCo wrapper imports mujoco only when it is used, so importing it here is free and
# makes ``sea_joint.mujoco.SeaActuators`` work after a plain ``import sea_joint``.
from . import mujoco  # noqa: E402
