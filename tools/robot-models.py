#!/usr/bin/env python3
"""Writes the mesh-free URDF and MJCF twins of the UR5e and the KUKA LBR iiwa 14 in models/.

Each arm is one table of published numbers (the sources are named beside each table and in the
files' header comments); both files of a pair are written from the same table, so the KDL model
(URDF) and the MuJoCo model (MJCF) state the same equations. `--check` compares the files in
models/ with what this script would write and exits 1 on a difference (a test in make test).

    tools/robot-models.py            rewrite models/ur5e.* and models/iiwa14.*
    tools/robot-models.py --check    the shipped files are this script's output
"""
import math
import sys
from pathlib import Path

HALF_PI = math.pi / 2


def deg(v):
    return math.radians(v)


def num(v):
    """A number as short as it reads back exactly (repr), without a negative zero."""
    if v == 0:
        return "0"
    return repr(float(v)).removesuffix(".0") if float(v).is_integer() else repr(float(v))


def vec(v):
    return " ".join(num(x) for x in v)


def rot_x(a):
    c, s = math.cos(a), math.sin(a)
    return [[1, 0, 0], [0, c, -s], [0, s, c]]


def rpy_matrix(r, p, y):
    """URDF's rpy: R = Rz(y) Ry(p) Rx(r)."""
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    return [[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
            [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
            [-sp, cp * sr, cp * cr]]


def quat_of_rpy(r, p, y):
    """(w, x, y, z) of Rz(y) Ry(p) Rx(r), as MuJoCo's body quat."""
    cr, sr = math.cos(r / 2), math.sin(r / 2)
    cp, sp = math.cos(p / 2), math.sin(p / 2)
    cy, sy = math.cos(y / 2), math.sin(y / 2)
    q = (cr * cp * cy + sr * sp * sy, sr * cp * cy - cr * sp * sy,
         cr * sp * cy + sr * cp * sy, cr * cp * sy - sr * sp * cy)
    return tuple(0.0 if abs(x) < 1e-15 else x for x in q)  # cos(pi/2)'s roundoff is not a rotation


def matvec(R, v):
    return [sum(R[i][k] * v[k] for k in range(3)) for i in range(3)]


def rotate_inertia(R, I):
    """R I R^T for I = (ixx, iyy, izz, ixy, ixz, iyz); entries below 1e-15 of roundoff set to 0."""
    M = [[I[0], I[3], I[4]], [I[3], I[1], I[5]], [I[4], I[5], I[2]]]
    RM = [[sum(R[i][k] * M[k][j] for k in range(3)) for j in range(3)] for i in range(3)]
    out = [[sum(RM[i][k] * R[j][k] for k in range(3)) for j in range(3)] for i in range(3)]
    clean = [[round(out[i][j], 12) for j in range(3)] for i in range(3)]
    return (clean[0][0], clean[1][1], clean[2][2], clean[0][1], clean[0][2], clean[1][2])


# ---------------------------------------------------------------------------------------------
# UR5e. Sources:
#  - kinematics (standard DH: d, a, alpha), masses and centres of mass in each DH frame:
#    Universal Robots, "DH parameters for calculations of kinematics and dynamics" (support
#    article, universal-robots.com), the UR5e rows;
#  - inertia tensors about each centre of mass, in axes parallel to that DH frame:
#    UniversalRobots/Universal_Robots_ROS2_Description, config/ur5e/physical_parameters.yaml
#    (whose rotations undo its link frames' turn from the DH frames);
#  - joint limits (position, velocity, torque): the same repository's config/ur5e/joint_limits.yaml
#    (from the UR5e user manual and UR's "Max. joint torques" article); the elbow's +-180 deg is
#    the physical range, the others +-360 deg.
UR5E = {
    "name": "ur5e",
    "title": "Universal Robots UR5e, 6 joints, mesh-free",
    "joints": ["shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint", "wrist_1_joint", "wrist_2_joint",
               "wrist_3_joint"],
    "links": ["shoulder_link", "upper_arm_link", "forearm_link", "wrist_1_link", "wrist_2_link", "wrist_3_link"],
    "d": [0.1625, 0.0, 0.0, 0.1333, 0.0997, 0.0996],
    "a": [0.0, -0.425, -0.3922, 0.0, 0.0, 0.0],
    "alpha": [HALF_PI, 0.0, 0.0, HALF_PI, -HALF_PI, 0.0],
    "mass": [3.761, 8.058, 2.846, 1.37, 1.3, 0.365],
    "com_dh": [(0.0, -0.02561, 0.00193), (0.2125, 0.0, 0.11336), (0.15, 0.0, 0.0265),
               (0.0, -0.0018, 0.01634), (0.0, 0.0018, 0.01634), (0.0, 0.0, -0.001159)],
    # (ixx, iyy, izz, ixy, ixz, iyz) about the centre of mass, axes of DH frame i
    "inertia_dh": [(0.0070021, 0.00648091, 0.00657286, 0.00000073, -0.00001053, 0.00049994),
                   (0.01505885, 0.33388086, 0.33247207, -0.000054, 0.00000563, -0.00000181),
                   (0.00399632, 0.07879254, 0.0784851, -0.00001365, 0.00137272, -0.0000066),
                   (0.00165491, 0.00135962, 0.00126279, -0.00000282, -0.00000438, 0.00010157),
                   (0.00135617, 0.00127827, 0.00096614, -0.00000274, 0.00000444, -0.00005048),
                   (0.00018694, 0.00018908, 0.00025756, 0.00000006, -0.00000017, -0.00000092)],
    "lower": [deg(-360), deg(-360), deg(-180), deg(-360), deg(-360), deg(-360)],
    "upper": [deg(360), deg(360), deg(180), deg(360), deg(360), deg(360)],
    "velocity": [math.pi] * 6,
    "effort": [150.0, 150.0, 150.0, 28.0, 28.0, 28.0],
    "flange": "tool0",
}


def ur5e_chain(arm):
    """Standard DH as a URDF chain: link i's frame is DH frame i-1 turned by q_i about its z, so
    joint i+1's origin in link i is Tz(d_i) Tx(a_i) Rx(alpha_i) and link i's centre of mass is
    that origin plus Rx(alpha_i) times the published centre of mass in DH frame i."""
    chain = []
    for i in range(6):
        origin = ((0.0, 0.0, 0.0), (0.0, 0.0, 0.0)) if i == 0 else \
            ((arm["a"][i - 1], 0.0, arm["d"][i - 1]), (arm["alpha"][i - 1], 0.0, 0.0))
        R = rot_x(arm["alpha"][i])
        c = matvec(R, arm["com_dh"][i])
        com = tuple(round(x, 12) for x in (arm["a"][i] + c[0], c[1], arm["d"][i] + c[2]))
        chain.append({"joint": arm["joints"][i], "link": arm["links"][i], "origin": origin,
                      "lower": arm["lower"][i], "upper": arm["upper"][i], "velocity": arm["velocity"][i],
                      "effort": arm["effort"][i], "mass": arm["mass"][i], "com": com,
                      "inertia": rotate_inertia(R, arm["inertia_dh"][i])})
    flange = ((arm["a"][5], 0.0, arm["d"][5]), (arm["alpha"][5], 0.0, 0.0))
    return chain, flange


# ---------------------------------------------------------------------------------------------
# KUKA LBR iiwa 14 R820. Sources:
#  - kinematics: KUKA's published dimensions (0.36 m from the base to joint 2, 0.42 m to joint 4,
#    0.40 m to joint 6, 0.126 m to the flange), split at the joints' frames as in
#    RobotLocomotion/drake, manipulation/models/iiwa_description/urdf/iiwa14_no_collision.urdf
#    (0.1575 + 0.2025, 0.2045 + 0.2155, 0.1845 + 0.2155, 0.081 + 0.045), whose link frames the
#    inertias below are given in;
#  - joint limits: KUKA, "LBR iiwa" brochure (axis data: ranges +-170, +-120, +-170, +-120,
#    +-170, +-120, +-175 deg; maximum torques 320, 320, 176, 176, 110, 40, 40 N m; maximum
#    velocities 85, 85, 100, 75, 130, 135, 135 deg/s), as tabulated in Drake's
#    iiwa_description/README.md;
#  - masses, centres of mass, inertias of links 1-7: Drake's iiwa14_no_collision.urdf (KUKA
#    publishes no link inertias; Drake's masses are adjusted from KUKA's CAD values, as its
#    comments say). Link 0 (the base) does not move: its inertia is left out.
IIWA14 = {
    "name": "iiwa14",
    "title": "KUKA LBR iiwa 14 R820, 7 joints, mesh-free",
    "base": "iiwa_link_0",
    "flange": "iiwa_flange",
    "joints": [  # name, child link, origin xyz, origin rpy
        ("iiwa_joint_1", "iiwa_link_1", (0, 0, 0.1575), (0, 0, 0)),
        ("iiwa_joint_2", "iiwa_link_2", (0, 0, 0.2025), (HALF_PI, 0, math.pi)),
        ("iiwa_joint_3", "iiwa_link_3", (0, 0.2045, 0), (HALF_PI, 0, math.pi)),
        ("iiwa_joint_4", "iiwa_link_4", (0, 0, 0.2155), (HALF_PI, 0, 0)),
        ("iiwa_joint_5", "iiwa_link_5", (0, 0.1845, 0), (-HALF_PI, math.pi, 0)),
        ("iiwa_joint_6", "iiwa_link_6", (0, 0, 0.2155), (HALF_PI, 0, 0)),
        ("iiwa_joint_7", "iiwa_link_7", (0, 0.081, 0), (-HALF_PI, math.pi, 0)),
    ],
    "range_deg": [170, 120, 170, 120, 170, 120, 175],
    "velocity_deg": [85, 85, 100, 75, 130, 135, 135],
    "effort": [320.0, 320.0, 176.0, 176.0, 110.0, 40.0, 40.0],
    "mass": [5.76, 6.35, 3.5, 3.5, 3.5, 1.8, 1.2],
    "com": [(0, -0.03, 0.12), (0.0003, 0.059, 0.042), (0, 0.03, 0.13), (0, 0.067, 0.034), (0.0001, 0.021, 0.076),
            (0, 0.0006, 0.0004), (0, 0, 0.02)],
    "inertia": [(0.033, 0.0333, 0.0123), (0.0305, 0.0304, 0.011), (0.025, 0.0238, 0.0076), (0.017, 0.0164, 0.006),
                (0.01, 0.0087, 0.00449), (0.0049, 0.0047, 0.0036), (0.001, 0.001, 0.001)],
    "flange_xyz": (0, 0, 0.045),
}


def iiwa_chain(arm):
    chain = []
    for i, (joint, link, xyz, rpy) in enumerate(arm["joints"]):
        ixx, iyy, izz = arm["inertia"][i]
        chain.append({"joint": joint, "link": link, "origin": (xyz, rpy), "lower": -deg(arm["range_deg"][i]),
                      "upper": deg(arm["range_deg"][i]), "velocity": deg(arm["velocity_deg"][i]),
                      "effort": arm["effort"][i], "mass": arm["mass"][i], "com": arm["com"][i],
                      "inertia": (ixx, iyy, izz, 0.0, 0.0, 0.0)})
    return chain, (arm["flange_xyz"], (0, 0, 0))


# ---------------------------------------------------------------------------------------------

def header(arm, last, sources):
    return (f"<!-- {arm['title']}. Written by tools/robot-models.py from published\n"
            f"     numbers (do not edit by hand: change the script's table and rerun it). Sources:\n"
            + "".join(f"     - {s}\n" for s in sources) +
            "     Left out on purpose: meshes, joint damping and friction, armature and the base's inertia (it\n"
            "     does not move), so that H and h are the rigid links only and the URDF (KDL) and the MJCF\n"
            f"     (MuJoCo) are the same equations.\n     {last} -->\n")


def urdf(arm, chain, flange, sources, base):
    out = ['<?xml version="1.0"?>\n', header(arm, f"The MJCF twin: models/{arm['name']}.xml; the tip link {arm['flange']} is the flange.", sources),
           f'<robot name="{arm["name"]}">\n', f'  <link name="{base}"/>\n']
    parent = base
    for c in chain:
        xyz, rpy = c["origin"]
        ixx, iyy, izz, ixy, ixz, iyz = c["inertia"]
        out += [f'  <joint name="{c["joint"]}" type="revolute">\n',
                f'    <parent link="{parent}"/>\n', f'    <child link="{c["link"]}"/>\n',
                f'    <origin xyz="{vec(xyz)}" rpy="{vec(rpy)}"/>\n', '    <axis xyz="0 0 1"/>\n',
                f'    <limit lower="{num(c["lower"])}" upper="{num(c["upper"])}" velocity="{num(c["velocity"])}" '
                f'effort="{num(c["effort"])}"/>\n', '  </joint>\n',
                f'  <link name="{c["link"]}">\n', '    <inertial>\n',
                f'      <origin xyz="{vec(c["com"])}" rpy="0 0 0"/>\n', f'      <mass value="{num(c["mass"])}"/>\n',
                f'      <inertia ixx="{num(ixx)}" iyy="{num(iyy)}" izz="{num(izz)}" ixy="{num(ixy)}" ixz="{num(ixz)}" '
                f'iyz="{num(iyz)}"/>\n', '    </inertial>\n', '  </link>\n']
        parent = c["link"]
    xyz, rpy = flange
    out += [f'  <joint name="{arm["flange"]}_joint" type="fixed">\n', f'    <parent link="{parent}"/>\n',
            f'    <child link="{arm["flange"]}"/>\n', f'    <origin xyz="{vec(xyz)}" rpy="{vec(rpy)}"/>\n',
            '  </joint>\n', f'  <link name="{arm["flange"]}"/>\n', '</robot>\n']
    return "".join(out)


def mjcf(arm, chain, flange, sources):
    out = [header(arm, f"The URDF twin: models/{arm['name']}.urdf; the site {arm['flange']} is the flange (the URDF's tip\n     link). The capsules are for looking only (no mass, no contacts).", sources),
           f'<mujoco model="{arm["name"]}">\n',
           '  <compiler angle="radian" inertiafromgeom="false" autolimits="true"/>\n',
           '  <default>\n',
           '    <geom type="capsule" size="0.04" contype="0" conaffinity="0" rgba="0.9 0.9 0.9 1"/>\n',
           '  </default>\n', '  <worldbody>\n']
    depth = 2
    for i, c in enumerate(chain):
        xyz, rpy = c["origin"]
        q = quat_of_rpy(*rpy)
        pad = "  " * depth
        quat = "" if rpy == (0, 0, 0) or tuple(rpy) == (0.0, 0.0, 0.0) else f' quat="{vec(q)}"'
        ixx, iyy, izz, ixy, ixz, iyz = c["inertia"]
        inertia = (f'diaginertia="{vec((ixx, iyy, izz))}"' if (ixy, ixz, iyz) == (0, 0, 0)
                   else f'fullinertia="{vec((ixx, iyy, izz, ixy, ixz, iyz))}"')
        nxt = chain[i + 1]["origin"][0] if i + 1 < len(chain) else flange[0]
        out += [f'{pad}<body name="{c["link"]}" pos="{vec(xyz)}"{quat}>\n',
                f'{pad}  <joint name="{c["joint"]}" type="hinge" axis="0 0 1" range="{num(c["lower"])} {num(c["upper"])}"/>\n',
                f'{pad}  <inertial pos="{vec(c["com"])}" mass="{num(c["mass"])}" {inertia}/>\n']
        if any(abs(x) > 0 for x in nxt):
            out.append(f'{pad}  <geom fromto="0 0 0 {vec(nxt)}"/>\n')
        else:
            out.append(f'{pad}  <geom type="sphere" size="0.06"/>\n')
        depth += 1
    xyz, rpy = flange
    q = quat_of_rpy(*rpy)
    quat = "" if all(x == 0 for x in rpy) else f' quat="{vec(q)}"'
    out.append(f'{"  " * depth}<site name="{arm["flange"]}" pos="{vec(xyz)}"{quat}/>\n')
    for d in range(depth - 1, 1, -1):
        out.append(f'{"  " * d}</body>\n')
    out += ['  </worldbody>\n', '  <actuator>\n']
    for c in chain:
        out.append(f'    <motor name="{c["joint"]}_motor" joint="{c["joint"]}" ctrlrange="{num(-c["effort"])} '
                   f'{num(c["effort"])}"/>\n')
    out += ['  </actuator>\n', '</mujoco>\n']
    return "".join(out)


UR5E_SOURCES = [
    "kinematics (standard DH d, a, alpha), masses, centres of mass: Universal Robots, \"DH parameters\n"
    "       for calculations of kinematics and dynamics\" (universal-robots.com support article), UR5e;",
    "inertia tensors about the centres of mass: UniversalRobots/Universal_Robots_ROS2_Description,\n"
    "       config/ur5e/physical_parameters.yaml, turned into these link frames;",
    "joint limits (position, velocity, torque): the same repository's config/ur5e/joint_limits.yaml\n"
    "       (from the UR5e user manual and UR's \"Max. joint torques\" article).",
    "Link i's frame is DH frame i-1 turned by q_i; the flange tool0 is DH frame 6.",
]
IIWA_SOURCES = [
    "kinematics: KUKA's LBR iiwa 14 R820 dimensions (0.36, 0.42, 0.40, 0.126 m), split at the\n"
    "       joint frames of RobotLocomotion/drake, manipulation/models/iiwa_description/urdf/\n"
    "       iiwa14_no_collision.urdf;",
    "joint limits: KUKA's \"LBR iiwa\" brochure (ranges, maximum torques and velocities), as Drake's\n"
    "       iiwa_description/README.md tabulates them;",
    "masses, centres of mass, inertias of links 1-7: Drake's iiwa14_no_collision.urdf (KUKA publishes\n"
    "       no link inertias; Drake's masses are adjusted from KUKA's CAD values).",
    "The flange iiwa_flange is 0.045 m along link 7's z, with link 7's axes.",
]


def files():
    ur_chain, ur_flange = ur5e_chain(UR5E)
    iiwa, iiwa_flange = iiwa_chain(IIWA14)
    return {
        "ur5e.urdf": urdf(UR5E, ur_chain, ur_flange, UR5E_SOURCES, "base_link"),
        "ur5e.xml": mjcf(UR5E, ur_chain, ur_flange, UR5E_SOURCES),
        "iiwa14.urdf": urdf(IIWA14, iiwa, iiwa_flange, IIWA_SOURCES, IIWA14["base"]),
        "iiwa14.xml": mjcf(IIWA14, iiwa, iiwa_flange, IIWA_SOURCES),
    }


def main(argv):
    models = Path(__file__).resolve().parent.parent / "models"
    check = "--check" in argv
    stale = []
    for name, text in files().items():
        path = models / name
        if check:
            if not path.exists() or path.read_text() != text:
                stale.append(name)
        else:
            path.write_text(text)
            print(f"wrote {path}")
    if stale:
        print("tools/robot-models.py --check: models/" + ", models/".join(stale) +
              " differ from what tools/robot-models.py writes (run it, or edit its tables, not the files)")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
