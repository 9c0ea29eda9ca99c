"""The native MuJoCo actuator plugin ``sea_joint.sea`` (crates/sea-joint-mujoco).

Tolerances: every comparison between two runs is exact (``np.array_equal`` on float64, i.e. bit
for bit, NaN never expected): the plugin state holds the whole joint, the C ABI's steps are
deterministic, and both sides do the same floating-point operations in the same order
(docs/mujoco-plugin.md says why the plugin's torques equal SeaActuators'). The one tolerance is
the energy test's 1e-6 relative drift over 10 s, the issue's bound: the coupled step conserves
energy to round-off (SeaActuators' loop on the same hinge drifts 2.5e-10, test_mujoco.py), so
1e-6 fails on any coupling error (the naive loop loses 37 %) while leaving room for round-off.

The library must have been built (``scripts/test-all`` does it) and is found through
``$SEA_JOINT_MUJOCO_PLUGIN`` or else the workspace's ``target/release``; a missing library fails.
"""

import os
from pathlib import Path

import numpy as np
import pytest

import sea_joint as sj

import mujoco  # noqa: E402
import mujoco.rollout  # noqa: E402
from sea_joint import mujoco as sjm  # noqa: E402

ROOT = Path(__file__).resolve().parents[3]
os.environ.setdefault(sjm.PLUGIN_ENV, str(ROOT / "target" / "release" / "libsea_joint_mujoco.so"))
sjm.load_plugin()

INERTIA = 0.05
FULL = mujoco.mjtState.mjSTATE_FULLPHYSICS


def chain_xml(config="", actuators=True, extra_actuator="", integrator="Euler", joint_extra="",
              gravity="0 0 -9.81", floor=True):
    """Two hinged links under gravity (falling onto a floor when `floor`), both driven by one
    sea_joint.sea instance; without `actuators`, the same model with no actuator (for
    SeaActuators)."""
    ext = f"""
  <extension><plugin plugin="sea_joint.sea"><instance name="seas">{config}</instance></plugin></extension>"""
    act = f"""
  <actuator>
    <plugin name="a_shoulder" plugin="sea_joint.sea" instance="seas" joint="shoulder" {extra_actuator}/>
    <plugin name="a_elbow" plugin="sea_joint.sea" instance="seas" joint="elbow"/>
  </actuator>"""
    floor_geom = '<geom name="floor" type="plane" size="2 2 0.1" pos="0 0 -0.45"/>' if floor else ""
    return f"""
<mujoco>
  <option timestep="0.001" integrator="{integrator}" gravity="{gravity}"/>{ext if actuators else ""}
  <worldbody>
    {floor_geom}
    <body name="upper" pos="0 0 0">
      <joint name="shoulder" type="hinge" axis="0 1 0" {joint_extra}/>
      <geom type="capsule" fromto="0 0 0 0.25 0 0" size="0.02" mass="0.8"/>
      <body name="fore" pos="0.25 0 0">
        <joint name="elbow" type="hinge" axis="0 1 0"/>
        <geom type="capsule" fromto="0 0 0 0.25 0 0" size="0.02" mass="0.5"/>
      </body>
    </body>
  </worldbody>{act if actuators else ""}
</mujoco>"""


def hinge_xml(config):
    return f"""
<mujoco>
  <option timestep="0.001" integrator="Euler" gravity="0 0 0"/>
  <extension><plugin plugin="sea_joint.sea"><instance name="sea">{config}</instance></plugin></extension>
  <worldbody>
    <body name="link">
      <joint name="hinge" type="hinge" axis="0 0 1" armature="0" damping="0" frictionloss="0"/>
      <inertial pos="0 0 0" mass="1" diaginertia="{INERTIA} {INERTIA} {INERTIA}"/>
    </body>
  </worldbody>
  <actuator><plugin name="sea" plugin="sea_joint.sea" instance="sea" joint="hinge"/></actuator>
</mujoco>"""


def controls(steps, nu, seed=0):
    """A torque (or target) schedule: piecewise constant, changed every 50 steps."""
    rng = np.random.default_rng(seed)
    levels = rng.uniform(-1.5, 1.5, size=(steps // 50 + 1, nu))
    return np.repeat(levels, 50, axis=0)[:steps]


def run(model, data, ctrl):
    """Steps with ctrl[i] before step i; returns (qpos, qvel, actuator_force) after each step."""
    out = []
    for u in ctrl:
        data.ctrl[:] = u
        mujoco.mj_step(model, data)
        out.append(np.concatenate([data.qpos, data.qvel, data.actuator_force]))
    return np.array(out)


def get_state(model, data, spec=FULL):
    s = np.empty(mujoco.mj_stateSize(model, spec))
    mujoco.mj_getState(model, data, s, spec)
    return s


def test_loads_runs_and_moves_under_its_torque():
    m = mujoco.MjModel.from_xml_string(chain_xml('<config key="seed" value="3"/>'))
    d = mujoco.MjData(m)
    assert m.nu == 2 and m.nplugin == 1
    # Header (2) + torques (2) + committed and pending states (2 x 2 x STATE_LEN).
    assert m.npluginstate == 2 + 2 + 4 * sj.STATE_LEN
    hist = run(m, d, controls(2000, 2))
    f = hist[:, 4:6]
    assert np.all(np.isfinite(hist))
    assert np.max(np.abs(f)) > 0.1  # the SEA does push
    assert np.array_equal(d.actuator_force, d.plugin_state[2:4])
    assert d.plugin_state[0] == 0 and d.plugin_state[1] == 1  # committed, placed


def test_torques_equal_sea_actuators_bit_for_bit():
    """Same model (less the plugin actuators), same preset and seed, same commands: the plugin's
    torques, and so the whole trajectory, equal the Python SeaActuators loop's, floor contacts
    included."""
    for command, make in (("torque", sj.Torque), ("position", lambda u: sj.Position(u, 0.0, 0.0))):
        cfg = f'<config key="seed" value="11"/><config key="command" value="{command}"/>'
        mp = mujoco.MjModel.from_xml_string(chain_xml(cfg))
        dp = mujoco.MjData(mp)
        mq = mujoco.MjModel.from_xml_string(chain_xml(actuators=False))
        dq = mujoco.MjData(mq)
        seas = sjm.SeaActuators(mq, ["shoulder", "elbow"], sj.ActuatorParams.preset("williamson1995"), seed=11)
        for d in (dp, dq):
            d.qpos[:] = [0.3, -0.4]
        seas.reset(dq)
        ctrl = controls(3000, 2, seed=5)
        contacts = 0
        for i, u in enumerate(ctrl):
            dp.ctrl[:] = u
            mujoco.mj_step(mp, dp)
            seas.set_command("shoulder", make(float(u[0])))
            seas.set_command("elbow", make(float(u[1])))
            tau = seas.step(dq)
            mujoco.mj_step(mq, dq)
            contacts += dq.ncon > 0
            assert np.array_equal(dp.actuator_force, tau), (command, i, dp.actuator_force, tau)
            assert np.array_equal(dp.qpos, dq.qpos) and np.array_equal(dp.qvel, dq.qvel), (command, i)
        assert contacts > 100, f"{command}: the arm should hit the floor ({contacts} contact steps)"


@pytest.mark.parametrize(
    "floor, spec",
    # Without contacts mjSTATE_FULLPHYSICS is the whole state. With contacts the constraint
    # solver also starts from qacc_warmstart, which FULLPHYSICS leaves out: MuJoCo without any
    # plugin replays the same floor model only to ~4e-16 from FULLPHYSICS alone, and exactly with
    # mjSTATE_WARMSTART added; so does the plugin.
    [(False, FULL), (True, FULL | mujoco.mjtState.mjSTATE_WARMSTART)],
)
def test_state_replay_bit_for_bit(floor, spec):
    m = mujoco.MjModel.from_xml_string(chain_xml('<config key="seed" value="7"/>', floor=floor))
    d = mujoco.MjData(m)
    ctrl = controls(1500, 2, seed=1)
    run(m, d, ctrl[:500])
    mujoco.mj_forward(m, d)  # a compute without advance: leaves a pending step in the state
    s = get_state(m, d, spec)
    first = run(m, d, ctrl[500:])
    # Replay on the same data, and on a fresh one.
    mujoco.mj_setState(m, d, s, spec)
    again = run(m, d, ctrl[500:])
    d2 = mujoco.MjData(m)
    mujoco.mj_setState(m, d2, s, spec)
    fresh = run(m, d2, ctrl[500:])
    assert np.array_equal(first, again)
    assert np.array_equal(first, fresh)


def test_compute_does_not_advance():
    """MuJoCo may evaluate the plugin more than once per step: extra mj_forward calls change
    nothing."""
    m = mujoco.MjModel.from_xml_string(chain_xml('<config key="seed" value="2"/>'))
    a, b = mujoco.MjData(m), mujoco.MjData(m)
    ctrl = controls(800, 2, seed=3)
    for u in ctrl:
        a.ctrl[:] = u
        b.ctrl[:] = u
        for _ in range(3):
            mujoco.mj_forward(m, b)
        mujoco.mj_step(m, a)
        mujoco.mj_step(m, b)
        assert np.array_equal(a.qpos, b.qpos) and np.array_equal(a.plugin_state, b.plugin_state)


def test_reset_restarts_the_joints():
    m = mujoco.MjModel.from_xml_string(chain_xml())
    d = mujoco.MjData(m)
    ctrl = controls(600, 2, seed=4)
    first = run(m, d, ctrl)
    mujoco.mj_resetData(m, d)
    assert np.all(d.plugin_state == 0)
    assert np.array_equal(first, run(m, d, ctrl))


def test_rollout_two_threads_equals_sequential():
    m = mujoco.MjModel.from_xml_string(chain_xml('<config key="seed" value="5"/>'))
    nbatch, nstep = 4, 400
    d = mujoco.MjData(m)
    states = []
    for b in range(nbatch):
        mujoco.mj_resetData(m, d)
        d.qpos[:] = [0.2 * b, -0.1 * b]
        run(m, d, controls(50 * (b + 1), 2, seed=b))  # different joint states in each
        states.append(get_state(m, d))
    initial = np.array(states)
    ctrl = np.stack([controls(nstep, 2, seed=10 + b) for b in range(nbatch)])
    state, _ = mujoco.rollout.rollout(m, [mujoco.MjData(m), mujoco.MjData(m)], initial, ctrl)
    for b in range(nbatch):
        mujoco.mj_setState(m, d, initial[b], FULL)
        for t in range(nstep):
            d.ctrl[:] = ctrl[b, t]
            mujoco.mj_step(m, d)
            assert np.array_equal(get_state(m, d), state[b, t]), (b, t)


def test_lossless_passive_hinge_keeps_energy():
    """A lossless, passive plugin SEA on a free 0.05 kg·m² hinge, the link at 2 rad/s, the motor
    at rest, the spring relaxed: link kinetic energy plus the joint's stored energy (read from
    plugin_state) stays within 1e-6 of 0.1 J over 10 s, while the pair trades it back and forth."""
    m = mujoco.MjModel.from_xml_string(
        hinge_xml('<config key="lossless" value="true"/><config key="passive" value="true"/>')
    )
    d = mujoco.MjData(m)
    d.qvel[0] = 2.0
    dt = m.opt.timestep
    params = sj.ActuatorParams.preset("williamson1995").without_losses().passive()
    probe = sj.SeaJoint(params, seed=0)
    L = sj.STATE_LEN
    committed = slice(3, 3 + L)  # header 2, 1 torque, then joint 0's committed state
    # The joint's whole state is plugin_state: place it by hand (motor at rest, where the
    # automatic placement would move it with the link), at the shifted angle q - dt*qd/2 the
    # coupled step shows it, and mark it placed.
    probe.reset(load_angle_rad=-0.5 * dt * 2.0, load_velocity_rad_s=2.0, deflection_rad=0.0,
                motor_velocity_rad_s=0.0)
    d.plugin_state[committed] = probe.get_state()
    d.plugin_state[1] = 1.0
    e0 = 0.5 * INERTIA * 2.0**2 + probe.stored_energy_j
    assert e0 == pytest.approx(0.1, rel=1e-12)
    worst, most_in_sea = 0.0, 0.0
    for _ in range(10_000):
        mujoco.mj_step(m, d)
        probe.set_state(d.plugin_state[committed])
        e = 0.5 * INERTIA * d.qvel[0] ** 2 + probe.stored_energy_j
        worst = max(worst, abs(e - e0) / e0)
        most_in_sea = max(most_in_sea, probe.stored_energy_j)
    assert worst < 1e-6, worst
    assert most_in_sea > 0.02, most_in_sea  # the energy does go through the spring and motor
    assert probe.time_s == pytest.approx(10.0, abs=1e-9)


def test_copy_data_is_independent():
    m = mujoco.MjModel.from_xml_string(chain_xml())
    d = mujoco.MjData(m)
    run(m, d, controls(300, 2))
    c = mujoco.MjData(m)
    mujoco.mj_copyData(c, m, d)
    ctrl = controls(300, 2, seed=9)
    assert np.array_equal(run(m, d, ctrl), run(m, c, ctrl))


@pytest.mark.parametrize(
    "config, needle",
    [
        ('<config key="preset" value="nope"/>', "attribute 'preset' = 'nope'"),
        ('<config key="preset" value="williamson1995"/><config key="toml" value="x.toml"/>', "'preset' or 'toml'"),
        ('<config key="toml" value="/no/such/actuator.toml"/>', "attribute 'toml'"),
        ('<config key="seed" value="-1"/>', "attribute 'seed' = '-1'"),
        ('<config key="seed" value="7x"/>', "attribute 'seed' = '7x'"),
        ('<config key="command" value="velocity"/>', "attribute 'command' = 'velocity'"),
        ('<config key="gear_ratio" value="-3"/>', "attribute 'gear_ratio' = '-3'"),
        ('<config key="spring_stiffness_nm_per_rad" value="abc"/>', "attribute 'spring_stiffness_nm_per_rad'"),
        ('<config key="current_limit_a" value="0"/>', "attribute 'current_limit_a' = '0'"),
        ('<config key="set" value="spring.stiffnes=3"/>', "no parameter 'spring.stiffnes'"),
        ('<config key="set" value="spring.yield_angle_rad=-1"/>', "spring.yield_angle_rad"),
        ('<config key="set" value="gearbox.ratio=&quot;big&quot;"/>', "takes a float, not a string"),
        ('<config key="lossless" value="yes"/>', "attribute 'lossless' = 'yes'"),
        ('<config key="bogus" value="1"/>', "bogus"),
    ],
)
def test_bad_config_is_a_compile_error_naming_the_attribute(config, needle):
    with pytest.raises(ValueError) as e:
        mujoco.MjModel.from_xml_string(chain_xml(config))
    assert needle in str(e.value)


@pytest.mark.parametrize(
    "kwargs, needle",
    [
        (dict(integrator="RK4"), "Euler integrator"),
        (dict(extra_actuator='gear="2"'), "actuator 'a_shoulder': attribute 'gear' must be 1"),
        (dict(extra_actuator='forcelimited="true" forcerange="-1 1"'), "'forcerange'"),
        (dict(joint_extra='damping="0.1"'), "damping"),
    ],
)
def test_bad_model_is_a_compile_error(kwargs, needle):
    with pytest.raises(ValueError) as e:
        mujoco.MjModel.from_xml_string(chain_xml(**kwargs))
    assert needle in str(e.value)


def test_overrides_reach_the_joint():
    """gear_ratio, the spring stiffness and `set` change the parameters the plugin's joints get:
    the state of a joint with other parameters is refused by a probe of the preset's."""
    m = mujoco.MjModel.from_xml_string(chain_xml(
        '<config key="gear_ratio" value="100"/><config key="set" value="controller.position.kp_nm_per_rad = 35"/>'
    ))
    d = mujoco.MjData(m)
    mujoco.mj_step(m, d)
    state = d.plugin_state[4 : 4 + sj.STATE_LEN]
    with pytest.raises(sj.SeaError):
        sj.SeaJoint(sj.ActuatorParams.preset("williamson1995")).set_state(state)
    t = sj.ActuatorParams.preset("williamson1995").to_toml()
    t = t.replace("ratio = 66.0", "ratio = 100.0").replace("kp_nm_per_rad = 20.0", "kp_nm_per_rad = 35.0")
    sj.SeaJoint(sj.ActuatorParams.from_toml(t)).set_state(state)  # accepted


def test_load_plugin_is_idempotent_and_path_is_found():
    assert Path(sjm.plugin_path()).is_file()
    assert sjm.load_plugin() == sjm.load_plugin()
    assert mujoco.__version__ == sjm.MUJOCO_VERSION


def test_step1_step2_equals_step():
    m = mujoco.MjModel.from_xml_string(chain_xml('<config key="seed" value="4"/>'))
    a, b = mujoco.MjData(m), mujoco.MjData(m)
    for u in controls(500, 2, seed=8):
        a.ctrl[:] = u
        mujoco.mj_step(m, a)
        mujoco.mj_step1(m, b)
        b.ctrl[:] = u
        mujoco.mj_step2(m, b)
        assert np.array_equal(a.qpos, b.qpos) and np.array_equal(a.plugin_state, b.plugin_state)


def test_toml_attribute_reads_an_actuator_file(tmp_path):
    """The preset written to a file and named by `toml` gives the preset's run, bit for bit."""
    path = tmp_path / "actuator.toml"
    path.write_text(sj.ActuatorParams.preset("williamson1995").to_toml())
    ctrl = controls(400, 2, seed=6)
    runs = []
    for cfg in ('<config key="preset" value="williamson1995"/>', f'<config key="toml" value="{path}"/>'):
        m = mujoco.MjModel.from_xml_string(chain_xml(cfg))
        runs.append(run(m, mujoco.MjData(m), ctrl))
    assert np.array_equal(runs[0], runs[1])


def test_one_instance_per_actuator_runs_and_replays():
    """Inline configs make one instance per actuator (each its own coupled step)."""
    xml = chain_xml(actuators=False).replace("</mujoco>", """
  <extension><plugin plugin="sea_joint.sea"/></extension>
  <actuator>
    <plugin plugin="sea_joint.sea" joint="shoulder"><config key="seed" value="1"/></plugin>
    <plugin plugin="sea_joint.sea" joint="elbow"><config key="command" value="position"/></plugin>
  </actuator>
</mujoco>""")
    m = mujoco.MjModel.from_xml_string(xml)
    assert m.nplugin == 2
    d = mujoco.MjData(m)
    ctrl = controls(600, 2, seed=2)
    run(m, d, ctrl[:300])
    s = get_state(m, d, FULL | mujoco.mjtState.mjSTATE_WARMSTART)
    first = run(m, d, ctrl[300:])
    mujoco.mj_setState(m, d, s, FULL | mujoco.mjtState.mjSTATE_WARMSTART)
    assert np.array_equal(first, run(m, d, ctrl[300:]))
    assert np.all(np.isfinite(first))


def test_non_finite_ctrl_is_zero_not_a_crash():
    """MuJoCo warns about a NaN ctrl and zeroes its own actuators' controls; the plugin takes
    it as 0 too."""
    m = mujoco.MjModel.from_xml_string(chain_xml())
    a, b = mujoco.MjData(m), mujoco.MjData(m)
    a.ctrl[:] = [np.nan, 0.0]
    b.ctrl[:] = [0.0, 0.0]
    mujoco.mj_step(m, a)
    mujoco.mj_step(m, b)
    assert np.array_equal(a.actuator_force, b.actuator_force)
    assert np.array_equal(a.qpos, b.qpos)


def test_slide_joint_is_refused():
    xml = chain_xml().replace('<joint name="elbow" type="hinge"', '<joint name="elbow" type="slide"')
    with pytest.raises(ValueError, match="actuator 'a_elbow' must act on a hinge joint"):
        mujoco.MjModel.from_xml_string(xml)


def test_finite_difference_derivatives_leave_the_state_alone():
    """mjd_transitionFD steps perturbed copies of the state (plugin_state included) and restores
    it: the plugin's state and the following steps are as without it. (B, the ctrl derivative,
    is zero at a 1e-6 perturbation: the torque command goes through the 8-bit current command
    and acts on the load only through the spring, so it is not asserted.)"""
    m = mujoco.MjModel.from_xml_string(chain_xml('<config key="seed" value="3"/>', floor=False))
    a, b = mujoco.MjData(m), mujoco.MjData(m)
    ctrl = controls(200, 2, seed=12)
    run(m, a, ctrl)
    run(m, b, ctrl)
    before = a.plugin_state.copy()
    A = np.zeros((2 * m.nv + m.na, 2 * m.nv + m.na))
    B = np.zeros((2 * m.nv + m.na, m.nu))
    mujoco.mjd_transitionFD(m, a, 1e-6, 1, A, B, None, None)
    assert np.array_equal(a.plugin_state, before)
    assert np.all(np.isfinite(A)) and np.all(np.isfinite(B))
    assert np.any(A[m.nv :, : m.nv] != 0)  # d(qvel')/d(qpos): gravity and the SEA springs
    assert np.array_equal(run(m, a, ctrl[:50]), run(m, b, ctrl[:50]))


def test_two_instances_keep_each_others_torques():
    """With two instances, the second's nested pass (every SEA at zero) must not wipe the torque
    the first has just written: every SEA's actuator_force is its instance's torque, and it
    reaches qfrc_actuator."""
    xml = chain_xml(actuators=False).replace("</mujoco>", """
  <extension><plugin plugin="sea_joint.sea"><instance name="one"/><instance name="two"/></plugin></extension>
  <actuator>
    <plugin name="s" plugin="sea_joint.sea" instance="one" joint="shoulder"/>
    <plugin name="e" plugin="sea_joint.sea" instance="two" joint="elbow"/>
  </actuator>
</mujoco>""")
    m = mujoco.MjModel.from_xml_string(xml)
    d = mujoco.MjData(m)
    nonzero = 0
    for u in controls(300, 2, seed=13):
        d.ctrl[:] = u
        mujoco.mj_step(m, d)
        for a in range(2):
            adr = m.plugin_stateadr[m.actuator_plugin[a]]
            assert d.actuator_force[a] == d.plugin_state[adr + 2]
        assert np.array_equal(d.qfrc_actuator, d.actuator_force)  # gear 1, one DOF each
        nonzero += bool(np.all(d.actuator_force != 0))
    assert nonzero > 200


def test_other_actuators_count_as_other_forces_bit_for_bit():
    """A MuJoCo motor on the elbow beside a plugin SEA on the shoulder: the same as SeaActuators
    on the shoulder of the model with the same motor (the motor's force is one of the 'other
    forces' of the coupled step, and ctrl is addressed by actuator_ctrladr)."""
    motor = '<motor name="m_elbow" joint="elbow" gear="1"/>'
    plug = chain_xml(actuators=False).replace("</mujoco>", f"""
  <extension><plugin plugin="sea_joint.sea"><instance name="seas"><config key="seed" value="9"/></instance></plugin></extension>
  <actuator>{motor}<plugin name="s" plugin="sea_joint.sea" instance="seas" joint="shoulder"/></actuator>
</mujoco>""")
    bare = chain_xml(actuators=False).replace("</mujoco>", f"<actuator>{motor}</actuator></mujoco>")
    mp, mq = mujoco.MjModel.from_xml_string(plug), mujoco.MjModel.from_xml_string(bare)
    dp, dq = mujoco.MjData(mp), mujoco.MjData(mq)
    seas = sjm.SeaActuators(mq, ["shoulder"], sj.ActuatorParams.preset("williamson1995"), seed=9)
    seas.reset(dq)
    for u in controls(1500, 2, seed=14):
        dp.ctrl[:] = [0.3 * u[1], u[0]]  # motor, SEA
        dq.ctrl[:] = [0.3 * u[1]]
        seas.set_command("shoulder", sj.Torque(float(u[0])))
        mujoco.mj_step(mp, dp)
        tau = seas.step(dq)
        mujoco.mj_step(mq, dq)
        assert dp.actuator_force[1] == tau[0]
        assert np.array_equal(dp.qpos, dq.qpos) and np.array_equal(dp.qvel, dq.qvel)


def test_a_second_copy_of_the_library_loads(tmp_path):
    """Another copy of the library (another build) finds the plugin registered and uses it."""
    copy = tmp_path / "libsea_joint_mujoco_copy.so"
    copy.write_bytes(Path(sjm.plugin_path()).read_bytes())
    mujoco.mj_loadPluginLibrary(str(copy))
    m = mujoco.MjModel.from_xml_string(chain_xml())
    d = mujoco.MjData(m)
    mujoco.mj_step(m, d)
    assert np.all(np.isfinite(d.actuator_force))
