"""SEA joints on MuJoCo hinges: the coupled loop keeps the energy, the naive one does not."""

import numpy as np
import pytest

import sea_joint as sj

import mujoco  # noqa: E402  (a missing mujoco fails, not skips: scripts/test-all installs it)
from sea_joint.mujoco import SeaActuators  # noqa: E402

INERTIA = 0.05
HINGE = f"""
<mujoco>
  <option timestep="0.001" integrator="{{integrator}}" gravity="0 0 0"/>
  <worldbody>
    <body name="link">
      <joint name="hinge" type="hinge" axis="0 0 1" armature="0" damping="0" frictionloss="0"/>
      <inertial pos="0 0 0" mass="1" diaginertia="{INERTIA} {INERTIA} {INERTIA}"/>
    </body>
    <body name="ball" pos="1 0 0">
      <freejoint name="free"/>
      <geom type="sphere" size="0.1" contype="0" conaffinity="0"/>
    </body>
    <body name="slider" pos="0 1 0">
      <joint name="slide" type="slide" axis="1 0 0"/>
      <geom type="box" size="0.1 0.1 0.1" contype="0" conaffinity="0"/>
    </body>
  </worldbody>
</mujoco>
"""


def model(integrator="Euler"):
    return mujoco.MjModel.from_xml_string(HINGE.format(integrator=integrator))


def lossless():
    # Lossless (no friction, unit gearbox efficiency, no spring losses) with the backlash kept,
    # passive: controller and sensors off on an ideal current drive, so the winding carries no
    # current. (The preset's voltage drive with Off() still lets a current flow through the
    # winding resistance against the back-EMF: 43 % of the energy in 10 s.)
    return sj.ActuatorParams.preset("williamson1995").without_losses().passive()


def test_hinge_inertia_is_what_the_test_assumes():
    m = model()
    d = mujoco.MjData(m)
    mujoco.mj_forward(m, d)
    full = np.zeros((m.nv, m.nv))
    mujoco.mj_fullM(m, d, full)
    dof = m.jnt_dofadr[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, "hinge")]
    assert full[dof, dof] == pytest.approx(INERTIA, rel=1e-12)
    assert np.count_nonzero(full[dof]) == 1  # decoupled from the other bodies
    assert m.dof_armature[dof] == 0 and m.dof_damping[dof] == 0 and m.dof_frictionloss[dof] == 0


def hinge_energy_run(coupled: bool, seconds: float = 10.0):
    m = model()
    d = mujoco.MjData(m)
    dof = m.jnt_dofadr[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, "hinge")]
    qadr = m.jnt_qposadr[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, "hinge")]
    d.qvel[dof] = 2.0
    if coupled:
        seas = SeaActuators(m, ["hinge"], lossless())
        joint = seas.joint("hinge")
    else:
        joint = sj.SeaJoint(lossless())
    joint.reset(load_velocity_rad_s=2.0)  # link at 2 rad/s, motor at rest
    joint.set_command(sj.Off())

    def energy():
        return 0.5 * INERTIA * d.qvel[dof] ** 2 + joint.stored_energy_j

    e0 = energy()
    worst = 0.0
    min_link = np.inf
    dt = m.opt.timestep
    for _ in range(int(round(seconds / dt))):
        if coupled:
            seas.step(d)
        else:
            d.qfrc_applied[dof] = joint.step(dt, d.qpos[qadr], d.qvel[dof])
        mujoco.mj_step(m, d)
        e = energy()
        worst = max(worst, abs(e - e0) / e0)
        min_link = min(min_link, 0.5 * INERTIA * d.qvel[dof] ** 2)
    if coupled:
        assert seas.coupler.unconverged_steps == 0
    return worst, min_link / e0, joint


def test_coupled_loop_keeps_the_energy_for_10_s():
    worst, min_link, joint = hinge_energy_run(coupled=True)
    print(f"coupled: worst relative energy error over 10 s = {worst:.3e}")
    assert worst < 1e-6, worst
    # The energy really sloshes between link and spring, through the backlash band.
    assert min_link < 0.1
    assert joint.stats["peak_spring_twist_rad"] > 0.01


def test_naive_loop_drifts():
    worst, _, _ = hinge_energy_run(coupled=False)
    print(f"naive: worst relative energy error over 10 s = {worst:.3e}")
    assert worst > 0.01, worst


def test_explicit_coupler_also_drifts():
    m = model()
    d = mujoco.MjData(m)
    d.qvel[0] = 2.0
    seas = SeaActuators(m, ["hinge"], lossless(), coupling="explicit")
    j = seas.joint("hinge")
    j.reset(load_velocity_rad_s=2.0)
    e0 = 0.5 * INERTIA * 4.0 + j.stored_energy_j
    for _ in range(3000):
        seas.step(d)
        mujoco.mj_step(m, d)
    assert abs(0.5 * INERTIA * d.qvel[0] ** 2 + j.stored_energy_j - e0) / e0 > 1e-3


def test_torques_go_to_qfrc_applied_and_other_dofs_are_untouched():
    m = model()
    d = mujoco.MjData(m)
    seas = SeaActuators(m, ["hinge"], sj.ActuatorParams.preset("williamson1995"), seed=3)
    assert seas.joint("hinge").seed == 3
    seas.set_command("hinge", sj.Torque(1.0))
    d.qfrc_applied[:] = 0.25
    seas.external_torque[:] = 0.1
    for _ in range(50):
        tau = seas.step(d)
        mujoco.mj_step(m, d)
    dof = seas.dof_ids[0]
    assert d.qfrc_applied[dof] == pytest.approx(0.1 + tau[0])
    others = np.delete(np.arange(m.nv), dof)
    assert np.all(d.qfrc_applied[others] == 0.25)
    assert abs(tau[0]) > 0.1


def test_refuses_unknown_and_non_hinge_joints():
    m = model()
    p = lossless()
    with pytest.raises(ValueError, match="'nope'"):
        SeaActuators(m, ["hinge", "nope"], p)
    with pytest.raises(ValueError, match="'free'.*hinge"):
        SeaActuators(m, ["free"], p)
    with pytest.raises(ValueError, match="'slide'.*hinge"):
        SeaActuators(m, ["slide"], p)
    with pytest.raises(ValueError, match="twice"):
        SeaActuators(m, ["hinge", "hinge"], p)
    with pytest.raises(TypeError):
        SeaActuators(m, "hinge", p)
    with pytest.raises(ValueError):
        SeaActuators(m, ["hinge"], [p, p])
    s = SeaActuators(m, ["hinge"], {"hinge": p})
    with pytest.raises(ValueError, match="'x'"):
        s.joint("x")


@pytest.mark.parametrize("integrator", ["RK4", "implicit", "implicitfast"])
def test_refuses_other_integrators(integrator):
    with pytest.raises(ValueError, match="Euler"):
        SeaActuators(model(integrator), ["hinge"], lossless())


CHAIN = """
<mujoco>
  <option timestep="0.001" integrator="Euler" gravity="0 0 0"/>
  <worldbody>
    <body name="a">
      <joint name="j1" type="hinge" axis="0 0 1"/>
      <inertial pos="0.2 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
      <body name="b" pos="0.4 0 0">
        <joint name="j2" type="hinge" axis="0 0 1"/>
        <inertial pos="0.15 0 0" mass="0.5" diaginertia="0.005 0.005 0.005"/>
      </body>
    </body>
  </worldbody>
</mujoco>"""


def chain_drift(coupling):
    """Worst relative energy error of a free 2-link chain over 3 s, with two SEAs coupled
    through the off-diagonal M⁻¹ terms (coupling None: the bare chain, no SEAs)."""
    m = mujoco.MjModel.from_xml_string(CHAIN)
    d = mujoco.MjData(m)
    d.qvel[:] = [1.5, -2.0]
    seas = None
    if coupling is not None:
        seas = SeaActuators(m, ["j1", "j2"], lossless(), coupling=coupling)
        seas.reset(d, motor_velocity_rad_s=0.0)
    full = np.zeros((2, 2))

    def energy():
        mujoco.mj_forward(m, d)
        mujoco.mj_fullM(m, d, full)
        return 0.5 * d.qvel @ full @ d.qvel + (seas.stored_energy_j() if seas else 0.0)

    e0 = energy()
    worst = 0.0
    for k in range(3000):
        if seas:
            seas.step(d)
        mujoco.mj_step(m, d)
        if k % 10 == 0:
            worst = max(worst, abs(energy() - e0) / e0)
    if seas:
        assert seas.coupler.unconverged_steps == 0
    return worst


def test_two_hinges_on_one_chain():
    # MuJoCo's Euler step itself does not keep a chain's energy (its mass matrix changes with
    # the configuration): the bare chain drifts ~1e-3. The coupled SEAs add no drift of their
    # own; the explicit loop loses ~17 %.
    bare = chain_drift(None)
    implicit = chain_drift("implicit")
    explicit = chain_drift("explicit")
    print(f"chain: bare {bare:.3e}, implicit {implicit:.3e}, explicit {explicit:.3e}")
    assert implicit < 2.0 * bare, (implicit, bare)
    assert explicit > 20.0 * bare, (explicit, bare)


def pendulum(damping, flag=""):
    return f"""
<mujoco>
  <option timestep="0.001" integrator="Euler" gravity="0 0 -9.81">{flag}</option>
  <worldbody>
    <body name="a">
      <joint name="j1" type="hinge" axis="0 1 0" damping="{damping}"/>
      <inertial pos="0.2 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
      <body name="b" pos="0.4 0 0">
        <joint name="j2" type="hinge" axis="0 1 0" damping="{damping}"/>
        <inertial pos="0.15 0 0" mass="0.5" diaginertia="0.005 0.005 0.005"/>
      </body>
    </body>
  </worldbody>
</mujoco>"""


@pytest.mark.parametrize(
    "damping,flag",
    [(0.0, ""), (0.3, ""), (0.3, '<flag eulerdamp="disable"/>')],
    ids=["gravity", "gravity+implicit-damping", "gravity+damping-eulerdamp-off"],
)
def test_predicted_velocity_is_mujocos(damping, flag):
    # The coupling predicts each DOF's mean velocity over the step from W and dv_other; with a
    # passive lossless joint its model is exact, so the prediction must be MuJoCo's own step:
    # W and dv_other are right (gravity through qacc, DOF damping through Euler's implicit
    # (M + dt·D)⁻¹, or plain M⁻¹ when eulerdamp is off).
    m = mujoco.MjModel.from_xml_string(pendulum(damping, flag))
    d = mujoco.MjData(m)
    seas = SeaActuators(m, ["j1", "j2"], lossless())
    seas.reset(d)
    worst = 0.0
    for _ in range(2000):
        v0 = d.qvel.copy()
        seas.step(d)
        predicted = np.array([o.load_velocity_rad_s for o in seas.coupler.last_outputs])
        mujoco.mj_step(m, d)
        worst = max(worst, float(np.max(np.abs(predicted - 0.5 * (v0 + d.qvel)))))
    assert worst < 1e-9, worst
    assert seas.coupler.unconverged_steps == 0
    assert abs(d.qpos[0]) > 0.5  # it really swung
