#!/usr/bin/env python3
"""A lossless SEA on a free hinge in MuJoCo: the energy-consistent coupling against the naive loop.

    python examples/mujoco/single_hinge.py [--duration-s 10] [--svg energy.svg]

The hinge (single_hinge.xml): one body of 0.05 kg·m² about a z hinge, no gravity, no damping, no
armature, MuJoCo's Euler integrator at 1 ms. The SEA is the `williamson1995` preset
`without_losses()` (no friction, unit gearbox efficiency, no spring damping or hysteresis) with its
0.5° backlash kept, made `passive()` (controller and sensor models off, ideal current drive) and
commanded `Off()`: no current, the motor a free inertia behind the backlash and the spring. (The
preset's voltage drive with `Off()` still lets a current flow through the winding resistance
against the back-EMF, which takes about 43 % of the energy in 10 s whatever the coupling.)
The link starts at 2 rad/s with the spring relaxed and the motor at rest, so the link swings the
motor through the backlash band and the spring, and the pair oscillates for ever: the total energy
(the link's kinetic energy plus the SEA's stored energy, `SeaJoint.stored_energy_j`: motor kinetic,
spring, winding magnetic) should stay what it was at t = 0, 0.1 J.

Two loops, the same model and the same joint:

- naive: before each `mj_step`, `qfrc_applied = joint.step(dt, q, qd)`. The joint integrates its
  motor and spring over the step against a load moving at the step's initial velocity, then MuJoCo
  moves the link under that torque held constant: an explicit coupling of two stiff halves, which
  loses (or gains) energy every step;
- coupled: `sea_joint.mujoco.SeaActuators.step(data)` before each `mj_step`, which solves for the
  torque that the joint and MuJoCo's Euler step agree on (see the package's doc).

Prints both loops' relative energy drift (E(T) − E(0)) / E(0) and largest |drift|; with --svg writes
a plot of energy against time (an SVG written by hand: matplotlib is not a dependency).
"""

import argparse
from pathlib import Path

import mujoco
import numpy as np

import sea_joint
import sea_joint.mujoco  # the MuJoCo wrapper is a submodule, imported explicitly

HERE = Path(__file__).resolve().parent
MODEL_PATH = HERE / "single_hinge.xml"
JOINT = "hinge"
LINK_INERTIA_KG_M2 = 0.05
LINK_SPEED_RAD_S = 2.0


def load_model():
    model = mujoco.MjModel.from_xml_path(str(MODEL_PATH))
    assert model.opt.integrator == mujoco.mjtIntegrator.mjINT_EULER
    return model


def lossless_params():
    """The thesis actuator with every loss off, backlash kept, as a passive mechanism (controller
    and sensors off, ideal current drive: with `Off()` the winding carries no current)."""
    return sea_joint.ActuatorParams.preset("williamson1995").without_losses().passive()


def _reset_joint(joint):
    # Load at angle 0 moving at 2 rad/s, spring relaxed, motor at rest.
    joint.reset(0.0, LINK_SPEED_RAD_S, 0.0, 0.0)
    joint.set_command(sea_joint.Off())


def run(coupled, duration_s=10.0, record_every=10):
    """Runs one loop; returns a dict with the energy trace and the drift."""
    model = load_model()
    data = mujoco.MjData(model)
    dt = model.opt.timestep
    qadr = model.jnt_qposadr[model.joint(JOINT).id]
    vadr = model.jnt_dofadr[model.joint(JOINT).id]
    data.qvel[vadr] = LINK_SPEED_RAD_S
    mujoco.mj_forward(model, data)
    unit, col = np.zeros(model.nv), np.zeros(model.nv)
    unit[vadr] = 1.0
    mujoco.mj_mulM(model, data, col, unit)
    inertia = float(col[vadr])  # MuJoCo's inertia about the hinge: 0.05 kg·m²

    if coupled:
        acts = sea_joint.mujoco.SeaActuators(model, [JOINT], lossless_params(), seed=0)
        joint = acts.joint(JOINT)
    else:
        acts = None
        joint = sea_joint.SeaJoint(lossless_params(), seed=0)
    _reset_joint(joint)
    if coupled:
        acts.set_command(JOINT, sea_joint.Off())

    def energy():
        w = data.qvel[vadr]
        return 0.5 * inertia * w * w + joint.stored_energy_j

    e0 = energy()
    times, energies = [0.0], [e0]
    max_drift = 0.0
    steps = int(round(duration_s / dt))
    for i in range(steps):
        if coupled:
            acts.step(data)
        else:
            data.qfrc_applied[vadr] = joint.step(dt, data.qpos[qadr], data.qvel[vadr])
        mujoco.mj_step(model, data)
        e = energy()
        max_drift = max(max_drift, abs(e - e0) / e0)
        if (i + 1) % record_every == 0:
            times.append((i + 1) * dt)
            energies.append(e)
    e_end = energy()
    return {
        "loop": "coupled" if coupled else "naive",
        "duration_s": steps * dt,
        "e0_j": e0,
        "e_end_j": e_end,
        "drift": (e_end - e0) / e0,
        "max_abs_drift": max_drift,
        "electrical_input_j": joint.energy.electrical_input_j,
        "unconverged_steps": acts.coupler.unconverged_steps if coupled else None,
        "peak_spring_twist_rad": joint.stats["peak_spring_twist_rad"],
        "time_s": times,
        "energy_j": energies,
    }


def write_svg(path, runs):
    """Energy against time for each run, as a plain SVG line plot."""
    w, h, ml, mr, mt, mb = 720, 400, 70, 20, 30, 50
    t_max = max(r["time_s"][-1] for r in runs)
    e_all = [e for r in runs for e in r["energy_j"]]
    e_lo, e_hi = 0.0, max(e_all) * 1.1
    sx = lambda t: ml + (w - ml - mr) * t / t_max
    sy = lambda e: h - mb - (h - mt - mb) * (e - e_lo) / (e_hi - e_lo)
    colours = {"coupled": "#1f77b4", "naive": "#d62728"}
    out = [
        f'<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" font-family="sans-serif" font-size="12">',
        f'<rect width="{w}" height="{h}" fill="white"/>',
        f'<text x="{w / 2}" y="18" text-anchor="middle">Lossless SEA on a free 0.05 kg·m² hinge, MuJoCo Euler, dt = 1 ms</text>',
        f'<line x1="{ml}" y1="{h - mb}" x2="{w - mr}" y2="{h - mb}" stroke="black"/>',
        f'<line x1="{ml}" y1="{mt}" x2="{ml}" y2="{h - mb}" stroke="black"/>',
    ]
    for k in range(6):
        t = t_max * k / 5
        out.append(f'<text x="{sx(t):.1f}" y="{h - mb + 16}" text-anchor="middle">{t:g}</text>')
        e = e_lo + (e_hi - e_lo) * k / 5
        out.append(f'<text x="{ml - 6}" y="{sy(e) + 4:.1f}" text-anchor="end">{e:.3f}</text>')
        out.append(f'<line x1="{ml}" y1="{sy(e):.1f}" x2="{w - mr}" y2="{sy(e):.1f}" stroke="#eee"/>')
    out.append(f'<text x="{(ml + w - mr) / 2}" y="{h - 12}" text-anchor="middle">time, s</text>')
    out.append(
        f'<text x="16" y="{(mt + h - mb) / 2}" text-anchor="middle" '
        f'transform="rotate(-90 16 {(mt + h - mb) / 2})">link kinetic + SEA stored energy, J</text>'
    )
    for k, r in enumerate(runs):
        pts = " ".join(f"{sx(t):.1f},{sy(e):.2f}" for t, e in zip(r["time_s"], r["energy_j"]))
        c = colours.get(r["loop"], "black")
        out.append(f'<polyline fill="none" stroke="{c}" stroke-width="1.5" points="{pts}"/>')
        out.append(
            f'<text x="{w - mr - 8}" y="{mt + 16 + 16 * k}" text-anchor="end" fill="{c}">'
            f'{r["loop"]}: drift {r["drift"]:+.3e}</text>'
        )
    out.append("</svg>")
    Path(path).write_text("\n".join(out) + "\n")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--duration-s", type=float, default=10.0)
    ap.add_argument("--svg", help="write a plot of energy against time to this file")
    args = ap.parse_args(argv)
    runs = [run(coupled=False, duration_s=args.duration_s), run(coupled=True, duration_s=args.duration_s)]
    print(
        f"lossless, passive williamson1995 SEA (backlash kept, command Off) on a free "
        f"{LINK_INERTIA_KG_M2} kg·m² hinge, link at {LINK_SPEED_RAD_S} rad/s, motor at rest; "
        f"MuJoCo {mujoco.__version__} Euler, dt = 1 ms, {runs[0]['duration_s']:g} s"
    )
    print(f"{'loop':<8} {'E(0), J':>10} {'E(T), J':>12} {'drift':>12} {'max |drift|':>12} {'electrical in, J':>17}")
    for r in runs:
        print(
            f"{r['loop']:<8} {r['e0_j']:>10.6f} {r['e_end_j']:>12.9f} {r['drift']:>+12.3e} "
            f"{r['max_abs_drift']:>12.3e} {r['electrical_input_j']:>17.3e}"
        )
    if args.svg:
        write_svg(args.svg, runs)
        print(f"wrote {args.svg}")
    return runs


if __name__ == "__main__":
    main()
