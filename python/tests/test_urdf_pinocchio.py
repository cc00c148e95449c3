"""steadfast's ground loads of a URDF robot against pinocchio's.

Random kinematic trees (2-8 links; revolute, continuous, prismatic and fixed
joints; random origins, unit axes, masses, positive-definite inertias at
random inertial frames) move every joint along a random quintic (eq. 5.32).
steadfast's tree Newton-Euler (thesis §5.2-5.3, eqs. 5.10-5.31, generalised
to a tree) gives the ground reaction (F_R, M_O about O_0) per instant; with
the contacts listed, the contact geometry plays no role. pinocchio's RNEA on
the same URDF with a free-flyer root gives the wrench the base joint must
receive: tau[:6] = (f, n), in the base frame, about the base origin, which is
what the ground supplies, so F_R = R f and M_O = R n + p x F_R.

First with the base at rest at a random pose, then with a moving base
(``robot.base.kind = "trajectory"``): a quintic on each of its six
coordinates base_x ... base_yaw, offsets added to base_xyz / base_rpy.
"""

import math
import os

import numpy as np
import pytest

import steadfast as sf

try:
    import pinocchio as pin
except ImportError:
    if os.environ.get("STEADFAST_REQUIRE_PEERS"):
        raise
    pytest.skip("pinocchio (the `pin` wheel) is not installed", allow_module_level=True)

TREES = 30
G = 9.81  # steadfast's default g (URDF scenarios), along -z
RTOL = 1e-9
# The listed contacts: a square around the base, so that no contact comes
# from the geometry (the loads do not depend on the contacts).
SQUARE = [[0.2, 0.2, 0.0], [-0.2, 0.2, 0.0], [-0.2, -0.2, 0.0], [0.2, -0.2, 0.0]]


def rot(rpy):
    """URDF roll-pitch-yaw: R = Rz(yaw) Ry(pitch) Rx(roll)."""
    r, p, y = rpy
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    return rz @ ry @ rx


def quintic(q0, qf, t_f, t):
    """Eq. (5.32) and its rates: q0 + (qf - q0)(10 s^3 - 15 s^4 + 6 s^5), s = t / t_f,
    held at qf after t_f."""
    if t >= t_f:
        return qf, 0.0, 0.0
    s, d = t / t_f, qf - q0
    return (q0 + d * (10 * s**3 - 15 * s**4 + 6 * s**5),
            d * (30 * s**2 - 60 * s**3 + 30 * s**4) / t_f,
            d * (60 * s - 180 * s**2 + 120 * s**3) / t_f**2)


def f(x):
    return repr(float(x))


def vec(v):
    return " ".join(f(x) for x in v)


def random_tree(rng, k):
    """URDF text of tree `k`, its moving joints {name: kind}, its mass (kg)
    and a length scale (m: how far from the base origin a mass can be, but
    for the reach of prismatic joints)."""
    n = int(rng.integers(2, 9))
    links, joints, moving = [], [], {}
    scale = total = 0.0
    for i in range(n):
        mass = rng.uniform(0.1, 5.0)
        total += mass
        # Principal moments of point masses (a + b >= c for every pair: realisable),
        # turned by a random rotation, at a random inertial frame.
        x, y, z = rng.uniform(0.001, 0.05, 3)
        q, _ = np.linalg.qr(rng.normal(size=(3, 3)))
        inertia = q @ np.diag([y + z, x + z, x + y]) @ q.T
        xyz = rng.uniform(-0.2, 0.2, 3)
        scale += np.linalg.norm(xyz)
        (ixx, ixy, ixz), (_, iyy, iyz), (_, _, izz) = inertia
        links.append(
            f'<link name="l{i}"><inertial><origin xyz="{vec(xyz)}" rpy="{vec(rng.uniform(-math.pi, math.pi, 3))}"/>'
            f'<mass value="{f(mass)}"/><inertia ixx="{f(ixx)}" ixy="{f(ixy)}" ixz="{f(ixz)}" iyy="{f(iyy)}" '
            f'iyz="{f(iyz)}" izz="{f(izz)}"/></inertial></link>'
        )
        if i == 0:
            continue
        kind = ["revolute", "continuous", "prismatic", "fixed"][int(rng.integers(4))]
        axis = rng.normal(size=3)
        axis /= np.linalg.norm(axis)
        origin = rng.uniform(-0.3, 0.3, 3)
        scale += np.linalg.norm(origin)
        name = f"j{i}"
        limit = '<limit lower="-10" upper="10" effort="100" velocity="100"/>' if kind in ("revolute", "prismatic") else ""
        joints.append(
            f'<joint name="{name}" type="{kind}"><parent link="l{int(rng.integers(i))}"/><child link="l{i}"/>'
            f'<origin xyz="{vec(origin)}" rpy="{vec(rng.uniform(-math.pi, math.pi, 3))}"/>'
            f'<axis xyz="{vec(axis)}"/>{limit}</joint>'
        )
        if kind != "fixed":
            moving[name] = kind
    return f'<robot name="tree{k}">' + "".join(links + joints) + "</robot>", moving, total, scale


def random_motion(rng, moving):
    """A quintic per moving joint: rad, or m for a prismatic joint."""
    out = {}
    for name, kind in moving.items():
        span = 0.3 if kind == "prismatic" else 2.5
        out[name] = {"q0": rng.uniform(-span, span), "qf": rng.uniform(-span, span), "t_f": rng.uniform(0.3, 1.5)}
    return out


def pin_model(urdf):
    model = pin.buildModelFromXML(urdf, pin.JointModelFreeFlyer())
    model.gravity.linear = np.array([0.0, 0.0, -G])
    return model, model.createData()


def pin_ground_reaction(model, data, base, motion, t):
    """(F_R, M_O) from pinocchio's RNEA at t. `base` gives the base pose, its
    velocity and acceleration in F_0 (p, R, dp, ddp, w, dw); the free-flyer's
    v is (R^T dp, R^T w) and a its spatial acceleration
    (R^T ddp - (R^T w) x (R^T dp), R^T dw), both in the base frame."""
    p, r, dp, ddp, w, dw = base(t)
    q = pin.neutral(model)
    v = np.zeros(model.nv)
    a = np.zeros(model.nv)
    q[:3] = p
    q[3:7] = pin.Quaternion(r).coeffs()  # x, y, z, w
    vl, wl = r.T @ dp, r.T @ w
    v[:3], v[3:6] = vl, wl
    a[:3], a[3:6] = r.T @ ddp - np.cross(wl, vl), r.T @ dw
    for name, m in motion.items():
        j = model.joints[model.getJointId(name)]
        qj, vj, aj = quintic(m["q0"], m["qf"], m["t_f"], t)
        if j.nq == 2:  # continuous: (cos, sin) of the angle
            q[j.idx_q], q[j.idx_q + 1] = math.cos(qj), math.sin(qj)
        else:
            q[j.idx_q] = qj
        v[j.idx_v], a[j.idx_v] = vj, aj
    tau = pin.rnea(model, data, q, v, a)
    force = r @ tau[:3]
    return force, r @ tau[3:6] + np.cross(p, force)


def assert_loads_agree(urdf, sc_motion, base, total_mass, scale, t_f, **kw):
    sc = sf.urdf_scenario(urdf, motion=sc_motion, mu=0.5, n_d=20, t_f=t_f, contacts=SQUARE, **kw)
    got = sc.analyze(potential_only=True)
    model, data = pin_model(urdf)
    joint_motion = {k: v for k, v in sc_motion.items() if not k.startswith("base_")}
    weight = total_mass * G
    # Both read every link's mass (pinocchio lumps fixed joints' children).
    assert math.isclose(sum(i.mass for i in model.inertias), total_mass, rel_tol=1e-12)
    for k, t in enumerate(got["t"]):
        force, moment = pin_ground_reaction(model, data, base, joint_motion, t)
        np.testing.assert_allclose(got["F_R"][k], force, rtol=0, atol=RTOL * weight, err_msg=f"F_R at t={t}")
        np.testing.assert_allclose(got["M_O"][k], moment, rtol=0, atol=RTOL * weight * scale,
                                   err_msg=f"M_O at t={t}")
    return got


@pytest.mark.parametrize("k", range(TREES))
def test_ground_loads_of_a_random_tree_on_a_base_at_rest_equal_pinocchio(k):
    rng = np.random.default_rng(1000 + k)
    urdf, moving, total, scale = random_tree(rng, k)
    motion = random_motion(rng, moving)
    base_xyz = rng.uniform(-0.2, 0.2, 3)
    base_rpy = rng.uniform(-math.pi, math.pi, 3)
    r = rot(base_rpy)
    zero = np.zeros(3)

    def base(t):
        return base_xyz, r, zero, zero, zero, zero

    # The reach of a prismatic joint adds to the lever arms.
    scale += np.linalg.norm(base_xyz) + sum(0.3 for kind in moving.values() if kind == "prismatic") + 0.1
    got = assert_loads_agree(urdf, motion, base, total, scale, 1.6, base_xyz=base_xyz, base_rpy=base_rpy)
    # The loads moved (so the comparison is not one of weights alone) unless nothing moves.
    if moving:
        assert np.ptp(got["F_R"], axis=0).max() > 1e-6 * total * G


BASE = ["base_x", "base_y", "base_z", "base_roll", "base_pitch", "base_yaw"]


def moving_base(base_xyz, base_rpy, motion):
    """The base's pose, velocity and acceleration in F_0 at t, from quintic
    offsets on its six coordinates. With R = Rz(y) Ry(p) Rx(r), the angular
    velocity is w = y' e_z + p' a2 + r' a3 with a2 = Rz e_y, a3 = Rz Ry e_x;
    a2 turns at y' e_z and a3 at y' e_z + p' a2, which gives dw."""
    ez = np.array([0.0, 0.0, 1.0])

    def base(t):
        c = {n: quintic(motion[n]["q0"], motion[n]["qf"], motion[n]["t_f"], t) for n in BASE}
        p = base_xyz + np.array([c[n][0] for n in BASE[:3]])
        dp = np.array([c[n][1] for n in BASE[:3]])
        ddp = np.array([c[n][2] for n in BASE[:3]])
        (r, dr, ddr), (pi, dpi, ddpi), (y, dy, ddy) = [
            (base_rpy[i] + c[n][0], c[n][1], c[n][2]) for i, n in enumerate(BASE[3:])
        ]
        a2 = rot([0.0, 0.0, y]) @ np.array([0.0, 1.0, 0.0])
        a3 = rot([0.0, pi, y]) @ np.array([1.0, 0.0, 0.0])
        w = dy * ez + dpi * a2 + dr * a3
        dw = (ddy * ez + ddpi * a2 + dpi * np.cross(dy * ez, a2)
              + ddr * a3 + dr * np.cross(dy * ez + dpi * a2, a3))
        return p, rot([r, pi, y]), dp, ddp, w, dw

    return base


@pytest.mark.parametrize("k", range(TREES))
def test_ground_loads_of_a_random_tree_on_a_moving_base_equal_pinocchio(k):
    rng = np.random.default_rng(2000 + k)
    urdf, moving, total, scale = random_tree(rng, k)
    motion = random_motion(rng, moving)
    base_xyz = rng.uniform(-0.2, 0.2, 3)
    base_rpy = rng.uniform(-math.pi, math.pi, 3)
    base_motion = {
        n: {"q0": rng.uniform(-s, s), "qf": rng.uniform(-s, s), "t_f": rng.uniform(0.3, 1.5)}
        for n, s in zip(BASE, [0.3, 0.3, 0.3, 1.0, 1.0, 1.0])
    }
    scale += np.linalg.norm(base_xyz) + 0.9 + sum(0.3 for kind in moving.values() if kind == "prismatic") + 0.1
    got = assert_loads_agree(urdf, {**motion, **base_motion}, moving_base(base_xyz, base_rpy, base_motion),
                             total, scale, 1.6, base_xyz=base_xyz, base_rpy=base_rpy,
                             robot={"base": {"kind": "trajectory"}})
    assert set(BASE) <= set(got["joints"])
    # The base's own motion moves the loads, whatever the joints do.
    assert np.ptp(got["F_R"], axis=0).max() > 1e-3 * total * G


def test_a_held_base_coordinate_is_its_offset_zero():
    """A moving base whose coordinates have no trajectory stays at base_xyz,
    base_rpy: the loads equal the base at rest's."""
    rng = np.random.default_rng(7)
    urdf, moving, total, scale = random_tree(rng, 99)
    motion = random_motion(rng, moving)
    kw = dict(mu=0.5, n_d=10, t_f=1.0, contacts=SQUARE, base_xyz=[0.05, -0.1, 0.2], base_rpy=[0.3, -0.2, 1.0])
    rest = sf.urdf_scenario(urdf, motion=motion, **kw).analyze(potential_only=True)
    held = sf.urdf_scenario(urdf, motion=motion, robot={"base": {"kind": "trajectory"}}, **kw)
    held = held.analyze(potential_only=True)
    weight = total * G
    np.testing.assert_allclose(held["F_R"], rest["F_R"], rtol=0, atol=1e-12 * weight)
    np.testing.assert_allclose(held["M_O"], rest["M_O"], rtol=0, atol=1e-12 * weight * (scale + 1))
