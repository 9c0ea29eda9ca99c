"""Tests of bench/mujoco_compare.py: the SEA-equivalent MuJoCo model and a --quick comparison.

    target/venv/bin/python -m pytest bench -q

No timing is asserted: the numbers depend on the machine. The model checks need mujoco and the
sea_joint package (for the actuator table, as examples/mujoco does); the comparison needs the
arm-sim binary (ARM_SIM, or target/release/arm-sim, which the script builds with cargo when it
is missing; `scripts/test-all` builds it first).
"""

import json
import math
import os
import stat
import subprocess
import sys
import tomllib
from pathlib import Path

import pytest

import mujoco
import numpy as np
import sea_joint

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
if str(HERE) not in sys.path:
    sys.path.insert(0, str(HERE))

import mujoco_compare as mc  # noqa: E402

NAMES = ["shoulder_pitch", "shoulder_roll", "elbow_yaw", "elbow_pitch", "wrist_pitch", "wrist_roll"]


@pytest.fixture(scope="module")
def built():
    """(scenario, SEA parameters, jobs), each job rolled out once."""
    scenario, sea, jobs = mc.build_jobs()
    for job in jobs.values():
        job.run()
    return scenario, sea, jobs


def test_sea_parameters_are_the_presets():
    preset = sea_joint.ActuatorParams.preset("williamson1995")
    table = tomllib.loads(preset.to_toml())
    sea = mc.sea_equivalent(NAMES, mc.strike.load_scenario())
    assert list(sea) == NAMES
    for n, s in sea.items():
        assert s["preset"] == "williamson1995"
        assert s["armature_kg_m2"] == preset.reflected_inertia_kg_m2
        assert s["damping_nm_s_per_rad"] == table["friction"]["viscous_nm_s_per_rad"]
        assert s["stiffness_nm_per_rad"] == 0.5 * (
            preset.spring_stiffness_positive_nm_per_rad + preset.spring_stiffness_negative_nm_per_rad
        )
    # The numbers issue 12 quotes for the previous measurement.
    s = sea["shoulder_pitch"]
    assert s["armature_kg_m2"] == pytest.approx(0.03, abs=5e-4)
    assert s["damping_nm_s_per_rad"] == pytest.approx(0.237, abs=5e-4)
    assert s["stiffness_nm_per_rad"] == pytest.approx(45.65, abs=1e-9)
    # The table's position-loop gains reach the servos (shoulder: the series-corrected kp).
    assert s["kp_nm_per_rad"] == 17.7 and s["kd_nm_s_per_rad"] == 1.65
    kp, kv = mc.rotor_gains(s)
    assert kp * s["stiffness_nm_per_rad"] / (kp + s["stiffness_nm_per_rad"]) == pytest.approx(17.7)
    assert kv == 1.65


def test_sea_model_structure(built):
    _, sea, jobs = built
    m = jobs["sea"].model
    assert m.opt.integrator == mujoco.mjtIntegrator.mjINT_IMPLICITFAST
    assert m.opt.timestep == 0.001
    assert m.njnt == 12 and m.nu == 6 and m.ntendon == 6
    d = mujoco.MjData(m)
    mujoco.mj_forward(m, d)
    for n in NAMES:
        link, rotor = m.joint(n), m.joint(f"{n}_rotor")
        s = sea[n]
        # The arm's hinge is free of SEA terms; the rotor carries them.
        assert m.dof_armature[link.dofadr[0]] == 0.0 and m.dof_damping[link.dofadr[0]] == 0.0
        assert m.dof_armature[rotor.dofadr[0]] == s["armature_kg_m2"]
        assert m.dof_damping[rotor.dofadr[0]] == s["damping_nm_s_per_rad"]
        # The rotor turns about the arm joint's axis, on the arm joint's parent body.
        assert np.allclose(d.xaxis[link.id], d.xaxis[rotor.id]) and np.allclose(d.xanchor[link.id], d.xanchor[rotor.id])
        assert m.body_parentid[m.jnt_bodyid[rotor.id]] == m.body_parentid[m.jnt_bodyid[link.id]]
        # The spring: the fixed tendon q_link − q_rotor with the preset's (mean) spring stiffness.
        t = m.tendon(f"{n}_spring")
        assert m.tendon_stiffness[t.id] == s["stiffness_nm_per_rad"]
        assert m.tendon_lengthspring[t.id][0] == 0.0 and m.tendon_lengthspring[t.id][1] == 0.0
        adr, num = m.tendon_adr[t.id], m.tendon_num[t.id]
        wraps = {int(m.wrap_objid[i]): float(m.wrap_prm[i]) for i in range(adr, adr + num)}
        assert wraps == {link.id: 1.0, rotor.id: -1.0}
        # The servo drives the rotor.
        a = m.actuator(f"{n}_servo")
        assert m.actuator_trnid[a.id][0] == rotor.id
        assert m.actuator_forcerange[a.id][1] == s["max_torque_nm"]
    plain = jobs["plain"].model
    assert plain.njnt == 6 and plain.nu == 6 and plain.ntendon == 0
    assert plain.opt.integrator == mujoco.mjtIntegrator.mjINT_IMPLICITFAST


def test_initial_state_holds_the_pose_against_gravity(built):
    """The springs start pre-twisted by the gravity torque: before the move (0.5 s) the arm stays
    where it started."""
    _, sea, jobs = built
    for job in jobs.values():
        m = job.model
        q = job.state[0, :, 1 : 1 + m.nq]
        for n in NAMES:
            adr = m.joint(n).qposadr[0]
            assert abs(q[499, adr] - job.state0[1 + adr]) < 2e-3, (job.name, n)
    job = jobs["sea"]
    m = job.model
    twist = job.state0[1 + m.joint("shoulder_pitch_rotor").qposadr[0]] - 0.4
    # The shoulder carries about 1.4 N·m at 0.4 rad (test_examples.py): twist = τ/k.
    assert twist * sea["shoulder_pitch"]["stiffness_nm_per_rad"] == pytest.approx(1.4, abs=0.1)


@pytest.mark.parametrize("kind", ["sea", "plain"])
def test_rollout_strikes_the_plate(built, kind):
    _, sea, jobs = built
    c = jobs[kind].check()
    assert c["finite"]
    m = c["contact"]
    # The hand reaches the plate during the swing (arm-sim: 0.853 s) and presses on it after.
    assert m["first_contact_s"] is not None and 0.8 < m["first_contact_s"] < 0.9, m
    assert m["peak_force_n"] > 0.0 and m["impulse_ns"] > 0.0, m
    assert 1.0 < m["final_force_n"] < 5.0, m
    assert c["final_angle_rad"]["shoulder_pitch"] < -0.1
    if kind == "sea":
        for n in NAMES:
            assert c["peak_spring_twist_rad"][n] < 0.129, (n, c["peak_spring_twist_rad"])
        assert c["peak_spring_twist_rad"]["shoulder_pitch"] > 0.03  # gravity and the strike


def test_rollout_matches_mj_step(built):
    """The timed path (rollout) is plain MuJoCo stepping: the same first 200 steps by mj_step."""
    _, _, jobs = built
    job = jobs["sea"]
    m = job.model
    d = mujoco.MjData(m)
    mujoco.mj_setState(m, d, job.state0, mujoco.mjtState.mjSTATE_FULLPHYSICS)
    for i in range(200):
        d.ctrl[:] = job.ctrl[i]
        mujoco.mj_step(m, d)
    assert np.allclose(d.qpos, job.state[0, 199, 1 : 1 + m.nq], atol=1e-9)


FAKE_BENCH = {
    "scenario": "strike_aluminium",
    "steps": 3000,
    "dt_s": 0.001,
    "substeps": 2,
    "repeat": 1,
    "cases": [
        {"case": "runner's own overhead", "step_us": 1.0},
        {"case": "runner (SEAs, metrics, something new)", "step_us": 50.0},
        {"case": "physics step without SEAs", "step_us": 30.0},
        {"case": "physics step with SEAs", "step_us": 40.0},
        {"case": "  of which the SEA drive", "step_us": 8.0},
    ],
}


def test_case_selection_by_name():
    """The runner and physics-step cases by name, in today's bench JSON and with the parts a
    finer breakdown may add (a trimmed "physics step", "runner's own overhead")."""
    assert mc.runner_case(FAKE_BENCH)["step_us"] == 50.0
    assert mc.physics_case(FAKE_BENCH)["step_us"] == 40.0
    finer = {"cases": [
        {"case": "runner (SEAs, timeline, metrics)", "step_us": 45.0},
        {"case": "physics step", "step_us": 41.0},
        {"case": "SEA drive (6 joints + coupling)", "step_us": 5.0},
        {"case": "runner's own overhead", "step_us": 4.0},
        {"case": "physics step without SEAs", "step_us": 28.0},
    ]}
    assert mc.runner_case(finer)["step_us"] == 45.0
    assert mc.physics_case(finer)["step_us"] == 41.0
    assert mc.arm_sim_case(finer, "physics step without SEAs")["step_us"] == 28.0
    assert mc.runner_case({"cases": [{"case": "runner's own overhead"}]}) is None


def test_compare_picks_the_runner_case_and_passes_substeps(tmp_path):
    """A stand-in for arm-sim: the comparison takes the case starting with "runner" wherever it
    is, the medians over rounds, and passes --substeps through."""
    fake = tmp_path / "arm-sim"
    argv_log = tmp_path / "argv"
    fake.write_text(
        "#!/usr/bin/env bash\n"
        f'echo "$@" >> {argv_log}\n'
        f"cat <<'EOF'\n{json.dumps(FAKE_BENCH)}\nEOF\n"
    )
    fake.chmod(fake.stat().st_mode | stat.S_IXUSR)
    res = mc.compare(rounds=2, repeat=1, substeps=2, arm_sim=fake, cpu=None)
    a = res["arm_sim"]
    assert a["runner_case"] == "runner (SEAs, metrics, something new)"
    assert a["runner_step_us"] == 50.0 and a["physics_step_us"] == 40.0
    assert a["physics_without_seas_step_us"] == 30.0
    assert res["ratio_runner_over_mujoco_sea"] == pytest.approx(50.0 / res["mujoco_sea_step_us"])
    calls = argv_log.read_text().splitlines()
    assert len(calls) == 2  # one per round
    assert all(c.startswith("bench --json --repeat 1 --substeps 2 ") for c in calls), calls
    assert res["mujoco_sea_step_us"] > 0 and len(res["mujoco_sea_rounds_us"]) == 2


def test_quick_comparison_with_arm_sim(tmp_path):
    """`--quick --json` end to end, with the real arm-sim (built if missing) and --substeps 1."""
    binary = os.environ.get("ARM_SIM", str(mc.ARM_SIM))
    out = subprocess.run(
        [sys.executable, str(HERE / "mujoco_compare.py"), "--quick", "--json", "--substeps", "1", "--arm-sim", binary],
        cwd=tmp_path, check=True, capture_output=True, text=True,
    ).stdout
    res = json.loads(out)
    assert res["rounds"] == 1 and res["repeat"] == 1
    a = res["arm_sim"]
    assert a["substeps"] == 1 and a["steps"] == 3000
    assert a["runner_case"].startswith("runner")
    for k in ("runner_step_us", "physics_step_us", "physics_without_seas_step_us"):
        assert math.isfinite(a[k]) and a[k] > 0, (k, a)
    assert math.isfinite(res["ratio_runner_over_mujoco_sea"]) and res["ratio_runner_over_mujoco_sea"] > 0
    for k in ("sea", "plain"):
        assert res["checks"][k]["finite"] and res["checks"][k]["contact"]["peak_force_n"] > 0
    assert res["sea_params"]["wrist_roll"]["stiffness_nm_per_rad"] == 45.65
