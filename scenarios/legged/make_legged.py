#!/usr/bin/env python3
"""Writes the legged examples of scenarios/legged/: two robots of this
project's own (quadruped.urdf, biped.urdf) and the joint trajectories that
keep their stance feet planted while the body moves (CSV, by closed-form
inverse kinematics). Run from anywhere: `python3 scenarios/legged/make_legged.py`.

The quadruped's masses and dimensions follow the published figures of the
Unitree A1 (trunk 4.713 kg; hip 0.696, thigh 1.013, calf 0.166 kg; hips at
x = ±0.183, y = ±0.047 m; thigh offset 0.08505 m; thigh and calf 0.2 m; foot
sphere r = 0.02 m); its shapes and inertias are boxes of this file. The biped
is made up: a 10 kg pelvis on two 5-joint legs with flat box feet.
"""
import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))


def box_inertia(m, a, b, c):
    return (m * (b * b + c * c) / 12, m * (a * a + c * c) / 12, m * (a * a + b * b) / 12)


def link(name, m, size, com=(0, 0, 0), collision=None):
    ixx, iyy, izz = box_inertia(m, *size)
    col = ""
    if collision:
        col = f"\n    <collision><origin xyz=\"{collision[1]}\"/><geometry>{collision[0]}</geometry></collision>"
    return (f"  <link name=\"{name}\">\n    <inertial><origin xyz=\"{com[0]} {com[1]} {com[2]}\"/>"
            f"<mass value=\"{m}\"/>\n      <inertia ixx=\"{ixx:.6g}\" ixy=\"0\" ixz=\"0\" iyy=\"{iyy:.6g}\" iyz=\"0\" izz=\"{izz:.6g}\"/>"
            f"</inertial>{col}\n  </link>\n")


def joint(name, kind, parent, child, xyz, axis=None):
    ax = f"<axis xyz=\"{axis}\"/>" if axis else ""
    lim = "<limit lower=\"-3.2\" upper=\"3.2\" effort=\"50\" velocity=\"20\"/>" if kind == "revolute" else ""
    return (f"  <joint name=\"{name}\" type=\"{kind}\"><parent link=\"{parent}\"/><child link=\"{child}\"/>"
            f"<origin xyz=\"{xyz[0]} {xyz[1]} {xyz[2]}\"/>{ax}{lim}</joint>\n")


# ---------------------------------------------------------------- quadruped
HIP_X, HIP_Y, THIGH_OFFSET, L1, L2, FOOT_R = 0.183, 0.047, 0.08505, 0.2, 0.2, 0.02
LEGS = {"FR": (1, -1), "FL": (1, 1), "RR": (-1, -1), "RL": (-1, 1)}
STAND = (0.0, 0.8, -1.6)  # abduction, thigh, calf (rad)


def quadruped_urdf():
    s = "<?xml version=\"1.0\"?>\n<!-- Written by make_legged.py (masses and dimensions after the Unitree A1). -->\n<robot name=\"quadruped\">\n"
    s += link("trunk", 4.713, (0.267, 0.194, 0.114), collision=("<box size=\"0.267 0.194 0.114\"/>", "0 0 0"))
    for leg, (sx, sy) in LEGS.items():
        s += joint(f"{leg}_hip_joint", "revolute", "trunk", f"{leg}_hip", (sx * HIP_X, sy * HIP_Y, 0), "1 0 0")
        s += link(f"{leg}_hip", 0.696, (0.08, 0.08, 0.08))
        s += joint(f"{leg}_thigh_joint", "revolute", f"{leg}_hip", f"{leg}_thigh", (0, sy * THIGH_OFFSET, 0), "0 1 0")
        s += link(f"{leg}_thigh", 1.013, (0.04, 0.03, L1), com=(0, 0, -L1 / 2))
        s += joint(f"{leg}_calf_joint", "revolute", f"{leg}_thigh", f"{leg}_calf", (0, 0, -L1), "0 1 0")
        s += link(f"{leg}_calf", 0.166, (0.02, 0.02, L2), com=(0, 0, -L2 / 2))
        s += joint(f"{leg}_foot_fixed", "fixed", f"{leg}_calf", f"{leg}_foot", (0, 0, -L2))
        s += link(f"{leg}_foot", 0.06, (0.04, 0.04, 0.04),
                  collision=(f"<sphere radius=\"{FOOT_R}\"/>", "0 0 0"))
    return s + "</robot>\n"


def planar_ik(u, v, l1, l2):
    """Thigh and knee angles with l1 (sin t1, cos t1) + l2 (sin t12, cos t12) = (u, v), knee bent back."""
    c2 = (u * u + v * v - l1 * l1 - l2 * l2) / (2 * l1 * l2)
    t2 = -math.acos(max(-1.0, min(1.0, c2)))
    t1 = math.atan2(u, v) - math.atan2(l2 * math.sin(t2), l1 + l2 * math.cos(t2))
    return t1, t2


def quadruped_leg_ik(p, sy):
    """(abduction, thigh, calf) putting the foot centre at p, relative to the hip joint, trunk axes."""
    px, py, pz = p
    w = sy * THIGH_OFFSET
    qz = -math.sqrt(py * py + pz * pz - w * w)
    a = math.atan2(pz, py) - math.atan2(qz, w)
    t1, t2 = planar_ik(-px, -qz, L1, L2)
    return a, t1, t2


def quadruped_foot(angles, sy):
    a, t1, t2 = angles
    qx = -L1 * math.sin(t1) - L2 * math.sin(t1 + t2)
    qz = -L1 * math.cos(t1) - L2 * math.cos(t1 + t2)
    y, z = sy * THIGH_OFFSET, qz
    return (qx, y * math.cos(a) - z * math.sin(a), y * math.sin(a) + z * math.cos(a))


def smooth(s):
    """The quintic blend of thesis eq. 5.32, 0 → 1 with zero end rates."""
    s = max(0.0, min(1.0, s))
    return s ** 3 * (10 - 15 * s + 6 * s * s)


def write_csv(path, names, rows):
    with open(path, "w") as f:
        f.write("t," + ",".join(names) + "\n")
        for r in rows:
            f.write(",".join(f"{x:.12g}" for x in r) + "\n")


def quadruped_step():
    """The static-gait step in two motions, 10 ms samples. Step 1 (1.5 s):
    the trunk moves 80 % of the way towards the centroid of the FR, FL, RR
    feet, every foot planted. Step 2 (1 s): RL lifts 6 cm while the trunk
    holds there."""
    stand_z = -quadruped_foot(STAND, 1)[2] + FOOT_R
    feet = {}
    for leg, (sx, sy) in LEGS.items():
        f = quadruped_foot(STAND, sy)
        feet[leg] = (sx * HIP_X + f[0], sy * HIP_Y + f[1], stand_z + f[2])
    tri = [feet[k] for k in ("FR", "FL", "RR")]
    target = [sum(p[i] for p in tri) / 3 for i in range(2)]
    shift = (0.8 * target[0], 0.8 * target[1])
    names = []
    for leg in LEGS:
        names += [f"{leg}_hip_joint", f"{leg}_thigh_joint", f"{leg}_calf_joint"]
    names += ["base_x", "base_y"]

    def row(t, b, lift):
        dx, dy = shift[0] * b, shift[1] * b
        r = [t]
        for leg, (sx, sy) in LEGS.items():
            fx, fy, fz = feet[leg]
            if leg == "RL":
                fz += lift
            p = (fx - dx - sx * HIP_X, fy - dy - sy * HIP_Y, fz - stand_z)
            r += list(quadruped_leg_ik(p, sy))
        return r + [dx, dy]

    shift_rows = [row(k * 0.01, smooth(k / 150), 0.0) for k in range(151)]
    lift_rows = [row(k * 0.01, 1.0, 0.06 * smooth(k / 100)) for k in range(101)]
    write_csv(os.path.join(HERE, "quadruped-step-1-shift.csv"), names, shift_rows)
    write_csv(os.path.join(HERE, "quadruped-step-2-lift.csv"), names, lift_rows)
    return stand_z, shift


# ---------------------------------------------------------------- biped
PELVIS_W, B1, B2, ANKLE_H = 0.09, 0.4, 0.4, 0.06
FOOT = (0.22, 0.12, 0.03)


def biped_urdf():
    s = "<?xml version=\"1.0\"?>\n<!-- Written by make_legged.py. -->\n<robot name=\"biped\">\n"
    s += link("pelvis", 10.0, (0.2, 0.3, 0.3), com=(0, 0, 0.1))
    for side, sy in (("l", 1), ("r", -1)):
        s += joint(f"{side}_hip_roll", "revolute", "pelvis", f"{side}_hip", (0, sy * PELVIS_W, 0), "1 0 0")
        s += link(f"{side}_hip", 0.8, (0.08, 0.08, 0.08))
        s += joint(f"{side}_hip_pitch", "revolute", f"{side}_hip", f"{side}_thigh", (0, 0, 0), "0 1 0")
        s += link(f"{side}_thigh", 3.0, (0.1, 0.1, B1), com=(0, 0, -B1 / 2))
        s += joint(f"{side}_knee", "revolute", f"{side}_thigh", f"{side}_shin", (0, 0, -B1), "0 1 0")
        s += link(f"{side}_shin", 2.0, (0.08, 0.08, B2), com=(0, 0, -B2 / 2))
        s += joint(f"{side}_ankle_pitch", "revolute", f"{side}_shin", f"{side}_ankle", (0, 0, -B2), "0 1 0")
        s += link(f"{side}_ankle", 0.3, (0.05, 0.05, 0.05))
        s += joint(f"{side}_ankle_roll", "revolute", f"{side}_ankle", f"{side}_foot", (0, 0, 0), "1 0 0")
        s += link(f"{side}_foot", 0.8, FOOT, com=(0.03, 0, -ANKLE_H + FOOT[2] / 2),
                  collision=(f"<box size=\"{FOOT[0]} {FOOT[1]} {FOOT[2]}\"/>", f"0.03 0 {-ANKLE_H + FOOT[2] / 2}"))
    return s + "</robot>\n"


def biped_leg_ik(v):
    """(hip roll, hip pitch, knee, ankle pitch, ankle roll) putting the ankle at v from the hip, foot flat."""
    vx, vy, vz = v
    phi = math.atan2(vy, -vz)
    r = math.hypot(vy, vz)
    t1, t2 = planar_ik(-vx, r, B1, B2)
    return phi, t1, t2, -(t1 + t2), -phi


def biped_motion(name, base, duration):
    """Feet planted under the hips at a 0.1 m knee-bent stance; `base(s)`
    gives the pelvis offset (dx, dy, dz) at s = t/duration."""
    t1, t2 = planar_ik(0.0, 0.76, B1, B2)  # a slightly bent stance
    stand_z = 0.76 + ANKLE_H
    names = []
    for side in ("l", "r"):
        names += [f"{side}_hip_roll", f"{side}_hip_pitch", f"{side}_knee", f"{side}_ankle_pitch", f"{side}_ankle_roll"]
    names += ["base_y", "base_z"]
    rows = []
    n = int(round(duration / 0.01))
    for k in range(n + 1):
        t = k * 0.01
        dx, dy, dz = base(smooth(t / duration))
        row = [t]
        for side, sy in (("l", 1), ("r", -1)):
            ankle = (0.0, sy * PELVIS_W, ANKLE_H)  # world, under the hip
            v = (ankle[0] - dx, ankle[1] - dy - sy * PELVIS_W, ankle[2] - (stand_z + dz))
            row += list(biped_leg_ik(v))
        rows.append(row + [dy, dz])
    write_csv(os.path.join(HERE, f"{name}.csv"), names, rows)
    return stand_z


if __name__ == "__main__":
    with open(os.path.join(HERE, "quadruped.urdf"), "w") as f:
        f.write(quadruped_urdf())
    with open(os.path.join(HERE, "biped.urdf"), "w") as f:
        f.write(biped_urdf())
    z, shift = quadruped_step()
    print(f"quadruped trunk height {z:.12g} m, step shift {shift[0]:.6g}, {shift[1]:.6g} m")
    z = biped_motion("biped-squat", lambda s: (0.0, 0.0, -0.15 * s), 2.0)
    biped_motion("biped-weight-shift", lambda s: (0.0, 0.08 * s, 0.0), 2.0)
    print(f"biped pelvis height {z:.12g} m")
