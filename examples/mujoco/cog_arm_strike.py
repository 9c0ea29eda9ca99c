#!/usr/bin/env python3
"""arm-sim's `strike_aluminium` scenario in MuJoCo: the six-DOF Cog arm, a SEA on every joint.

    python examples/mujoco/cog_arm_strike.py [--duration-s 3] [--json out.json] [--save-xml scene.xml]

What it does, step for step what arm-sim does (crates/arm-sim/src/sim/world.rs, runner.rs,
scenario/timeline.rs), read from the same files:

- the arm: cog_arm.xml, models/cog_arm.urdf converted by urdf_to_mjcf.py (same masses, inertia
  tensors, joint axes, limits, collision shapes; damping 0 and armature 0 on every hinge: the SEA's
  motor inertia and friction are inside the SEA model); MuJoCo's Euler integrator;
- the world: gravity, step, duration and seed from scenarios/strike_aluminium.toml; its one surface,
  the aluminium plate (box, half extents 0.12 0.12 0.01 at (0.62, 0, -0.11)), added as a fixed geom
  that only the arm's geoms touch (arm-sim turns the arm's self-contacts off);
- the actuators: every joint's entry of models/cog_arm.actuators.toml (the `williamson1995` preset
  with the per-joint name, sensor seed and position-loop gains overrides), merged into the preset's
  TOML form as arm-sim merges them, and each joint's seed shifted by the scenario's seed as arm-sim
  shifts it (table seed + 1000·scenario seed + joint index);
- the start: the initial pose (shoulder_pitch = 0.4), every spring pre-twisted to carry its joint's
  gravity torque at that pose, past the backlash band on the loaded side, motor and link at rest
  (arm-sim's `gravity_compensation`, on by default);
- the timeline: every joint holds its initial angle (a position command, target = the angle
  measured at t = 0); at 0.5 s shoulder_pitch moves toward -0.3 rad at 1.5 rad/s from the angle
  it has then (target ramped, velocity target ±1.5 rad/s, then held at -0.3); every position
  command carries the gravity torque at the measured pose as its feed-forward, re-evaluated each
  step (MuJoCo's qfrc_bias at zero velocity, from mj_rne);
- each step: commands, `SeaActuators.step(data)` (the energy-consistent coupling), `mj_step`.

Prints each joint's SEA peaks (gearbox torque, spring twist, gearbox RMS torque) beside arm-sim's
from arm_sim_strike_aluminium.json (the saved output of `arm-sim run scenarios/strike_aluminium.toml
--json`), and the plate's contact: first contact, the hand's approach speed at it, peak force,
impulse, bounces, final force. See README.md for why the two differ.
"""

import argparse
import copy
import json
import math
import tomllib
from pathlib import Path

import mujoco
import numpy as np

import sea_joint
import sea_joint.mujoco  # the MuJoCo wrapper is a submodule, imported explicitly

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent.parent
ARM_XML = HERE / "cog_arm.xml"
SCENARIO = ROOT / "scenarios" / "strike_aluminium.toml"
ACTUATOR_TABLE = ROOT / "models" / "cog_arm.actuators.toml"
ARM_SIM_JSON = HERE / "arm_sim_strike_aluminium.json"

# arm-sim's thresholds (crates/arm-sim/src/metrics/contact.rs, sim/runner.rs).
CONTACT_ON_N = 0.05
CONTACT_OFF_N = 0.01
RUNAWAY_RAD_S = 100.0

# Contact parameters of the plate. arm-sim's aluminium_rigid is rapier's rigid contact with friction 0.6
# and restitution 0.5, against the arm's rapier-default 0.5 and 0: rapier averages both, so the
# pair has friction 0.55 and restitution 0.25. MuJoCo's contact is soft and has no restitution
# coefficient; the plate is given the stiffest contact MuJoCo allows at this step (solref time
# constant 2·dt, critically damped: MuJoCo's own advice for a rigid surface), friction 0.55, and
# priority over the arm's geoms so that these are the pair's parameters.
PLATE_FRICTION = 0.55
PLATE_SOLREF_DAMPING_RATIO = 1.0


# --------------------------------------------------------------------------------------------
# Actuator parameters: the actuator table, merged as arm-sim merges it (model/actuators.rs).


def merge(base, override):
    """Recursive table merge: an override replaces a value or merges into a sub-table."""
    out = copy.deepcopy(base)
    for k, v in override.items():
        if isinstance(v, dict) and isinstance(out.get(k), dict):
            out[k] = merge(out[k], v)
        else:
            out[k] = copy.deepcopy(v)
    return out


def _toml_value(v):
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        if math.isinf(v):
            return "inf" if v > 0 else "-inf"
        if math.isnan(v):
            return "nan"
        return repr(v)
    if isinstance(v, str):
        return json.dumps(v)
    if isinstance(v, list):
        return "[" + ", ".join(_toml_value(x) for x in v) + "]"
    raise TypeError(f"cannot write {type(v).__name__} to TOML")


def to_toml(table, prefix=()):
    """A nested dict of scalars, strings and arrays as TOML text (what tomllib reads back)."""
    lines = [f"{k} = {_toml_value(v)}" for k, v in table.items() if not isinstance(v, dict)]
    for k, v in table.items():
        if isinstance(v, dict):
            path = prefix + (k,)
            lines += ["", "[" + ".".join(path) + "]", to_toml(v, path)]
    return "\n".join(lines)


def preset_table(name):
    """A sea_joint preset's TOML form, as a dict."""
    return tomllib.loads(sea_joint.ActuatorParams.preset(name).to_toml())


def joint_params(joint_names, scenario_seed):
    """Each joint's ActuatorParams from the actuator table, seeds shifted as arm-sim shifts them."""
    table = tomllib.loads(ACTUATOR_TABLE.read_text())["joints"]
    missing = [n for n in joint_names if n not in table]
    if missing:
        raise KeyError(f"{ACTUATOR_TABLE} has no entry for {missing}")
    out = {}
    for k, name in enumerate(joint_names):
        entry = table[name]
        if "params" in entry:
            t = entry["params"]
        else:
            t = merge(preset_table(entry["preset"]), entry.get("override", {}))
        # world.rs: table seed + 1000·scenario seed + joint index (wrapping u64).
        t["sensors"]["seed"] = (t["sensors"]["seed"] + scenario_seed * 1000 + k) % (1 << 64)
        out[name] = (sea_joint.ActuatorParams.from_toml(to_toml(t)), t)
    return out


# --------------------------------------------------------------------------------------------
# The timeline (scenario/timeline.rs).


class JointTimeline:
    """One joint's schedule, as arm-sim's `JointTimeline`: the last action that started wins."""

    def __init__(self, timeline, joint):
        acts = [(e["at_s"], e["action"]) for e in timeline if e["joint"] in (joint, "*")]
        self.actions = sorted(acts, key=lambda a: a[0])  # stable: file order at equal times
        self.next = 0
        self.current = None

    def command(self, t, angle_now):
        """(kind, fields) of the command at time t, or None before the first action."""
        while self.next < len(self.actions) and self.actions[self.next][0] <= t + 1e-12:
            at, action = self.actions[self.next]
            self.current = (at, action, angle_now)
            self.next += 1
        if self.current is None:
            return None
        at, a, start = self.current
        kind = a["kind"]
        if kind == "off":
            return ("off",)
        if kind == "hold":
            return ("position", start, 0.0)
        if kind == "position":
            return ("position", a["target_rad"], 0.0)
        if kind == "torque":
            return ("torque", a["torque_nm"])
        if kind == "torque_square_wave":
            phase = ((t - at) / a["period_s"]) % 1.0
            return ("torque", a["high_nm"] if phase < 0.5 else a["low_nm"])
        if kind == "impedance":
            return ("impedance", a["stiffness_nm_per_rad"], a["damping_nm_s_per_rad"], a["equilibrium_rad"])
        if kind == "move":
            span = a["target_rad"] - start
            travelled = a["speed_rad_s"] * (t - at)
            if travelled >= abs(span):
                return ("position", a["target_rad"], 0.0)
            d = math.copysign(1.0, span) if span != 0 else 0.0
            return ("position", start + d * travelled, d * a["speed_rad_s"])
        raise ValueError(f"timeline action {kind!r} not supported")


def make_command(spec, feedforward_nm):
    kind = spec[0]
    if kind == "off":
        return sea_joint.Off()
    if kind == "torque":
        return sea_joint.Torque(spec[1])
    if kind == "impedance":
        return sea_joint.Impedance(spec[1], spec[2], spec[3], 0.0)
    # Position commands carry the gravity feed-forward (runner.rs).
    return sea_joint.Position(spec[1], spec[2], feedforward_nm)


# --------------------------------------------------------------------------------------------
# The model.


def load_scenario(path=SCENARIO):
    return tomllib.loads(Path(path).read_text())


def build_model(scenario, plate_timeconst_s=None):
    spec = mujoco.MjSpec.from_file(str(ARM_XML))
    w = scenario["world"]
    spec.option.timestep = w["dt_s"]
    spec.option.gravity = w["gravity_m_s2"]
    spec.option.integrator = mujoco.mjtIntegrator.mjINT_EULER
    base = scenario["arm"]
    if any(base.get("base_position_m", [0, 0, 0])) or any(base.get("base_rpy_rad", [0, 0, 0])):
        raise ValueError("a moved arm base is not supported by this example")
    for s in scenario.get("surfaces", []):
        shape = s["shape"]
        if shape["kind"] != "box" or s.get("body", {"kind": "fixed"}).get("kind", "fixed") != "fixed":
            raise ValueError(f"surface {s['name']}: only fixed boxes are supported by this example")
        if s.get("material") != "aluminium_rigid" or any(s.get("rpy_rad", [0, 0, 0])):
            raise ValueError(f"surface {s['name']}: only unrotated aluminium_rigid is supported")
        g = spec.worldbody.add_geom(
            name=s["name"],
            type=mujoco.mjtGeom.mjGEOM_BOX,
            size=shape["half_extents_m"],
            pos=s["position_m"],
        )
        g.contype, g.conaffinity, g.priority = 0, 1, 1
        g.friction = [PLATE_FRICTION, 0.005, 0.0001]
        tc = 2.0 * w["dt_s"] if plate_timeconst_s is None else plate_timeconst_s
        g.solref = [tc, PLATE_SOLREF_DAMPING_RATIO]
        g.rgba = [0.8, 0.8, 0.85, 1.0]
    return spec


def gravity_torques(model, scratch, qpos):
    """Torque each joint must supply to hold the arm at qpos against gravity: qfrc_bias at zero
    velocity (= −(generalised gravity force), arm-sim's `gravity_feedforward`)."""
    scratch.qpos[:] = qpos
    scratch.qvel[:] = 0.0
    mujoco.mj_kinematics(model, scratch)
    mujoco.mj_comPos(model, scratch)
    out = np.zeros(model.nv)
    mujoco.mj_rne(model, scratch, 0, out)
    return out


def contact_metrics(force, dt):
    """arm-sim's contact metrics of a force trace (a port of `ContactTrace::metrics`,
    crates/arm-sim/src/metrics/contact.rs): sample i is the force at the end of step i."""
    f = [float(x) for x in force]
    n = len(f)
    finite = all(math.isfinite(x) for x in f)
    peak, peak_i = 0.0, 0
    for i, x in enumerate(f):
        if x > peak:
            peak, peak_i = x, i
    impulse = sum(f) * dt
    episodes, first, on = 0, None, False
    for i, x in enumerate(f):
        if not on and x > CONTACT_ON_N:
            on, episodes = True, episodes + 1
            first = i if first is None else first
        elif on and x < CONTACT_OFF_N:
            on = False
    tail = max(n // 10, 1)
    final = sum(f[n - tail :]) / tail if n > 0 else 0.0
    band = max(0.05 * peak, 0.1)
    min_settled = max(n // 20, math.ceil(0.05 / dt))
    settle_i = None
    if first is not None:
        last_out = max((i for i, x in enumerate(f) if abs(x - final) > band), default=None)
        st = first if last_out is None else max(last_out + 1, first)
        settle_i = st if st + min_settled <= n else None

    def window(a, b):
        if b <= a + 1:
            return 0.0, 0.0
        w = f[a:b]
        lo, hi = min(w), max(w)
        mean = sum(w) / len(w)
        crossings = sum(1 for x, y in zip(w, w[1:]) if (x - mean) * (y - mean) < 0.0)
        amp = 0.5 * (hi - lo)
        return amp, (crossings / 2.0 / ((b - a) * dt) if amp > 1e-9 else 0.0)

    osc_start = settle_i if settle_i is not None else n - min(max(n // 5, 1), n)
    amp, freq = window(osc_start, n)
    fifth = n // 5

    def rms_amp(a, b):
        if b <= a + 1:
            return 0.0
        w = f[a:b]
        mean = sum(w) / len(w)
        return math.sqrt(2.0 * sum((x - mean) ** 2 for x in w) / len(w))

    amp_last = rms_amp(n - fifth, n)
    amp_before = rms_amp(max(n - 2 * fifth, 0), n - fifth)
    left_for_good = not on and first is not None
    settled_or_left = settle_i is not None or left_for_good or first is None
    not_growing = amp_last <= 1.5 * amp_before + max(0.05 * peak, 0.5)
    return {
        "peak_force_n": peak,
        "peak_time_s": (peak_i + 1) * dt,
        "impulse_ns": impulse,
        "first_contact_s": None if first is None else (first + 1) * dt,
        "bounces": max(episodes - 1, 0),
        "settling_time_s": None if settle_i is None or first is None else (settle_i - first) * dt,
        "final_force_n": final,
        "oscillation_amplitude_n": amp,
        "oscillation_frequency_hz": freq,
        "stable": finite and settled_or_left and not_growing,
    }


# --------------------------------------------------------------------------------------------
# The run.


def run(duration_s=None, scenario_path=SCENARIO, save_xml=None, seed=None, plate_timeconst_s=None):
    """Runs the scenario (its duration unless `duration_s`; its seed unless `seed`; the plate's
    contact time constant 2·dt unless `plate_timeconst_s`) and returns the result as a dict."""
    scenario = load_scenario(scenario_path)
    if seed is not None:
        scenario["world"]["seed"] = seed
    spec = build_model(scenario, plate_timeconst_s)
    if save_xml:
        Path(save_xml).write_text(spec.to_xml())
    model = spec.compile()
    data = mujoco.MjData(model)
    scratch = mujoco.MjData(model)
    dt = model.opt.timestep
    duration = scenario["world"]["duration_s"] if duration_s is None else duration_s
    steps = int(round(duration / dt))

    names = [model.joint(j).name for j in range(model.njnt)]
    qadr = np.array([model.jnt_qposadr[j] for j in range(model.njnt)])
    vadr = np.array([model.jnt_dofadr[j] for j in range(model.njnt)])
    params = joint_params(names, scenario["world"].get("seed", 0))
    acts = sea_joint.mujoco.SeaActuators(model, names, [params[n][0] for n in names])

    # Initial pose, then the springs pre-twisted to hold it (world.rs, gravity_compensation:
    # `reset_holding(angle, −τ_g)`: the spring carries the gravity load, past the backlash band on
    # the loaded side, motor and link at rest). SeaActuators gives joint i the seed `seed + i`;
    # arm-sim's seeds are not consecutive, so each joint is first reset with its own.
    pose = scenario["arm"].get("initial_pose_rad", {})
    for n, q in pose.items():
        data.qpos[qadr[names.index(n)]] = q
    mujoco.mj_forward(model, data)
    gravity_comp = scenario["arm"].get("gravity_compensation", True)
    hold = gravity_torques(model, scratch, data.qpos) if gravity_comp else np.zeros(model.nv)
    for k, n in enumerate(names):
        j = acts.joint(n)
        j.reset(float(data.qpos[qadr[k]]), 0.0, 0.0, 0.0, seed=params[n][1]["sensors"]["seed"])
        if gravity_comp:
            j.reset_holding(float(data.qpos[qadr[k]]), float(hold[vadr[k]]))

    timeline = [{"at_s": 0.0, "joint": "*", "action": {"kind": "hold"}}] + scenario.get("timeline", [])
    schedules = [JointTimeline(timeline, n) for n in names]
    commands = [None] * len(names)

    plate_ids = {model.geom(s["name"]).id for s in scenario.get("surfaces", [])}
    force = []
    toucher = []  # the arm geom that carried most of the plate's force, per step
    first_contact = None
    diverged_at = None
    wrench = np.zeros(6)
    jacp = np.zeros((3, model.nv))
    for step in range(steps):
        t = step * dt
        ff = gravity_torques(model, scratch, data.qpos) if gravity_comp else np.zeros(model.nv)
        for k, n in enumerate(names):
            c = schedules[k].command(t, float(data.qpos[qadr[k]]))
            if c is None:
                continue
            key = (c, float(ff[vadr[k]])) if c[0] == "position" else (c,)
            if commands[k] != key:
                acts.set_command(n, make_command(c, float(ff[vadr[k]])))
                commands[k] = key
        qvel_before = data.qvel.copy()
        acts.step(data)
        mujoco.mj_step(model, data)

        # The plate's normal force this step (contacts found at the step's start, Euler).
        f = 0.0
        per_geom = {}
        for i in range(data.ncon):
            con = data.contact[i]
            if con.geom1 in plate_ids or con.geom2 in plate_ids:
                mujoco.mj_contactForce(model, data, i, wrench)
                f += wrench[0]
                g_arm = con.geom2 if con.geom1 in plate_ids else con.geom1
                per_geom[g_arm] = per_geom.get(g_arm, 0.0) + wrench[0]
                if first_contact is None and wrench[0] > 0.0:
                    # Approach speed along the normal of the arm's contact point, at the step's
                    # start (before the contact changed it).
                    arm_geom = con.geom2 if con.geom1 in plate_ids else con.geom1
                    body = model.geom_bodyid[arm_geom]
                    mujoco.mj_jac(model, data, jacp, None, con.pos, body)
                    v = jacp @ qvel_before
                    normal = con.frame[:3] * (1.0 if con.geom1 in plate_ids else -1.0)
                    first_contact = {
                        "time_s": (step + 1) * dt,
                        "geom": model.geom(arm_geom).name,
                        "approach_speed_m_s": float(-(v @ normal)),
                        "point_speed_m_s": float(np.linalg.norm(v)),
                    }
        force.append(f)
        toucher.append(model.geom(max(per_geom, key=per_geom.get)).name if per_geom else None)
        v = data.qvel[vadr]
        if not (np.all(np.isfinite(v)) and np.all(np.abs(v) < RUNAWAY_RAD_S) and np.all(np.isfinite(data.qpos))):
            diverged_at = (step + 1) * dt
            break

    joints = []
    for k, n in enumerate(names):
        j = acts.joint(n)
        s = j.stats
        e = j.events
        p = params[n][1]
        joints.append(
            {
                "name": n,
                "seed": j.seed,
                "final_angle_rad": float(data.qpos[qadr[k]]),
                "peak_gearbox_torque_nm": s["peak_gearbox_torque_nm"],
                "gearbox_rating_ratio": s["peak_gearbox_torque_nm"] / p["gearbox"]["intermittent_torque_nm"],
                "peak_gearbox_time_s": e["gearbox_overload"]["peak_time_s"],
                "gearbox_rms_torque_nm": s["gearbox_rms_torque_nm"],
                "peak_spring_twist_rad": s["peak_spring_twist_rad"],
                "yield_ratio": s["peak_spring_twist_rad"] / p["spring"]["yield_angle_rad"],
                "gearbox_overload_events": e["gearbox_overload"]["count"],
                "finite": bool(np.isfinite(data.qpos[qadr[k]]) and np.isfinite(data.qvel[vadr[k]])),
            }
        )
    return {
        "scenario": scenario["name"],
        "engine": f"MuJoCo {mujoco.__version__}, Euler",
        "seed": scenario["world"].get("seed", 0),
        "plate_solref": [float(x) for x in model.geom_solref[model.geom(scenario["surfaces"][0]["name"]).id]]
        if scenario.get("surfaces")
        else None,
        "dt_s": dt,
        "steps": len(force),
        "simulated_s": len(force) * dt,
        "diverged_at_s": diverged_at,
        "coupler_unconverged_steps": acts.coupler.unconverged_steps,
        "joints": joints,
        "contact": {
            **contact_metrics(force, dt),
            "first_touch": first_contact,
            "peak_by": toucher[int(np.argmax(force))] if force else None,
            "final_by": toucher[-1] if toucher else None,
        },
    }


def load_arm_sim(path=ARM_SIM_JSON):
    if not Path(path).exists():
        return None
    text = "\n".join(l for l in Path(path).read_text().splitlines() if not l.lstrip().startswith("//"))
    value = json.loads(text)
    runs = value if isinstance(value, list) else [value]
    for r in runs:
        for key in ("result", "sea", None):
            cand = r.get(key) if key else r
            if isinstance(cand, dict) and "joints" in cand:
                return cand
    return None


def fmt(x, spec):
    return "—" if x is None else format(x, spec)


def report(res, ref):
    print(f"{res['scenario']} in {res['engine']}, dt = {res['dt_s'] * 1e3:g} ms, {res['simulated_s']:g} s, "
          f"seed {res['seed']}, plate solref {res['plate_solref']}"
          + (f", DIVERGED at {res['diverged_at_s']:.3f} s" if res["diverged_at_s"] else ""))
    print(f"coupler steps left unconverged: {res['coupler_unconverged_steps']}"
          + (f" (arm-sim's prediction_unconverged: {ref.get('prediction_unconverged')})" if ref else ""))
    if ref:
        print(f"arm-sim column: {ARM_SIM_JSON.name} (arm-sim's run of the scenario as written: "
              f"seed 1, {ref.get('simulated_s', 0):.0f} s, rapier)")
    refj = {j["name"]: j for j in ref["joints"]} if ref else {}
    print(f"{'joint':<16}{'peak gearbox torque, N·m':>28}{'at, s':>8}{'peak spring twist, rad':>26}{'gearbox RMS, N·m':>22}")
    print(f"{'':<16}{'MuJoCo':>14}{'arm-sim':>14}{'MuJoCo':>8}{'MuJoCo':>13}{'arm-sim':>13}{'MuJoCo':>11}{'arm-sim':>11}")
    for j in res["joints"]:
        r = refj.get(j["name"], {})
        print(
            f"{j['name']:<16}{j['peak_gearbox_torque_nm']:>14.4f}{fmt(r.get('peak_gearbox_torque_nm'), '.4f'):>14}"
            f"{fmt(j['peak_gearbox_time_s'] if j['peak_gearbox_torque_nm'] > 0 else None, '.3f'):>8}"
            f"{j['peak_spring_twist_rad']:>13.5f}{fmt(r.get('peak_spring_twist_rad'), '.5f'):>13}"
            f"{j['gearbox_rms_torque_nm']:>11.4f}{fmt(r.get('gearbox_rms_torque_nm'), '.4f'):>11}"
        )
    c = res["contact"]
    rc = (ref or {}).get("contacts", [{}])[0] if ref else {}
    ft = c["first_touch"]
    print("plate contact                 MuJoCo       arm-sim")
    rows = [
        ("first contact, s", c["first_contact_s"], rc.get("first_contact_s"), ".3f"),
        ("approach speed, m/s", ft and ft["approach_speed_m_s"], rc.get("impact_speed_m_s"), ".3f"),
        ("peak force, N", c["peak_force_n"], rc.get("peak_force_n"), ".2f"),
        ("peak at, s", c["peak_time_s"], rc.get("peak_time_s"), ".3f"),
        ("impulse, N·s", c["impulse_ns"], rc.get("impulse_ns"), ".4f"),
        ("bounces", c["bounces"], rc.get("bounces"), "d"),
        ("settling time, s", c["settling_time_s"], rc.get("settling_time_s"), ".3f"),
        ("final force, N", c["final_force_n"], rc.get("final_force_n"), ".3f"),
        ("oscillation amplitude, N", c["oscillation_amplitude_n"], rc.get("oscillation_amplitude_n"), ".3f"),
        ("oscillation frequency, Hz", c["oscillation_frequency_hz"], rc.get("oscillation_frequency_hz"), ".1f"),
        ("stable", str(c["stable"]), str(rc.get("stable")) if rc else None, "s"),
    ]
    for label, a, b, spec in rows:
        print(f"  {label:<24}{fmt(a, spec):>10}{fmt(b, spec):>14}")
    if ft:
        print(f"  MuJoCo: first touch by {ft['geom']} (contact point speed {ft['point_speed_m_s']:.3f} m/s), "
              f"peak force on {c['peak_by']}, pressing at the end on {c['final_by']}")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--duration-s", type=float, help="simulated time (default: the scenario's)")
    ap.add_argument("--json", help="write the result to this file")
    ap.add_argument("--save-xml", help="write the assembled MuJoCo scene (arm + plate) to this file")
    ap.add_argument("--seed", type=int, help="scenario seed instead of the file's (sensor noise)")
    ap.add_argument(
        "--plate-timeconst-s", type=float, help="the plate's contact time constant (default 2·dt)"
    )
    args = ap.parse_args(argv)
    res = run(args.duration_s, save_xml=args.save_xml, seed=args.seed, plate_timeconst_s=args.plate_timeconst_s)
    report(res, load_arm_sim())
    if args.json:
        Path(args.json).write_text(json.dumps(res, indent=2) + "\n")
    return res


if __name__ == "__main__":
    main()
