"""Type stubs of the extension module sea_joint._sea_joint (the Rust crate sea-joint-py).

Units are SI everywhere: rad, rad/s, N·m, s, J, A, kg·m². Bad input raises SeaError (a
ValueError, with the Rust error's message) or TypeError (an argument of the wrong type).
"""

from typing import Any, Dict, Final, List, Optional, Sequence, Tuple, Union, final

from typing_extensions import disjoint_base

import numpy as np
import numpy.typing as npt

_F64Array = npt.NDArray[np.float64]
"""A float64 NumPy array."""
_PerJoint = Union[float, npt.NDArray[np.float64]]
"""One number for every joint of a bank, or a C-contiguous float64 array of shape (envs, joints)."""
_Mask = Optional[npt.NDArray[np.bool_]]
"""A bool array of shape (envs, joints) selecting joints, or None for every joint."""

__all__ = [
    "SeaError",
    "PRESET_NAMES",
    "STATE_LEN",
    "__version__",
    "ActuatorParams",
    "Command",
    "Off",
    "MotorTorque",
    "Torque",
    "Impedance",
    "Position",
    "EnergyLedger",
    "SeaJoint",
    "DofOutput",
    "Coupler",
    "SeaBank",
    "coupled_step",
]
__version__: Final[str]
PRESET_NAMES: Final[Tuple[str, ...]]
"""Names ActuatorParams.preset accepts."""
STATE_LEN: Final[int]
"""Length of a joint's flat state (SeaJoint.get_state), the same for every joint."""

class SeaError(ValueError):
    """A value the model refused (bad parameters, TOML, command, step, state, array)."""

@final
class ActuatorParams:
    """An immutable, validated actuator description (motor, gearbox, spring, friction,
    sensors, controller, integrator). Equal when every field is; picklable as its TOML."""

    @classmethod
    def preset(cls, name: str) -> "ActuatorParams":
        """The named preset (PRESET_NAMES). SeaError for an unknown name."""
    @classmethod
    def from_toml(cls, text: str) -> "ActuatorParams":
        """Parses and validates TOML (what to_toml writes). SeaError naming the field/line."""
    def to_toml(self) -> str:
        """The description as TOML text; from_toml reads it back exactly."""
    def without_losses(self) -> "ActuatorParams":
        """No friction, unit gearbox efficiency, no spring damping/hysteresis (backlash kept)."""
    def passive(self) -> "ActuatorParams":
        """Controller and sensors off on an ideal current drive: no winding current. With
        without_losses() the joint conserves energy exactly."""
    @property
    def name(self) -> str: ...
    @property
    def seed(self) -> int:
        """The sensor-noise seed SeaJoint(params) uses without an explicit seed."""
    @property
    def rated_output_torque_nm(self) -> float: ...
    @property
    def gear_ratio(self) -> float: ...
    @property
    def reflected_inertia_kg_m2(self) -> float:
        """Motor-side inertia at the joint, N²·J_rotor + J_extra, kg·m²."""
    @property
    def max_motor_torque_nm(self) -> float: ...
    @property
    def spring_stiffness_positive_nm_per_rad(self) -> float: ...
    @property
    def spring_stiffness_negative_nm_per_rad(self) -> float: ...
    @property
    def backlash_rad(self) -> float:
        """Total backlash band, rad."""
    @property
    def controller_rate_hz(self) -> float: ...
    def __eq__(self, other: object, /) -> bool: ...
    def __reduce__(self) -> Tuple[Any, Tuple[str]]: ...
    def __copy__(self) -> "ActuatorParams": ...
    def __deepcopy__(self, memo: Any, /) -> "ActuatorParams": ...

@disjoint_base
class Command:
    """Base class of the commands (not constructed itself). Commands are immutable values:
    equal when of the same kind with equal fields, hashable, picklable."""

    @property
    def mode(self) -> str:
        """"off", "motor_torque", "torque", "impedance" or "position"."""
    def to_dict(self) -> Dict[str, Union[str, float]]:
        """{"mode": ..., field: value, ...}."""
    def __eq__(self, other: object, /) -> bool: ...
    def __hash__(self) -> int: ...
    def __copy__(self) -> "Command": ...
    def __deepcopy__(self, memo: Any, /) -> "Command": ...

@final
class Off(Command):
    """Motor unpowered (zero current command)."""

    def __new__(cls) -> "Off": ...

@final
class MotorTorque(Command):
    """Open-loop motor torque at the joint, N·m (bypasses the torque servo)."""

    def __new__(cls, torque_nm: float) -> "MotorTorque": ...
    @property
    def torque_nm(self) -> float: ...

@final
class Torque(Command):
    """Closed-loop output torque on the load, N·m."""

    def __new__(cls, torque_nm: float) -> "Torque": ...
    @property
    def torque_nm(self) -> float: ...

@final
class Impedance(Command):
    """T_d = −K·(θ_l − θ_0) − B·θ̇_l + T_bias over the torque servo."""

    def __new__(
        cls,
        stiffness_nm_per_rad: float,
        damping_nm_s_per_rad: float,
        equilibrium_rad: float = 0.0,
        bias_nm: float = 0.0,
    ) -> "Impedance": ...
    @property
    def stiffness_nm_per_rad(self) -> float: ...
    @property
    def damping_nm_s_per_rad(self) -> float: ...
    @property
    def equilibrium_rad(self) -> float: ...
    @property
    def bias_nm(self) -> float: ...

@final
class Position(Command):
    """T_d = K_p·(θ_t − θ_l) + K_d·(θ̇_t − θ̇_l) + T_ff (gains in the params), limited."""

    def __new__(
        cls, target_rad: float, velocity_rad_s: float = 0.0, feedforward_nm: float = 0.0
    ) -> "Position": ...
    @property
    def target_rad(self) -> float: ...
    @property
    def velocity_rad_s(self) -> float: ...
    @property
    def feedforward_nm(self) -> float: ...

@final
class EnergyLedger:
    """Cumulative energy flows since the last reset, J (immutable)."""

    @property
    def electrical_input_j(self) -> float: ...
    @property
    def motor_work_j(self) -> float: ...
    @property
    def winding_loss_j(self) -> float: ...
    @property
    def gearbox_loss_j(self) -> float: ...
    @property
    def friction_loss_j(self) -> float: ...
    @property
    def spring_loss_j(self) -> float: ...
    @property
    def load_work_j(self) -> float:
        """Work the actuator did on the load (energy into the world positive), J."""
    @property
    def dissipated_j(self) -> float: ...
    def to_dict(self) -> Dict[str, float]: ...

@final
class DofOutput:
    """What a coupled step did to one DOF."""

    @property
    def torque_nm(self) -> float:
        """Torque to apply, held, over the whole step, N·m."""
    @property
    def load_angle_rad(self) -> float:
        """The shifted angle q − h·q̇/2 the joint was stepped with, rad."""
    @property
    def load_velocity_rad_s(self) -> float:
        """The predicted mean velocity over the step the joint was stepped with, rad/s."""
    @property
    def own_dv_rad_s(self) -> float:
        """dt·(W·τ): the velocity change the SEA torques cause over the step, rad/s."""

@final
class SeaJoint:
    """One SEA joint with its embedded controller (see the module docs)."""

    STATE_LEN: Final[int]

    def __new__(cls, params: ActuatorParams, seed: Optional[int] = None) -> "SeaJoint":
        """At rest, zero twist, load at 0, command Off(). seed None: params.seed."""
    @property
    def params(self) -> ActuatorParams: ...
    @property
    def seed(self) -> int: ...
    @property
    def command(self) -> Command: ...
    @command.setter
    def command(self, command: Command) -> None: ...
    def set_command(self, command: Command) -> None:
        """Replaces the command; effective at the controller's next tick."""
    def step(self, dt: float, q: float, qd: float) -> float:
        """Advances by dt (s) with the load moving linearly from q (rad) at qd (rad/s); returns
        the mean torque on the load over the step, N·m (explicit coupling)."""
    def step_coupled(
        self,
        dt: float,
        q: float,
        qd: float,
        inv_inertia: float,
        dv_other: float = 0.0,
        substeps: int = 1,
    ) -> float:
        """Energy-consistent step for a host integrating the DOF with `substeps` symplectic
        Euler sub-steps: q, qd at the step's start, inv_inertia = 1/I (1/(kg·m²), >= 0),
        dv_other = Δq̇ of every other force (rad/s). Returns the torque to hold, N·m."""
    def step_coupled_full(
        self,
        dt: float,
        q: float,
        qd: float,
        inv_inertia: float,
        dv_other: float = 0.0,
        substeps: int = 1,
    ) -> DofOutput: ...
    def reset(
        self,
        load_angle_rad: float = 0.0,
        load_velocity_rad_s: float = 0.0,
        deflection_rad: float = 0.0,
        motor_velocity_rad_s: float = 0.0,
        seed: Optional[int] = None,
    ) -> None:
        """Load at the angle/velocity, motor side at angle + deflection with its velocity;
        sensors (re-seeded), controller, clock, ledger and events reset; command kept."""
    def reset_holding(self, load_angle_rad: float, torque_nm: float) -> None:
        """At rest with the spring twisted to hold torque_nm on the load."""
    def get_state(self) -> _F64Array:
        """The flat state, STATE_LEN float64 values (seed, command and all that changes)."""
    def set_state(self, state: Union[_F64Array, Sequence[float]]) -> None:
        """Restores a state of a joint with the same params; SeaError otherwise (unchanged)."""
    def copy(self) -> "SeaJoint": ...
    def __copy__(self) -> "SeaJoint": ...
    def __deepcopy__(self, memo: Any) -> "SeaJoint": ...
    @property
    def time_s(self) -> float: ...
    @property
    def ticks(self) -> int: ...
    @property
    def motor_angle_rad(self) -> float: ...
    @property
    def motor_velocity_rad_s(self) -> float: ...
    @property
    def deflection_rad(self) -> float: ...
    @property
    def spring_twist_rad(self) -> float: ...
    @property
    def load_torque_nm(self) -> float: ...
    @property
    def current_a(self) -> float: ...
    @property
    def desired_current_a(self) -> float: ...
    @property
    def kinetic_energy_j(self) -> float: ...
    @property
    def spring_energy_j(self) -> float: ...
    @property
    def magnetic_energy_j(self) -> float: ...
    @property
    def stored_energy_j(self) -> float:
        """Motor-side kinetic plus spring energy, J."""
    @property
    def mechanical_residual_j(self) -> float: ...
    @property
    def energy(self) -> EnergyLedger: ...
    @property
    def events(self) -> Dict[str, Dict[str, Any]]:
        """Limit monitors: name -> {count, first_time_s, last_time_s, time_over_s,
        peak_ratio (|quantity| / limit), peak_time_s, active}."""
    @property
    def stats(self) -> Dict[str, float]: ...
    @property
    def telemetry(self) -> Dict[str, Any]:
        """What the controller computed at its last tick."""

@final
class Coupler:
    """The coupled step of several SEA joints on one articulated body."""

    def __new__(cls, coupling: str = "implicit") -> "Coupler":
        """coupling: "implicit" (energy-consistent) or "explicit" (start-of-step state)."""
    @property
    def coupling(self) -> str: ...
    def step(
        self,
        joints: Sequence[SeaJoint],
        dt: float,
        substeps: int,
        q: Union[_F64Array, Sequence[float]],
        qd: Union[_F64Array, Sequence[float]],
        inverse_mass: Optional[Union[_F64Array, Sequence[Sequence[float]]]],
        dv_other: Optional[Union[_F64Array, Sequence[float]]] = None,
        out: Optional[_F64Array] = None,
    ) -> _F64Array:
        """One host step of n distinct joints: q (rad), qd (rad/s) at the step's start,
        inverse_mass the n×n block of M⁻¹ (1/(kg·m²)) or None, dv_other the velocity change of
        every other force (rad/s). Returns the n torques to hold over the step, N·m."""
    @property
    def last_report(self) -> Dict[str, Union[bool, int, float]]:
        """{predicted, converged, iterations, residual, unconverged} of the last step."""
    @property
    def last_outputs(self) -> List[DofOutput]: ...
    @property
    def steps(self) -> int: ...
    @property
    def unconverged_steps(self) -> int: ...

def coupled_step(
    joints: Sequence[SeaJoint],
    dt: float,
    substeps: int,
    q: Union[_F64Array, Sequence[float]],
    qd: Union[_F64Array, Sequence[float]],
    inverse_mass: Optional[Union[_F64Array, Sequence[Sequence[float]]]],
    dv_other: Optional[Union[_F64Array, Sequence[float]]] = None,
    out: Optional[_F64Array] = None,
) -> _F64Array:
    """Coupler().step(...) with a fresh implicit coupler."""

@final
class SeaBank:
    """An (envs, joints) grid of independent joints; joint (e, j) has seed
    seed + e*joints + j. Steps release the GIL and run in parallel (results identical)."""

    def __new__(
        cls,
        params: ActuatorParams,
        shape: Tuple[int, int],
        seed: int = 0,
        parallel: bool = True,
    ) -> "SeaBank": ...
    @property
    def shape(self) -> Tuple[int, int]: ...
    @property
    def num_envs(self) -> int: ...
    @property
    def num_joints(self) -> int: ...
    @property
    def size(self) -> int: ...
    def __len__(self) -> int: ...
    @property
    def seed(self) -> int: ...
    @property
    def parallel(self) -> bool: ...
    @parallel.setter
    def parallel(self, value: bool) -> None: ...
    @property
    def params(self) -> ActuatorParams: ...
    def seeds(self) -> npt.NDArray[np.uint64]: ...
    def step(self, dt: float, q: _F64Array, qd: _F64Array, out: Optional[_F64Array] = None) -> _F64Array:
        """Explicit step of every joint; q (rad), qd (rad/s) C-contiguous float64
        (envs, joints). Returns the torques, N·m (into out if given)."""
    def step_coupled(
        self,
        dt: float,
        q: _F64Array,
        qd: _F64Array,
        inv_inertia: _PerJoint,
        dv_other: Optional[_PerJoint] = None,
        substeps: int = 1,
        out: Optional[_F64Array] = None,
    ) -> _F64Array:
        """SeaJoint.step_coupled for every joint, each on its own 1-DOF body."""
    def set_torque(self, torque_nm: _PerJoint, mask: _Mask = None) -> None: ...
    def set_motor_torque(self, torque_nm: _PerJoint, mask: _Mask = None) -> None: ...
    def set_position(
        self,
        target_rad: _PerJoint,
        velocity_rad_s: Optional[_PerJoint] = None,
        feedforward_nm: Optional[_PerJoint] = None,
        mask: _Mask = None,
    ) -> None: ...
    def set_impedance(
        self,
        stiffness_nm_per_rad: _PerJoint,
        damping_nm_s_per_rad: _PerJoint,
        equilibrium_rad: Optional[_PerJoint] = None,
        bias_nm: Optional[_PerJoint] = None,
        mask: _Mask = None,
    ) -> None: ...
    def set_off(self, mask: _Mask = None) -> None: ...
    def set_command(self, command: Command, mask: _Mask = None) -> None: ...
    def command(self, env: int, joint: int) -> Command: ...
    def reset(
        self,
        mask: _Mask = None,
        load_angle_rad: Optional[_PerJoint] = None,
        load_velocity_rad_s: Optional[_PerJoint] = None,
        deflection_rad: Optional[_PerJoint] = None,
        motor_velocity_rad_s: Optional[_PerJoint] = None,
        seed: Optional[int] = None,
    ) -> None:
        """SeaJoint.reset of the masked joints; seed (int) gives (e, j) seed + e*joints + j."""
    def reset_holding(self, load_angle_rad: _PerJoint, torque_nm: _PerJoint, mask: _Mask = None) -> None: ...
    def get_state(self) -> _F64Array:
        """(envs, joints, STATE_LEN) float64."""
    def set_state(self, state: _F64Array) -> None:
        """All or nothing; SeaError naming the joint of a bad state."""
    def get_joint(self, env: int, joint: int) -> SeaJoint:
        """A copy of joint (env, joint)."""
    def set_joint(self, env: int, joint: int, value: SeaJoint) -> None: ...
    def time_s(self) -> _F64Array: ...
    def ticks(self) -> npt.NDArray[np.uint64]: ...
    def motor_angle_rad(self) -> _F64Array: ...
    def motor_velocity_rad_s(self) -> _F64Array: ...
    def deflection_rad(self) -> _F64Array: ...
    def spring_twist_rad(self) -> _F64Array: ...
    def load_torque_nm(self) -> _F64Array: ...
    def current_a(self) -> _F64Array: ...
    def desired_current_a(self) -> _F64Array: ...
    def kinetic_energy_j(self) -> _F64Array: ...
    def spring_energy_j(self) -> _F64Array: ...
    def magnetic_energy_j(self) -> _F64Array: ...
    def stored_energy_j(self) -> _F64Array: ...
    def mechanical_residual_j(self) -> _F64Array: ...
    def energy(self) -> Dict[str, _F64Array]: ...
    def events(self) -> Dict[str, npt.NDArray[Any]]: ...
    def copy(self) -> "SeaBank": ...
    def __copy__(self) -> "SeaBank": ...
    def __deepcopy__(self, memo: Any) -> "SeaBank": ...
