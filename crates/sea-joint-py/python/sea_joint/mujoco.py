"""SEA joints driving MuJoCo hinge joints, coupled so that no energy is lost or made.

Usage (the model must use MuJoCo's ``Euler`` integrator)::

    import mujoco
    from sea_joint import ActuatorParams, Position
    from sea_joint.mujoco import SeaActuators

    model = mujoco.MjModel.from_xml_path("arm.xml")      # <option integrator="Euler"/>
    data = mujoco.MjData(model)
    seas = SeaActuators(model, ["shoulder", "elbow"], ActuatorParams.preset("williamson1995"))
    seas.set_command("shoulder", Position(0.5))
    for _ in range(10_000):
        seas.step(data)              # writes the SEA torques into data.qfrc_applied
        mujoco.mj_step(model, data)

What :meth:`SeaActuators.step` does, once per physics step, before ``mj_step``:

1. reads ``q`` and ``q̇`` of the SEA hinges (``qpos``/``qvel``);
2. sets ``qfrc_applied`` at those DOFs to :attr:`SeaActuators.external_torque` (zero unless you
   set it) -- removing the SEA torques of the last step -- and runs ``mj_forward``: its ``qacc``
   is then what every other force (gravity, contacts, limits, passive forces, other actuators)
   does, and ``dv_other = dt * qacc`` on the SEA DOFs;
3. takes ``W``, the block of ``M⁻¹`` on the SEA DOFs (``mj_solveM`` on unit vectors; with DOF
   damping and Euler's implicit damping on, ``(M + dt·D)⁻¹`` and ``dv_other`` to match, as
   ``mj_Euler`` integrates);
4. steps all the SEA joints together through ``sea_joint.Coupler.step`` (the Rust
   ``sea_joint::coupling::Coupler``: it predicts the velocities over the step through ``W``,
   so the joints and the links exchange exactly the same work), one Euler sub-step per step;
5. writes ``external_torque + τ`` into ``qfrc_applied`` at the SEA DOFs.

``mj_step`` then integrates with those torques held over the step. The wrapper owns
``qfrc_applied`` at the SEA DOFs: put other torques on those DOFs in :attr:`external_torque`.

Limits of the model: the coupling predicts the motion through ``M⁻¹`` alone, so constraint forces
(contacts, joint limits, equalities) are taken as they are without the SEA torques of this step;
where a constraint is active on a SEA DOF the energy balance holds only approximately. The
``mj_forward`` in step 2 also updates ``data.qacc_warmstart``. Integrators other than Euler
(RK4, implicit, implicitfast) integrate differently from what the coupling assumes and are
refused.

``mujoco`` is imported only when a :class:`SeaActuators` is made.

The same SEA in MuJoCo's own loop, declared in MJCF: the native actuator plugin
``sea_joint.sea`` (``crates/sea-joint-mujoco``, built for MuJoCo :data:`MUJOCO_VERSION`); load it
with :func:`load_plugin` before compiling a model that uses it. Its torques equal
:class:`SeaActuators`' bit for bit (``docs/mujoco-plugin.md``).
"""

from __future__ import annotations

from typing import Any, Dict, Iterable, List, Mapping, Optional, Sequence, Union

import numpy as np
import numpy.typing as npt

from ._sea_joint import ActuatorParams, Command, Coupler, SeaJoint

__all__ = ["SeaActuators", "MUJOCO_VERSION", "PLUGIN_ENV", "PLUGIN_NAME", "load_plugin", "plugin_path"]

#: The MuJoCo version the plugin library is built for (its plugin ABI); pinned, and what
#: ``pip install sea-joint[mujoco]`` installs.
MUJOCO_VERSION = "4.1.0"
#: The plugin's name in MJCF (``<plugin plugin="sea_joint.sea" .../>``).
PLUGIN_NAME = "sea_joint.sea"
#: Environment variable naming the plugin library's path.
PLUGIN_ENV = "SEA_JOINT_MUJOCO_PLUGIN"
_PLUGIN_FILE = "libsea_joint_mujoco.so"
_loaded: Optional[str] = None

ParamsArg = Union[ActuatorParams, Sequence[ActuatorParams], Mapping[str, ActuatorParams]]


def _mujoco() -> Any:
    try:
        import mujoco  # type: ignore[import-untyped]  # noqa: PLC0415 (lazy on purpose)
    except ImportError as e:  # pragma: no cover - depends on the environment
        raise ImportError(
            "sea_joint.mujoco needs the mujoco package: pip install mujoco"
        ) from e
    return mujoco


def plugin_path() -> str:
    """The path of the plugin library ``libsea_joint_mujoco.so``: ``$SEA_JOINT_MUJOCO_PLUGIN`` if
    set, else the copy next to this package (a wheel that bundles it). ``FileNotFoundError``
    (saying how to build it) when neither exists."""
    import os  # noqa: PLC0415

    env = os.environ.get(PLUGIN_ENV)
    candidates = [env] if env else []
    candidates.append(os.path.join(os.path.dirname(os.path.abspath(__file__)), _PLUGIN_FILE))
    for c in candidates:
        if os.path.isfile(c):
            return os.path.abspath(c)
    raise FileNotFoundError(
        f"the MuJoCo plugin library {_PLUGIN_FILE} is not at {candidates}: build it with "
        f"MUJOCO_DIR=<the mujoco package folder> cargo build --release -p sea-joint-mujoco "
        f"and set {PLUGIN_ENV}=target/release/{_PLUGIN_FILE} (docs/mujoco-plugin.md)"
    )


def load_plugin(path: Optional[str] = None) -> str:
    """Registers the ``sea_joint.sea`` actuator plugin with MuJoCo (``mj_loadPluginLibrary``) and
    returns the library's path; ``path`` defaults to :func:`plugin_path`. Loading again is a
    no-op. ``RuntimeError`` when the installed ``mujoco`` is not :data:`MUJOCO_VERSION` (the
    plugin's struct layout is that version's ABI)."""
    global _loaded
    mj = _mujoco()
    if mj.__version__ != MUJOCO_VERSION:
        raise RuntimeError(
            f"the sea_joint.sea plugin is built for MuJoCo {MUJOCO_VERSION}, "
            f"this is MuJoCo {mj.__version__}: pip install mujoco=={MUJOCO_VERSION}"
        )
    if _loaded is not None:
        return _loaded
    lib = plugin_path() if path is None else path
    mj.mj_loadPluginLibrary(lib)
    # A library built without MUJOCO_DIR loads but registers nothing: ask it.
    import ctypes  # noqa: PLC0415

    slot = ctypes.c_int32(-1)
    if ctypes.CDLL(lib).sea_joint_mujoco_register(ctypes.byref(slot)) != 0:
        raise RuntimeError(
            f"{lib} was built without MuJoCo (MUJOCO_DIR unset), so it holds no plugin: rebuild "
            f"it with MUJOCO_DIR=<the mujoco package folder> cargo build --release -p sea-joint-mujoco"
        )
    _loaded = lib
    return lib


def _full_inertia(mj: Any, model: Any, data: Any) -> np.ndarray:
    """The dense joint-space inertia matrix M (nv × nv) after mj_forward."""
    m_full = np.zeros((model.nv, model.nv))
    try:
        mj.mj_fullM(model, data, m_full)  # MuJoCo >= 4: (m, d, dst)
    except TypeError:
        mj.mj_fullM(model, m_full, data.qM)  # MuJoCo 3: (m, dst, M)
    return m_full


class SeaActuators:
    """SEA joints on hinge joints of a MuJoCo model.

    Args:
        model: the ``mujoco.MjModel``; its integrator must be Euler
            (``<option integrator="Euler"/>``), otherwise ``ValueError``.
        joint_names: names of the hinge joints to drive, one SEA each. An unknown name or a joint
            that is not a hinge raises ``ValueError`` naming it; so does a name given twice.
        params: one :class:`~sea_joint.ActuatorParams` for all, a sequence of them (one per name)
            or a mapping name -> params.
        seed: an int: the SEA on ``joint_names[i]`` gets the sensor-noise seed ``seed + i``;
            or a sequence of one seed per joint name.
        coupling: ``"implicit"`` (the energy-consistent step, default) or ``"explicit"`` (the
            joints see the start-of-step state; loses energy, for comparison).

    The joints start at rest at angle 0 with the command ``Off()``; call :meth:`reset` (or each
    joint's own ``reset``) to start them at the model's state.
    """

    def __init__(
        self,
        model: Any,
        joint_names: Iterable[str],
        params: ParamsArg,
        seed: Union[int, Sequence[int]] = 0,
        *,
        coupling: str = "implicit",
    ) -> None:
        mj = _mujoco()
        self._mj = mj
        self.model = model
        _check_integrator(mj, model)
        if isinstance(joint_names, str):
            raise TypeError("joint_names must be a sequence of joint names, not one string")
        names: List[str] = list(joint_names)
        if not names:
            raise ValueError("joint_names is empty")
        seen = set()
        qadr: List[int] = []
        dofs: List[int] = []
        for name in names:
            if not isinstance(name, str):
                raise TypeError(f"joint names must be strings, got {name!r}")
            if name in seen:
                raise ValueError(f"joint {name!r} is given twice")
            seen.add(name)
            jid = mj.mj_name2id(model, mj.mjtObj.mjOBJ_JOINT, name)
            if jid < 0:
                raise ValueError(f"the model has no joint named {name!r}")
            jtype = int(model.jnt_type[jid])
            if jtype != int(mj.mjtJoint.mjJNT_HINGE):
                kind = mj.mjtJoint(jtype).name if hasattr(mj, "mjtJoint") else str(jtype)
                raise ValueError(
                    f"joint {name!r} is a {kind} joint: SeaActuators drives hinge joints only"
                )
            qadr.append(int(model.jnt_qposadr[jid]))
            dofs.append(int(model.jnt_dofadr[jid]))
        self._names = names
        self._index: Dict[str, int] = {n: i for i, n in enumerate(names)}
        self._qadr = np.array(qadr, dtype=np.intp)
        self._dofs = np.array(dofs, dtype=np.intp)
        per_joint = _params_per_joint(params, names)
        if isinstance(seed, int):
            seeds = [seed + i for i in range(len(names))]
        else:
            seeds = [int(s) for s in seed]
            if len(seeds) != len(names):
                raise ValueError(f"seed has {len(seeds)} entries for {len(names)} joints")
        self._joints = [SeaJoint(p, seed=s) for p, s in zip(per_joint, seeds)]
        self._coupler = Coupler(coupling)
        n = len(names)
        #: Torques (N·m) added to the SEA torques at the SEA DOFs each step (yours to set).
        self.external_torque = np.zeros(n)
        self._torques = np.zeros(n)
        # Unit right-hand sides for mj_solveM: row k is e_{dof k}.
        self._unit = np.zeros((n, model.nv))
        self._unit[np.arange(n), self._dofs] = 1.0
        self._solved = np.zeros((n, model.nv))

    # --- access -------------------------------------------------------------------------

    @property
    def names(self) -> List[str]:
        """The driven joints' names, in order."""
        return list(self._names)

    @property
    def dof_ids(self) -> np.ndarray:
        """The DOF index (into ``qvel``, ``qfrc_applied``) of each driven joint."""
        return self._dofs.copy()

    @property
    def qpos_ids(self) -> np.ndarray:
        """The ``qpos`` index of each driven joint."""
        return self._qadr.copy()

    @property
    def joints(self) -> List[SeaJoint]:
        """The SEA joints (live objects), in the order of :attr:`names`."""
        return list(self._joints)

    @property
    def coupler(self) -> Coupler:
        """The coupler (``coupler.last_report``, ``coupler.unconverged_steps``)."""
        return self._coupler

    @property
    def torques(self) -> np.ndarray:
        """The SEA torques of the last :meth:`step`, N·m (a copy)."""
        return self._torques.copy()

    def joint(self, name: str) -> SeaJoint:
        """The SEA joint on hinge ``name`` (the live object: commands, telemetry, reset)."""
        try:
            return self._joints[self._index[name]]
        except KeyError:
            raise ValueError(f"no SEA on a joint named {name!r} (driven: {self._names})") from None

    def set_command(self, name: str, command: Command) -> None:
        """Sets the command of the SEA on hinge ``name``."""
        self.joint(name).set_command(command)

    def stored_energy_j(self) -> float:
        """Kinetic plus spring energy stored in all the SEAs, J."""
        return float(sum(j.stored_energy_j for j in self._joints))

    def reset(
        self,
        data: Any,
        deflection_rad: Union[float, Sequence[float]] = 0.0,
        motor_velocity_rad_s: Optional[Union[float, Sequence[float]]] = None,
    ) -> None:
        """Resets every SEA with its load at the hinge's (shifted) angle and velocity in ``data``, the
        given deflections (rad) and motor velocities (rad/s; default: the hinge's velocity, the
        motor moving with the link)."""
        n = len(self._joints)
        q = np.asarray(data.qpos, dtype=float)[self._qadr]
        qd = np.asarray(data.qvel, dtype=float)[self._dofs]
        defl = np.broadcast_to(np.asarray(deflection_rad, dtype=float), (n,))
        mv = qd if motor_velocity_rad_s is None else np.broadcast_to(
            np.asarray(motor_velocity_rad_s, dtype=float), (n,)
        )
        # The coupled step shows each joint the shifted angle q - dt*qd/2 (Euler: one sub-step);
        # starting it there keeps the first step from booking a jump of the spring's end.
        dt = float(self.model.opt.timestep)
        for k, j in enumerate(self._joints):
            j.reset(
                load_angle_rad=float(q[k] - 0.5 * dt * qd[k]),
                load_velocity_rad_s=float(qd[k]),
                deflection_rad=float(defl[k]),
                motor_velocity_rad_s=float(mv[k]),
            )
        self._torques[:] = 0.0

    # --- the step -----------------------------------------------------------------------

    def step(self, data: Any) -> np.ndarray:
        """One coupled SEA step: call it once per physics step, right before
        ``mujoco.mj_step(model, data)``. Writes the torques into ``data.qfrc_applied`` and
        returns them (N·m).

        It runs one ``mj_forward`` of its own (with the SEA torques removed) to learn what the
        other forces do over the step, so a control callback (``mjcb_control``), plugins and
        sensors are evaluated once more per step: keep such callbacks free of side effects, or
        step their state yourself. With MuJoCo's implicit Euler damping on (any ``dof_damping``
        > 0), ``W`` is the block of ``(M + dt·D)⁻¹``, as MuJoCo's own update uses."""
        mj, model = self._mj, self.model
        _check_integrator(mj, model)
        dt = float(model.opt.timestep)
        dofs = self._dofs
        ext = np.asarray(self.external_torque, dtype=float)
        if ext.shape != (len(self._joints),):
            raise ValueError(
                f"external_torque has shape {ext.shape}, expected ({len(self._joints)},)"
            )
        q = data.qpos[self._qadr]
        qd = data.qvel[dofs]
        # Every force but the SEAs' of this step.
        data.qfrc_applied[dofs] = ext
        mj.mj_forward(model, data)
        damping = np.asarray(model.dof_damping, dtype=float)
        euler_damp = bool(np.any(damping > 0.0)) and not (
            int(model.opt.disableflags) & int(mj.mjtDisableBit.mjDSBL_EULERDAMP)
        )
        if euler_damp:
            # mj_Euler integrates qacc' = (M + dt·D)⁻¹ M qacc with implicit damping.
            m_full = _full_inertia(mj, model, data)
            a = m_full + dt * np.diag(damping)
            w = np.linalg.solve(a, self._unit.T)[dofs, :]
            dv_other = dt * np.linalg.solve(a, m_full @ np.asarray(data.qacc))[dofs]
        else:
            mj.mj_solveM(model, data, self._solved, self._unit)
            w = self._solved[:, dofs]
            dv_other = dt * data.qacc[dofs]
        w_c: npt.NDArray[np.float64] = np.ascontiguousarray(w, dtype=np.float64)
        dv_c: npt.NDArray[np.float64] = np.ascontiguousarray(dv_other, dtype=np.float64)
        tau = self._coupler.step(self._joints, dt, 1, q, qd, w_c, dv_c)
        data.qfrc_applied[dofs] = ext + tau
        self._torques[:] = tau
        return tau

    def __repr__(self) -> str:
        return f"SeaActuators(joints={self._names!r}, coupling={self._coupler.coupling!r})"


def _check_integrator(mj: Any, model: Any) -> None:
    integ = int(model.opt.integrator)
    if integ != int(mj.mjtIntegrator.mjINT_EULER):
        try:
            name = mj.mjtIntegrator(integ).name
        except Exception:  # pragma: no cover
            name = str(integ)
        raise ValueError(
            f"SeaActuators needs MuJoCo's Euler integrator (<option integrator=\"Euler\"/>), "
            f"the model uses {name}: the coupled step assumes the semi-implicit Euler update "
            f"v' = v + dt·a, q' = q + dt·v' with the torque held over the step"
        )


def _params_per_joint(params: ParamsArg, names: List[str]) -> List[ActuatorParams]:
    if isinstance(params, ActuatorParams):
        return [params] * len(names)
    if isinstance(params, Mapping):
        missing = [n for n in names if n not in params]
        if missing:
            raise ValueError(f"params has no entry for joint(s) {missing}")
        out = [params[n] for n in names]
    else:
        out = list(params)
        if len(out) != len(names):
            raise ValueError(
                f"params has {len(out)} entries for {len(names)} joint(s)"
            )
    for n, p in zip(names, out):
        if not isinstance(p, ActuatorParams):
            raise TypeError(f"params for joint {n!r} is not an ActuatorParams: {p!r}")
    return out
