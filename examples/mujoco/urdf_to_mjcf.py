#!/usr/bin/env python3
"""Converts models/cog_arm.urdf into an MJCF model (cog_arm.xml beside this script).

    python examples/mujoco/urdf_to_mjcf.py [URDF] [OUT]

Defaults: URDF = models/cog_arm.urdf, OUT = examples/mujoco/cog_arm.xml. The output is checked in;
run this again only when the URDF changes (test_examples.py checks that the checked-in file is
what this script writes).

What is carried over, and how it maps onto what arm-sim does with the same URDF in rapier
(crates/arm-sim/src/model/rapier.rs):

- Every link becomes a body at its parent joint's <origin>; the root link (base_link) is fixed to
  the world (arm-sim: `make_roots_fixed`, base pose at the origin).
- Every <inertial> is copied exactly (mass, centre of mass, the full tensor and its frame), so
  MuJoCo's bodies have the URDF's mass properties, not ones derived from the geometry.
- Every revolute joint becomes a hinge with the URDF's axis (in the joint frame, which is the child
  body's frame), its limits as `range`, and damping 0, armature 0, frictionloss 0: the joint's
  friction and the motor's reflected inertia are inside the SEA model (the URDF's <dynamics> are 0
  too). The URDF's effort and velocity limits are not enforced by rapier either, so they are left
  out.
- Every <collision> shape becomes a geom (box, cylinder, sphere; URDF cylinders lie along z as
  MuJoCo's do) with its origin. arm-sim switches off contacts between the arm's own links (the hubs
  overlap the tubes at the joints) and keeps contacts with anything else: here every arm geom has
  contype 1, conaffinity 0, so arm geoms never touch each other, and a scene's surfaces take
  contype 0, conaffinity 1. Friction 0.5 is rapier's default collider friction, which arm-sim keeps
  for the arm.
- No <visual> shapes (arm-sim builds no colliders from them either).
"""

import math
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent.parent


def floats(text, n=3, default=0.0):
    if text is None:
        return [default] * n
    vals = [float(v) for v in text.split()]
    if len(vals) != n:
        raise ValueError(f"expected {n} numbers, got {text!r}")
    return vals


def rpy_to_quat(rpy):
    """URDF roll-pitch-yaw (R = Rz(yaw) Ry(pitch) Rx(roll)) as a unit quaternion (w, x, y, z)."""
    r, p, y = (0.5 * a for a in rpy)
    cr, sr = math.cos(r), math.sin(r)
    cp, sp = math.cos(p), math.sin(p)
    cy, sy = math.cos(y), math.sin(y)
    return [
        cr * cp * cy + sr * sp * sy,
        sr * cp * cy - cr * sp * sy,
        cr * sp * cy + sr * cp * sy,
        cr * cp * sy - sr * sp * cy,
    ]


def fmt(vals):
    out = []
    for v in vals:
        if abs(v) < 1e-15:
            v = 0.0
        out.append(repr(float(v)) if v != int(v) else str(int(v)))
    return " ".join(out)


def origin_attrs(elem):
    """pos / quat attributes of a URDF <origin> (omitted when zero / identity)."""
    attrs = {}
    o = elem.find("origin") if elem is not None else None
    xyz = floats(o.get("xyz") if o is not None else None)
    rpy = floats(o.get("rpy") if o is not None else None)
    if any(xyz):
        attrs["pos"] = fmt(xyz)
    if any(rpy):
        attrs["quat"] = fmt([round(q, 15) for q in rpy_to_quat(rpy)])
    return attrs


def attr_str(attrs):
    return " ".join(f'{k}="{v}"' for k, v in attrs.items())


def geom_lines(link, indent):
    lines = []
    for k, col in enumerate(link.findall("collision")):
        g = col.find("geometry")
        attrs = {"name": f"{link.get('name')}_collision{k}" if k else f"{link.get('name')}_collision"}
        shape = list(g)[0]
        if shape.tag == "box":
            size = floats(shape.get("size"))
            attrs["type"] = "box"
            attrs["size"] = fmt([0.5 * s for s in size])
        elif shape.tag == "cylinder":
            attrs["type"] = "cylinder"
            attrs["size"] = fmt([float(shape.get("radius")), 0.5 * float(shape.get("length"))])
        elif shape.tag == "sphere":
            attrs["type"] = "sphere"
            attrs["size"] = fmt([float(shape.get("radius"))])
        else:
            raise ValueError(f"link {link.get('name')}: collision shape {shape.tag} not supported")
        attrs.update(origin_attrs(col))
        attrs["class"] = "arm"
        lines.append(f"{indent}<geom {attr_str(attrs)}/>")
    return lines


def inertial_line(link, indent):
    inert = link.find("inertial")
    if inert is None:
        return []
    attrs = origin_attrs(inert)
    if "pos" not in attrs:
        attrs["pos"] = "0 0 0"
    attrs["mass"] = fmt([float(inert.find("mass").get("value"))])
    i = inert.find("inertia")
    get = lambda n: float(i.get(n, "0"))
    # MuJoCo's order: ixx iyy izz ixy ixz iyz.
    attrs["fullinertia"] = fmt([get("ixx"), get("iyy"), get("izz"), get("ixy"), get("ixz"), get("iyz")])
    return [f"{indent}<inertial {attr_str(attrs)}/>"]


def convert(urdf_path, model_name=None):
    robot = ET.parse(urdf_path).getroot()
    links = {l.get("name"): l for l in robot.findall("link")}
    joints = robot.findall("joint")
    children = {}
    child_links = set()
    for j in joints:
        children.setdefault(j.find("parent").get("link"), []).append(j)
        child_links.add(j.find("child").get("link"))
    roots = [n for n in links if n not in child_links]
    if len(roots) != 1:
        raise ValueError(f"expected one root link, found {roots}")
    name = model_name or robot.get("name")

    out = [
        f'<!-- {name}.xml: {Path(urdf_path).name} in MJCF, written by urdf_to_mjcf.py (do not edit by hand:',
        "     edit the URDF and run `python examples/mujoco/urdf_to_mjcf.py`). Masses, inertia",
        "     tensors, joint axes, limits and collision shapes are the URDF's; see the script's doc for",
        "     how each maps onto arm-sim's rapier model. Euler integrator at 1 ms: the integrator",
        "     sea_joint.mujoco.SeaActuators needs. -->",
        f'<mujoco model="{name}">',
        '  <compiler angle="radian" autolimits="true" inertiafromgeom="false"/>',
        '  <option timestep="0.001" integrator="Euler" gravity="0 0 -9.81"/>',
        "  <default>",
        '    <joint damping="0" armature="0" frictionloss="0"/>',
        '    <default class="arm">',
        '      <geom contype="1" conaffinity="0" friction="0.5 0.005 0.0001" rgba="0.7 0.7 0.75 1"/>',
        "    </default>",
        "  </default>",
        "  <worldbody>",
    ]

    def emit_body(link_name, joint, indent):
        link = links[link_name]
        lines = []
        pad = "  " * indent
        battrs = {"name": link_name}
        if joint is not None:
            battrs.update(origin_attrs(joint))
        lines.append(f"{pad}<body {attr_str(battrs)}>")
        inner = pad + "  "
        lines += inertial_line(link, inner)
        if joint is not None:
            jt = joint.get("type")
            if jt not in ("revolute", "continuous", "fixed"):
                raise ValueError(f"joint {joint.get('name')}: type {jt} not supported")
            if jt != "fixed":
                axis = floats(joint.find("axis").get("xyz") if joint.find("axis") is not None else "1 0 0")
                jattrs = {"name": joint.get("name"), "type": "hinge", "axis": fmt(axis)}
                lim = joint.find("limit")
                if jt == "revolute" and lim is not None:
                    jattrs["range"] = fmt([float(lim.get("lower", "0")), float(lim.get("upper", "0"))])
                dyn = joint.find("dynamics")
                if dyn is not None:
                    d, f = float(dyn.get("damping", "0")), float(dyn.get("friction", "0"))
                    if d or f:
                        jattrs["damping"] = fmt([d])
                        jattrs["frictionloss"] = fmt([f])
                lines.append(f"{inner}<joint {attr_str(jattrs)}/>")
        lines += geom_lines(link, inner)
        for cj in children.get(link_name, []):
            lines += emit_body(cj.find("child").get("link"), cj, indent + 1)
        lines.append(f"{pad}</body>")
        return lines

    # The root link is fixed to the world: a body without a joint.
    out += emit_body(roots[0], None, 2)
    out += ["  </worldbody>", "</mujoco>", ""]
    return "\n".join(out)


def main(argv):
    urdf = Path(argv[1]) if len(argv) > 1 else ROOT / "models" / "cog_arm.urdf"
    dest = Path(argv[2]) if len(argv) > 2 else HERE / "cog_arm.xml"
    dest.write_text(convert(urdf))
    print(f"wrote {dest}")


if __name__ == "__main__":
    main(sys.argv)
