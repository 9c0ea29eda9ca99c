#!/usr/bin/env python3
"""Times arm-sim's runner against MuJoCo's native rollout of the SEA-equivalent Cog arm.

    python bench/mujoco_compare.py [--rounds 5] [--repeat 5] [--substeps N] [--arm-sim PATH]
                                   [--cpu 0] [--quick] [--json]

The job is arm-sim's `strike_aluminium` scenario (scenarios/strike_aluminium.toml: 1 ms steps,
3 s, the hand swung down onto an aluminium plate). Three timings of it, interleaved in rounds
in one process tree on one core, each reported as the median over the rounds:

- **MuJoCo, SEA-equivalent**: models/cog_arm.urdf (examples/mujoco/cog_arm.xml, written by
  urdf_to_mjcf.py) made SEA-equivalent the way a MuJoCo user would, with numbers derived from
  each joint's actuator (the actuator table models/cog_arm.actuators.toml on the
  `williamson1995` preset, read by cog_arm_strike.joint_params):
  per arm joint a rotor hinge on the parent body, on the joint's axis, with `armature` = the
  SEA's reflected motor inertia at the joint (N²·J_rotor + J_extra,
  `ActuatorParams.reflected_inertia_kg_m2`) and `damping` = its motor-side viscous friction
  (`friction.viscous_nm_s_per_rad`); a fixed tendon q_link − q_rotor with `stiffness` = the
  series spring's mean stiffness (the two directions' mean, what sea_joint's linear analysis
  uses) and its damping; a position servo on each rotor (`forcerange` = the position loop's
  torque limit) whose gains are the scenario's position-loop gains where sensible (below);
  the plate as cog_arm_strike.build_model adds it; integrator `implicitfast`, timestep = the
  scenario's dt; a contact sensor on the plate (net force), as arm-sim's runner also measures
  the contact. Run with MuJoCo's native `rollout` on the calling thread (one MjData, nthread 0).
- **MuJoCo, plain arm**: the same six hinges without rotors or springs, position servos with
  the table's gains on the joints themselves, the same plate, integrator and sensor.
- **arm-sim**: `arm-sim bench --json --repeat R [--substeps N] SCENARIO` as a child process
  pinned to the same core (`taskset -c CPU`); its case whose name starts with "runner" (the
  whole runner: timeline, gravity compensation, SEAs, metrics), and "physics step without SEAs"
  beside the plain arm where present.

Control: both MuJoCo models get a pre-computed ctrl array that reproduces the scenario's
timeline (cog_arm_strike.JointTimeline) open loop on the planned trajectory: every joint holds
its initial angle, then at 0.5 s shoulder_pitch ramps toward -0.3 rad at 1.5 rad/s. Each
servo's target carries the gravity torque at the planned pose (arm-sim's feed-forward; MuJoCo's
qfrc_bias at zero velocity) and its velocity term: target = q_d + τ_g/k_spring (SEA only: the
spring's twist) + (τ_g + kv·q̇_d)/kp. The SEA-equivalent arm starts with every spring
pre-twisted to carry its joint's gravity torque (arm-sim's gravity-compensated start).

Servo gains. The table's kp, kd act on the link angle (arm-sim's outer position loop, sized to
each link's load inertia for 15 rad/s, ζ 0.7). On the rotor the same stiffness at the link
needs kp_rotor = kp·k/(k − kp) (the servo in series with the spring), and a rotor of 0.03 kg·m²
under the light links' gains (kp 0.01–4 N·m/rad) would take seconds to move, so each rotor servo
gets at least the table's bandwidth on its own inertia: kp ≥ J·ω², kv ≥ 2ζ·J·ω (ω 15 rad/s,
ζ 0.7). The plain arm uses the table's gains as they are.

Prints the derived parameters, a table of µs per step and the ratio arm-sim runner / MuJoCo
SEA-equivalent; `--json` prints the same as JSON. The MuJoCo rollouts are checked (finite, the
plate touched) on every run. See bench/README.md.
"""

import argparse
import json
import math
import os
import re
import shutil
import statistics
import subprocess
import sys
import time
from pathlib import Path

import mujoco
import numpy as np
from mujoco import rollout

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
EXAMPLES = ROOT / "examples" / "mujoco"
if str(EXAMPLES) not in sys.path:
    sys.path.insert(0, str(EXAMPLES))

import cog_arm_strike as strike  # noqa: E402  (the scenario, plate, timeline, actuator table)

SCENARIO = strike.SCENARIO
ARM_SIM = ROOT / "target" / "release" / "arm-sim"

# The actuator table's outer-loop design (models/cog_arm.actuators.toml): bandwidth and damping
# ratio, used here as the least a rotor servo gets on the rotor's own inertia.
SERVO_BANDWIDTH_RAD_S = 15.0
SERVO_DAMPING_RATIO = 0.7


# --------------------------------------------------------------------------------------------
# The SEA-equivalent parameters, from each joint's actuator.


def sea_equivalent(joint_names, scenario):
    """Per joint, the MuJoCo parameters of its SEA: a dict name -> {armature, damping, stiffness,
    spring_damping, k_positive, k_negative, kp, kd, max_torque, preset}, derived from the actuator
    table merged into its preset (cog_arm_strike.joint_params, as arm-sim merges it)."""
    params = strike.joint_params(joint_names, scenario["world"].get("seed", 0))
    out = {}
    for n in joint_names:
        p, t = params[n]
        kpos = p.spring_stiffness_positive_nm_per_rad
        kneg = p.spring_stiffness_negative_nm_per_rad
        pos = t["controller"]["position"]
        out[n] = {
            "preset": t["name"].split("/")[0],
            "armature_kg_m2": p.reflected_inertia_kg_m2,
            "damping_nm_s_per_rad": t["friction"]["viscous_nm_s_per_rad"],
            "stiffness_nm_per_rad": 0.5 * (kpos + kneg),
            "spring_damping_nm_s_per_rad": t["spring"]["damping_nm_s_per_rad"],
            "k_positive_nm_per_rad": kpos,
            "k_negative_nm_per_rad": kneg,
            "kp_nm_per_rad": pos["kp_nm_per_rad"],
            "kd_nm_s_per_rad": pos["kd_nm_s_per_rad"],
            "max_torque_nm": pos["max_torque_nm"],
        }
    return out


def rotor_gains(sea):
    """The rotor servo's (kp, kv) for one joint's SEA parameters (module doc: Servo gains)."""
    k, kp, kd, j = sea["stiffness_nm_per_rad"], sea["kp_nm_per_rad"], sea["kd_nm_s_per_rad"], sea["armature_kg_m2"]
    w, z = SERVO_BANDWIDTH_RAD_S, SERVO_DAMPING_RATIO
    series = kp * k / (k - kp) if kp < k else math.inf
    return max(series, j * w * w), max(kd, 2.0 * z * j * w)


# --------------------------------------------------------------------------------------------
# The models.


def _base_spec(scenario):
    """cog_arm.xml with the scenario's plate (cog_arm_strike.build_model), implicitfast, and a
    contact sensor: the net force of every contact on each surface."""
    spec = strike.build_model(scenario)
    spec.option.integrator = mujoco.mjtIntegrator.mjINT_IMPLICITFAST
    for s in scenario.get("surfaces", []):
        sen = spec.add_sensor()
        sen.name = f"{s['name']}_force"
        sen.type = mujoco.mjtSensor.mjSENS_CONTACT
        sen.objtype = mujoco.mjtObj.mjOBJ_GEOM
        sen.objname = s["name"]
        sen.intprm[0] = 2  # data = force
        sen.intprm[1] = 3  # reduce = netforce
        sen.intprm[2] = 1  # num
    return spec


def _set_linear(element, attr, value):
    """Sets a joint's or tendon's linear damping or stiffness: a scalar in older MjSpec, a
    3-vector in MuJoCo 4 whose first entry is the linear coefficient (the compiled model's
    dof_damping, tendon_stiffness)."""
    try:
        setattr(element, attr, value)
    except TypeError:
        setattr(element, attr, [value, 0.0, 0.0])


def _servo(spec, name, joint, kp, kv, max_torque):
    a = spec.add_actuator()
    a.name = name
    a.trntype = mujoco.mjtTrn.mjTRN_JOINT
    a.target = joint
    a.set_to_position(kp=kp, kv=kv)
    a.forcelimited = mujoco.mjtLimited.mjLIMITED_TRUE
    a.forcerange = [-max_torque, max_torque]
    return a


def build_plain(scenario, sea):
    """The plain six-hinge arm: servos with the table's gains on the joints. Returns the MjSpec."""
    spec = _base_spec(scenario)
    for j in spec.joints:
        s = sea[j.name]
        _servo(spec, f"{j.name}_servo", j.name, s["kp_nm_per_rad"], s["kd_nm_s_per_rad"], s["max_torque_nm"])
    return spec


def build_sea(scenario, sea):
    """The SEA-equivalent arm (module doc). Returns the MjSpec; for arm joint J the rotor body is
    `<child link>_rotor`, its hinge `J_rotor`, the spring the fixed tendon `J_spring`, the servo
    `J_servo`."""
    spec = _base_spec(scenario)
    for j in list(spec.joints):
        link = j.parent  # the body the arm joint moves
        parent = link.parent
        s = sea[j.name]
        rotor = parent.add_body(name=f"{link.name}_rotor", pos=link.pos, quat=link.quat)
        # A rotor body needs some mass to compile; its inertia is the hinge's armature.
        rotor.mass = 1e-6
        rotor.inertia = [1e-12, 1e-12, 1e-12]
        rotor.explicitinertial = True
        rj = rotor.add_joint(
            name=f"{j.name}_rotor",
            type=mujoco.mjtJoint.mjJNT_HINGE,
            axis=j.axis,
            armature=s["armature_kg_m2"],
        )
        _set_linear(rj, "damping", s["damping_nm_s_per_rad"])
        t = spec.add_tendon(name=f"{j.name}_spring")
        _set_linear(t, "stiffness", s["stiffness_nm_per_rad"])
        _set_linear(t, "damping", s["spring_damping_nm_s_per_rad"])
        t.springlength = [0.0, 0.0]
        t.wrap_joint(j.name, 1.0)
        t.wrap_joint(rj.name, -1.0)
        kp, kv = rotor_gains(s)
        _servo(spec, f"{j.name}_servo", rj.name, kp, kv, s["max_torque_nm"])
    return spec


# --------------------------------------------------------------------------------------------
# The job: initial state and the pre-computed controls.


def planned_trajectory(scenario, joint_names, steps):
    """The timeline on the planned trajectory: (q_d, q̇_d), each steps × joints. A command's
    start angle (hold, move) is the planned angle then, not a measured one."""
    dt = scenario["world"]["dt_s"]
    timeline = [{"at_s": 0.0, "joint": "*", "action": {"kind": "hold"}}] + scenario.get("timeline", [])
    pose = scenario["arm"].get("initial_pose_rad", {})
    q_now = np.array([pose.get(n, 0.0) for n in joint_names], dtype=float)
    sched = [strike.JointTimeline(timeline, n) for n in joint_names]
    qd = np.zeros((steps, len(joint_names)))
    vd = np.zeros_like(qd)
    for i in range(steps):
        for k in range(len(joint_names)):
            c = sched[k].command(i * dt, float(q_now[k]))
            if c is None or c[0] != "position":
                raise ValueError(f"{joint_names[k]}: only position commands (hold, move, position) are supported")
            qd[i, k], vd[i, k] = c[1], c[2]
        q_now = qd[i]
    return qd, vd


class Job:
    """One MuJoCo model with its initial state and ctrl array for the scenario."""

    def __init__(self, name, spec, scenario, sea, steps, plain_model):
        self.name = name
        self.spec = spec
        self.model = spec.compile()
        m = self.model
        self.steps = steps
        arm = [m.joint(n) for n in sea]
        names = list(sea)
        qd, vd = planned_trajectory(scenario, names, steps)
        # Gravity torques at the planned poses, on the plain arm (the rotors carry no weight).
        scratch = mujoco.MjData(plain_model)
        tau = np.array([strike.gravity_torques(plain_model, scratch, q)[: len(names)] for q in qd])
        gravity_comp = scenario["arm"].get("gravity_compensation", True)
        if not gravity_comp:
            tau[:] = 0.0
        has_rotors = m.njnt > len(names)
        ctrl = np.zeros((steps, m.nu))
        d = mujoco.MjData(m)
        for k, n in enumerate(names):
            a = m.actuator(f"{n}_servo")
            kp, kv = float(a.gainprm[0]), float(-a.biasprm[2])
            twist = tau[:, k] / sea[n]["stiffness_nm_per_rad"] if has_rotors else 0.0
            ctrl[:, a.id] = qd[:, k] + twist + (tau[:, k] + kv * vd[:, k]) / kp
            d.qpos[arm[k].qposadr[0]] = qd[0, k]
            if has_rotors:
                # The spring pre-twisted to carry the gravity torque: −k(q − q_r) = τ_g.
                d.qpos[m.joint(f"{n}_rotor").qposadr[0]] = qd[0, k] + twist[0]
        d.ctrl[:] = ctrl[0]
        mujoco.mj_forward(m, d)
        self.ctrl = ctrl
        self.state0 = np.empty(mujoco.mj_stateSize(m, mujoco.mjtState.mjSTATE_FULLPHYSICS))
        mujoco.mj_getState(m, d, self.state0, mujoco.mjtState.mjSTATE_FULLPHYSICS)
        self.data = mujoco.MjData(m)
        self.state = np.zeros((1, steps, self.state0.size))
        self.sensordata = np.zeros((1, steps, m.nsensordata))
        self.runner = rollout.Rollout(nthread=0)  # rollouts on the calling thread

    def run(self):
        """One rollout of the whole job; returns its wall time, s."""
        t0 = time.perf_counter()
        self.runner.rollout(
            self.model, self.data, self.state0, self.ctrl, nstep=self.steps,
            state=self.state, sensordata=self.sensordata,
        )
        return time.perf_counter() - t0

    def check(self):
        """What the last rollout did: finite, the plate's force trace and contact metrics
        (cog_arm_strike.contact_metrics, arm-sim's definitions), the arm joints' final angles."""
        m = self.model
        force = np.linalg.norm(self.sensordata[0, :, 0:3], axis=1) if m.nsensordata else np.zeros(self.steps)
        qpos = self.state[0, :, 1 : 1 + m.nq]  # FULLPHYSICS: time, qpos, qvel, ...
        finite = bool(np.all(np.isfinite(self.state)))
        metrics = strike.contact_metrics(force, m.opt.timestep)
        names = [m.joint(j).name for j in range(m.njnt) if not m.joint(j).name.endswith("_rotor")]
        final = {n: float(qpos[-1, m.joint(n).qposadr[0]]) for n in names}
        twist = {}
        for n in names:
            if mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, f"{n}_rotor") >= 0:
                q = qpos[:, m.joint(n).qposadr[0]] - qpos[:, m.joint(f"{n}_rotor").qposadr[0]]
                twist[n] = float(np.max(np.abs(q)))
        return {"finite": finite, "contact": metrics, "final_angle_rad": final, "peak_spring_twist_rad": twist}


def build_jobs(scenario_path=SCENARIO, steps=None):
    """The two MuJoCo jobs (SEA-equivalent, plain) for the scenario, and the SEA parameters."""
    scenario = strike.load_scenario(scenario_path)
    dt = scenario["world"]["dt_s"]
    steps = int(round(scenario["world"]["duration_s"] / dt)) if steps is None else steps
    plain0 = _base_spec(scenario).compile()
    names = [plain0.joint(j).name for j in range(plain0.njnt)]
    sea = sea_equivalent(names, scenario)
    jobs = {
        "sea": Job("MuJoCo SEA-equivalent", build_sea(scenario, sea), scenario, sea, steps, plain0),
        "plain": Job("MuJoCo plain arm", build_plain(scenario, sea), scenario, sea, steps, plain0),
    }
    return scenario, sea, jobs


# --------------------------------------------------------------------------------------------
# arm-sim.


def ensure_arm_sim(path):
    """The arm-sim binary; builds the default one (cargo build --release -p arm-sim) if missing."""
    path = Path(path)
    if path.exists():
        return path
    if path.resolve() != ARM_SIM.resolve():
        raise FileNotFoundError(f"{path}: no such arm-sim binary")
    print(f"{path} missing: cargo build --release -p arm-sim", file=sys.stderr)
    subprocess.run(["cargo", "build", "--release", "-p", "arm-sim"], cwd=ROOT, check=True)
    return path


def run_arm_sim(binary, scenario_path, repeat, substeps=None, cpu=None):
    """`arm-sim bench --json` once, pinned to `cpu` with taskset where available; its JSON."""
    cmd = [str(binary), "bench", "--json", "--repeat", str(repeat)]
    if substeps is not None:
        cmd += ["--substeps", str(substeps)]
    cmd.append(str(scenario_path))
    if cpu is not None and shutil.which("taskset"):
        cmd = ["taskset", "-c", str(cpu)] + cmd
    out = subprocess.run(cmd, cwd=ROOT, check=True, capture_output=True, text=True).stdout
    value = json.loads(out)
    value["command"] = " ".join(cmd)
    return value


def arm_sim_case(bench, prefix):
    """The first case of arm-sim bench's JSON whose name starts with `prefix` (leading blanks
    ignored), or None."""
    return next((c for c in bench["cases"] if c["case"].strip().startswith(prefix)), None)


def runner_case(bench):
    """arm-sim bench's whole-runner case: the first whose name's first word is "runner"
    ("runner (SEAs, metrics)"; not a part of it such as "runner's own overhead"), or None."""
    return next((c for c in bench["cases"] if re.match(r"runner(\s|\(|$)", c["case"].strip())), None)


def physics_case(bench):
    """arm-sim bench's physics step with the SEAs: "physics step with SEAs", or a case named
    "physics step" (not "physics step without SEAs"), or None."""
    return arm_sim_case(bench, "physics step with SEAs") or next(
        (c for c in bench["cases"] if c["case"].strip() == "physics step"), None
    )


# --------------------------------------------------------------------------------------------
# The comparison.


def pin_to_cpu(cpu):
    """Pins this process to core `cpu` for good (os.sched_setaffinity) and returns it, or None
    when `cpu` is None, the platform cannot pin, or the core is not available."""
    if cpu is None or not hasattr(os, "sched_setaffinity"):
        return None
    try:
        os.sched_setaffinity(0, {cpu})
    except OSError:
        return None
    return cpu


def compare(rounds=5, repeat=5, substeps=None, arm_sim=ARM_SIM, cpu=0, scenario_path=SCENARIO, steps=None,
            log=None):
    """Rounds of (MuJoCo SEA-equivalent ×repeat, MuJoCo plain ×repeat, arm-sim bench --repeat
    repeat); returns the result dict (medians over rounds of each round's median). With `cpu`,
    this process is pinned to that core for good (os.sched_setaffinity) and arm-sim with taskset;
    `arm_sim` None times MuJoCo only."""
    pinned = pin_to_cpu(cpu)
    binary = ensure_arm_sim(arm_sim) if arm_sim else None
    scenario, sea, jobs = build_jobs(scenario_path, steps)
    for job in jobs.values():  # warm-up (and the checks)
        job.run()
    checks = {k: job.check() for k, job in jobs.items()}
    samples = {k: [] for k in jobs}
    arm = []
    for r in range(rounds):
        for k, job in jobs.items():
            samples[k].append(statistics.median(job.run() for _ in range(repeat)))
        if binary:
            arm.append(run_arm_sim(binary, scenario_path, repeat, substeps, pinned))
        if log:
            log(f"round {r + 1}/{rounds}: " + ", ".join(
                f"{k} {samples[k][-1] / jobs[k].steps * 1e6:.1f} µs" for k in jobs)
                + (f", arm-sim runner {runner_case(arm[-1])['step_us']:.1f} µs" if binary else ""))

    def us(k):
        return statistics.median(samples[k]) / jobs[k].steps * 1e6

    res = {
        "scenario": scenario["name"],
        "mujoco": mujoco.__version__,
        "integrator": "implicitfast",
        "dt_s": float(jobs["sea"].model.opt.timestep),
        "mujoco_steps": jobs["sea"].steps,
        "rounds": rounds,
        "repeat": repeat,
        "cpu": pinned,
        "sea_params": sea,
        "rotor_gains": {n: dict(zip(("kp_nm_per_rad", "kv_nm_s_per_rad"), rotor_gains(s))) for n, s in sea.items()},
        "mujoco_sea_step_us": us("sea"),
        "mujoco_plain_step_us": us("plain"),
        "mujoco_sea_rounds_us": [t / jobs["sea"].steps * 1e6 for t in samples["sea"]],
        "mujoco_plain_rounds_us": [t / jobs["plain"].steps * 1e6 for t in samples["plain"]],
        "checks": checks,
        "arm_sim": None,
    }
    if arm:
        cases = {}
        for c in arm[0]["cases"]:
            vals = [next(x for x in b["cases"] if x["case"] == c["case"])["step_us"] for b in arm]
            cases[c["case"]] = {"step_us": statistics.median(vals), "rounds_us": vals}
        runner = runner_case(arm[0])
        if runner is None:
            raise ValueError(f"arm-sim bench reported no case named runner…: {list(cases)}")
        runner = runner["case"]
        physics = (physics_case(arm[0]) or {}).get("case")
        bare = (arm_sim_case(arm[0], "physics step without SEAs") or {}).get("case")
        res["arm_sim"] = {
            "binary": str(binary),
            "command": arm[0]["command"],
            "substeps": arm[0].get("substeps"),
            "steps": arm[0].get("steps"),
            "cases": cases,
            "runner_case": runner,
            "runner_step_us": cases[runner]["step_us"],
            "physics_step_us": cases[physics]["step_us"] if physics else None,
            "physics_without_seas_step_us": cases[bare]["step_us"] if bare else None,
        }
        res["ratio_runner_over_mujoco_sea"] = cases[runner]["step_us"] / res["mujoco_sea_step_us"]
        if bare:
            res["ratio_bare_physics_over_mujoco_plain"] = cases[bare]["step_us"] / res["mujoco_plain_step_us"]
    return res


def report(res):
    """The human-readable form of `compare`'s result."""
    cpu = res["cpu"] if res["cpu"] is not None else "not pinned"
    print(f"{res['scenario']}: MuJoCo {res['mujoco']} {res['integrator']} at dt = {res['dt_s'] * 1e3:g} ms, "
          f"{res['mujoco_steps']} steps; medians of {res['rounds']} rounds × {res['repeat']} runs; CPU {cpu}")
    print("SEA-equivalent joints, from the actuator table on its preset:")
    print(f"  {'joint':<16}{'armature':>10}{'damping':>10}{'tendon k':>10}{'spring k+, k-':>15}"
          f"{'servo kp':>10}{'servo kv':>10}{'table kp':>10}{'table kd':>10}")
    for n, p in res["sea_params"].items():
        g = res["rotor_gains"][n]
        print(f"  {n:<16}{p['armature_kg_m2']:>10.4g}{p['damping_nm_s_per_rad']:>10.4g}"
              f"{p['stiffness_nm_per_rad']:>10.4g}{p['k_positive_nm_per_rad']:>9.4g},{p['k_negative_nm_per_rad']:>5.4g}"
              f"{g['kp_nm_per_rad']:>10.4g}{g['kv_nm_s_per_rad']:>10.4g}"
              f"{p['kp_nm_per_rad']:>10.4g}{p['kd_nm_s_per_rad']:>10.4g}")
    presets = sorted({p["preset"] for p in res["sea_params"].values()})
    print(f"  ({', '.join(presets)}: armature = reflected inertia N²·J_rotor + J_extra, kg·m², on the rotor "
          "hinge; damping = motor-side viscous friction, N·m·s/rad, on the rotor hinge; tendon k = the spring's "
          "mean stiffness, N·m/rad, of the fixed tendon q_link − q_rotor)")
    for k, label in (("sea", "SEA-equivalent"), ("plain", "plain arm")):
        ch = res["checks"][k]
        c = ch["contact"]
        print(f"  MuJoCo {label}: finite {ch['finite']}, first contact {strike.fmt(c['first_contact_s'], '.3f')} s, "
              f"peak force {c['peak_force_n']:.1f} N at {c['peak_time_s']:.3f} s, impulse {c['impulse_ns']:.3f} N·s, "
              f"bounces {c['bounces']}, final force {c['final_force_n']:.2f} N")
    a = res["arm_sim"]
    sub = f", {a['substeps']} sub-steps" if a and a.get("substeps") is not None else ""
    labels = [f"arm-sim {n}" + (sub if n == a["runner_case"] else "") for n in a["cases"]] if a else []
    w = max([46] + [len(x) + 2 for x in labels])
    print()
    print(f"{'':<{w}}{'µs/step':>10}")
    print(f"{'MuJoCo SEA-equivalent (rollout)':<{w}}{res['mujoco_sea_step_us']:>10.1f}")
    print(f"{'MuJoCo plain arm (rollout)':<{w}}{res['mujoco_plain_step_us']:>10.1f}")
    if a is None:
        print("arm-sim: not run (--no-arm-sim)")
        return
    print(f"arm-sim: {a['command']} (per round; cases as named in its JSON)")
    for label, c in zip(labels, a["cases"].values()):
        print(f"{label:<{w}}{c['step_us']:>10.1f}")
    print(f"ratio arm-sim runner / MuJoCo SEA-equivalent: {res['ratio_runner_over_mujoco_sea']:.2f}")
    if "ratio_bare_physics_over_mujoco_plain" in res:
        print("ratio arm-sim physics step without SEAs / MuJoCo plain arm: "
              f"{res['ratio_bare_physics_over_mujoco_plain']:.2f}")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rounds", type=int, default=5, help="interleaved rounds (default 5)")
    ap.add_argument("--repeat", type=int, default=5,
                    help="MuJoCo rollouts per round and arm-sim bench --repeat (default 5)")
    ap.add_argument("--substeps", type=int, help="passed to arm-sim bench --substeps (rapier sub-steps)")
    ap.add_argument("--arm-sim", default=str(ARM_SIM), help="the arm-sim binary (default target/release/arm-sim, "
                    "built with cargo build --release -p arm-sim if missing)")
    ap.add_argument("--no-arm-sim", action="store_true", help="time MuJoCo only")
    ap.add_argument("--cpu", type=int, default=0, help="the core to run on (default 0; -1: no pinning)")
    ap.add_argument("--scenario", default=str(SCENARIO), help="the scenario (default strike_aluminium)")
    ap.add_argument("--quick", action="store_true", help="1 round, 1 repeat (for a test)")
    ap.add_argument("--json", action="store_true", help="print the result as JSON")
    args = ap.parse_args(argv)
    rounds, repeat = (1, 1) if args.quick else (args.rounds, args.repeat)
    log = None if args.json else (lambda s: print(s, file=sys.stderr))
    res = compare(
        rounds=rounds, repeat=repeat, substeps=args.substeps,
        arm_sim=None if args.no_arm_sim else args.arm_sim,
        cpu=None if args.cpu < 0 else args.cpu, scenario_path=Path(args.scenario).resolve(), log=log,
    )
    if args.json:
        print(json.dumps(res, indent=2))
    else:
        report(res)
    return res


if __name__ == "__main__":
    main()
