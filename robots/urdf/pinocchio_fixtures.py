#!/usr/bin/env python3
"""Pinocchio reference values for the URDF chains in this folder (golden files).

Writes `<robot>.pinocchio.json` beside this script for each robot in ROBOTS, from the
URDF files here (read by path; example-robot-data is not needed at run time):

    python3 -m venv /tmp/pin && /tmp/pin/bin/pip install pin==4.1.0   # numpy 2.4.6 came with it
    /tmp/pin/bin/python robots/urdf/pinocchio_fixtures.py            # writes the JSON files
    /tmp/pin/bin/python robots/urdf/pinocchio_fixtures.py --check    # compares, writes nothing

For each robot and its chain root -> tip:

* The model is `pinocchio.buildModelFromUrdf(path)` (no root joint: the URDF's root link
  is Pinocchio's world, the universe). Fixed joints become frames and their links'
  inertias are merged into the moving body they hang on. Every movable joint that is not
  on the root -> tip path (the Panda's two finger joints) is locked at q = 0 with
  `pinocchio.buildReducedModel`, which merges the locked bodies' inertias as well. The
  script asserts that the reduced model's joints are exactly the chain's movable joints,
  in chain order, as read from the URDF's XML.
* Gravity is Pinocchio's default, (0, 0, -9.81) in the URDF root link's frame. Where
  the chain's root is not the URDF root (the UR5: root `base_link` below `world`), the
  pose, Jacobian and gravity are expressed in the chain root's frame; the script asserts
  that root is fixed to the world (no movable joint between them).
* States: numpy `default_rng(20261225)`, a fresh generator per robot; for each of the 20
  states, in this order: q (one draw per joint), qd, qdd. q is uniform in the joint's
  URDF limits, except for a continuous joint or one whose limits are at least [-2pi, 2pi],
  where it is uniform in [-pi, pi]; qd and qdd are uniform in [-1, 1].
  Continuous joints are Pinocchio's unbounded revolute joints (nq = 2: cos, sin); q in the
  JSON is always the joint angle, one number per joint.
* Per state: `tip_pose`, the tip link's frame in the root frame (4x4, row-major,
  `updateFramePlacements` and `data.oMf`); `jacobian`, 6 x N, rows: linear velocity of
  the tip origin, then angular velocity, both in the root frame (`computeFrameJacobian`,
  LOCAL_WORLD_ALIGNED); `mass_matrix`, `crba` with its lower triangle filled;
  `gravity_torque`, `computeGeneralizedGravity`; `tau`, `rnea(q, qd, qdd)`; `nle`,
  `nonLinearEffects` = C(q, qd) qd + G(q).

The sanity checks (always run, at every state): D symmetric positive definite;
tau - nle = D qdd; the Jacobian's linear rows against central differences of the tip
position, and its angular rows against central differences of the tip rotation; the tip
pose against the URDF's joint transforms multiplied out directly (origin . Rot(axis, q),
no Pinocchio); G against central differences of the potential energy summed over every
URDF link below the root on its own, fixed and held links included (no Pinocchio, no
lumping), and D against sum m Jc^T Jc + Jw^T R I R^T Jw over the same links (their COM
and rotation Jacobians by central differences): independent checks of Pinocchio's
merging of those links. Numbers are written with Python's repr (the shortest string
that reads back to the same double). `--check` compares text byte for byte, so with
other versions of pin or numpy expect last-digit differences, not a failed check of
the above.
"""

import json
import math
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pinocchio as pin

HERE = Path(__file__).resolve().parent
SEED = 20261225
N_STATES = 20

# name: (URDF file, chain root link, chain tip link)
ROBOTS = {
    "ur5": ("ur5_robot.urdf", "base_link", "tool0"),
    "panda": ("panda.urdf", "panda_link0", "panda_hand_tcp"),
    "kinova": ("kinova.urdf", "base", "j2s6s200_end_effector"),
    "twodofs": ("twodofs.urdf", "world", "Tip"),
}

MOVABLE = ("revolute", "continuous", "prismatic")


def urdf_chain(path, root, tip):
    """The URDF's joints from root to tip: [(name, type, lower, upper)], and its root link."""
    robot = ET.parse(path).getroot()
    by_child = {}
    for j in robot.findall("joint"):
        child = j.find("child").get("link")
        assert child not in by_child, f"{path}: link {child} has two parents"
        by_child[child] = j
    links = {l.get("name") for l in robot.findall("link")}
    roots = [l for l in links if l not in by_child]
    assert len(roots) == 1, f"{path}: roots {roots}"
    chain = []
    link = tip
    while link != root:
        assert link in by_child, f"{path}: {root} is not above {tip}"
        j = by_child[link]
        lim = j.find("limit")
        lower = float(lim.get("lower", "0")) if lim is not None else None
        upper = float(lim.get("upper", "0")) if lim is not None else None
        chain.append((j.get("name"), j.get("type"), lower, upper, joint_geometry(j)))
        link = j.find("parent").get("link")
    chain.reverse()
    # Above the chain's root, nothing may move (the root is fixed to the world).
    link = root
    while link in by_child:
        j = by_child[link]
        assert j.get("type") == "fixed", f"{path}: {root} moves ({j.get('name')})"
        link = j.find("parent").get("link")
    return chain, roots[0]


def joint_geometry(j):
    """(origin as a 4x4, unit axis) of a URDF joint element."""
    o = j.find("origin")
    xyz = [float(v) for v in (o.get("xyz", "0 0 0") if o is not None else "0 0 0").split()]
    r, p, y = [float(v) for v in (o.get("rpy", "0 0 0") if o is not None else "0 0 0").split()]
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    T = np.eye(4)
    T[:3, :3] = rz @ ry @ rx
    T[:3, 3] = xyz
    a = j.find("axis")
    axis = np.array([float(v) for v in (a.get("xyz") if a is not None else "1 0 0").split()])
    return T, axis / np.linalg.norm(axis) if np.linalg.norm(axis) > 0 else axis


def urdf_fk(chain, angles):
    """The tip in the root frame, multiplied out from the URDF's joints (no Pinocchio)."""
    T = np.eye(4)
    k = 0
    for _, jtype, _, _, (origin, axis) in chain:
        T = T @ origin
        if jtype in MOVABLE:
            T = T @ joint_motion(jtype, axis, angles[k])
            k += 1
    return T


def urdf_masses(path, root):
    """[(mass, COM in its link frame (4-vector), [joints from root down to the link])] for
    every link with an <inertial> strictly below root: the whole subtree, fingers and
    fixed links included, each link on its own (no lumping)."""
    robot = ET.parse(path).getroot()
    by_child = {j.find("child").get("link"): j for j in robot.findall("joint")}
    out = []
    for link in robot.findall("link"):
        inertial = link.find("inertial")
        if inertial is None or link.get("name") == root:
            continue
        path_joints, l = [], link.get("name")
        while l in by_child and l != root:
            j = by_child[l]
            path_joints.append((j.get("name"), j.get("type"), joint_geometry(j)))
            l = j.find("parent").get("link")
        if l != root:
            continue  # not below the chain's root
        com, _ = joint_geometry(inertial)  # the COM frame in the link frame
        m = float(inertial.find("mass").get("value"))
        i = inertial.find("inertia")
        I = np.zeros((3, 3))
        if i is not None:
            e = {k: float(i.get(k, "0")) for k in ("ixx", "ixy", "ixz", "iyy", "iyz", "izz")}
            I = np.array([[e["ixx"], e["ixy"], e["ixz"]],
                          [e["ixy"], e["iyy"], e["iyz"]],
                          [e["ixz"], e["iyz"], e["izz"]]])
        out.append((m, com, I, path_joints[::-1]))
    return out


def link_com_frames(masses, joints, angles):
    """Each massive link's COM frame in the root frame (4x4), joints off the chain at 0."""
    frames = []
    for _, com, _, path_joints in masses:
        T = np.eye(4)
        for jname, jtype, (origin, axis) in path_joints:
            x = angles[joints.index(jname)] if jname in joints else 0.0
            T = T @ origin @ joint_motion(jtype, axis, x)
        frames.append(T @ com)
    return frames


def urdf_mass_matrix(masses, joints, angles, h=1e-6):
    """D(q) = sum m Jc^T Jc + Jw^T (R I R^T) Jw over the URDF's links, each on its own, the
    COM and rotation Jacobians by central differences (no Pinocchio, no lumping)."""
    n = len(angles)
    T0 = link_com_frames(masses, joints, angles)
    Jc = [np.zeros((3, n)) for _ in masses]
    Jw = [np.zeros((3, n)) for _ in masses]
    for k in range(n):
        e = np.zeros(n)
        e[k] = h
        Tp = link_com_frames(masses, joints, angles + e)
        Tm = link_com_frames(masses, joints, angles - e)
        for b in range(len(masses)):
            Jc[b][:, k] = (Tp[b][:3, 3] - Tm[b][:3, 3]) / (2 * h)
            W = (Tp[b][:3, :3] - Tm[b][:3, :3]) / (2 * h) @ T0[b][:3, :3].T
            Jw[b][:, k] = [W[2, 1], W[0, 2], W[1, 0]]
    D = np.zeros((n, n))
    for b, (m, _, I, _) in enumerate(masses):
        R = T0[b][:3, :3]
        D += m * Jc[b].T @ Jc[b] + Jw[b].T @ (R @ I @ R.T) @ Jw[b]
    return D


def urdf_potential(masses, joints, angles, g):
    """V(q) = -sum m g.c over the URDF's links, joints off the chain at 0 (no Pinocchio)."""
    frames = link_com_frames(masses, joints, angles)
    return -sum(m * g @ T[:3, 3] for (m, _, _, _), T in zip(masses, frames))


def joint_motion(jtype, axis, x):
    M = np.eye(4)
    if jtype == "prismatic":
        M[:3, 3] = axis * x
    elif jtype in ("revolute", "continuous"):
        K = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
        M[:3, :3] = np.eye(3) + math.sin(x) * K + (1 - math.cos(x)) * K @ K
    return M


def sample_range(jtype, lower, upper):
    if jtype == "continuous" or lower is None:
        return -math.pi, math.pi
    if lower <= -2 * math.pi + 1e-9 and upper >= 2 * math.pi - 1e-9:
        return -math.pi, math.pi
    return lower, upper


def to_config(model, angles):
    """Joint angles/displacements (one per joint) -> Pinocchio's configuration vector."""
    q = np.zeros(model.nq)
    for i in range(1, model.njoints):
        jm = model.joints[i]
        x = angles[jm.idx_v]
        if jm.nq == 1:
            q[jm.idx_q] = x
        else:
            assert jm.nq == 2 and jm.nv == 1, jm.shortname()
            q[jm.idx_q] = math.cos(x)
            q[jm.idx_q + 1] = math.sin(x)
    return q


def build(name):
    fname, root, tip = ROBOTS[name]
    path = HERE / fname
    chain, urdf_root = urdf_chain(path, root, tip)
    chain_joints = [c[0] for c in chain if c[1] in MOVABLE]
    for c in chain:
        assert c[1] in MOVABLE + ("fixed",), (name, c[0], c[1])
    full = pin.buildModelFromUrdf(str(path))
    locked = [
        full.getJointId(n) for n in full.names[1:] if n not in chain_joints
    ]
    q_lock = pin.neutral(full)  # 0 for every revolute/prismatic joint here
    for jid in locked:
        jm = full.joints[jid]
        assert jm.nq == 1, "a locked continuous joint would need (cos, sin) = (1, 0)"
        q_lock[jm.idx_q] = 0.0
    model = pin.buildReducedModel(full, locked, q_lock) if locked else full
    names = list(model.names[1:])
    assert names == chain_joints, (names, chain_joints)
    assert model.nv == len(chain_joints)
    # A serial chain: each joint's parent is the one before it.
    for i in range(1, model.njoints):
        assert model.parents[i] == i - 1, (name, i, model.parents[i])
    info = {
        "name": name,
        "file": fname,
        "root": root,
        "tip": tip,
        "urdf_root": urdf_root,
        "chain": chain,
        "joints": chain_joints,
        "locked": [full.names[j] for j in locked],
        "ranges": [sample_range(t, lo, hi) for (_, t, lo, hi, _) in chain if t in MOVABLE],
    }
    return model, info


def frame_id(model, link):
    fid = model.getFrameId(link, pin.FrameType.BODY)
    assert fid < model.nframes and model.frames[fid].name == link, link
    return fid


def tip_in_root(model, data, angles, root_id, tip_id):
    q = to_config(model, angles)
    pin.forwardKinematics(model, data, q)
    pin.updateFramePlacements(model, data)
    return data.oMf[root_id].inverse() * data.oMf[tip_id]


def compute(model, info):
    data = model.createData()
    root_id = frame_id(model, info["root"])
    tip_id = frame_id(model, info["tip"])
    pin.forwardKinematics(model, data, pin.neutral(model))
    pin.updateFramePlacements(model, data)
    R0 = data.oMf[root_id].rotation.copy()
    g_root = R0.T @ model.gravity.linear
    rng = np.random.default_rng(SEED)
    n = model.nv
    lo = np.array([r[0] for r in info["ranges"]])
    hi = np.array([r[1] for r in info["ranges"]])
    states = []
    for _ in range(N_STATES):
        a = rng.uniform(lo, hi)
        qd = rng.uniform(-1.0, 1.0, n)
        qdd = rng.uniform(-1.0, 1.0, n)
        q = to_config(model, a)
        pose = tip_in_root(model, data, a, root_id, tip_id).homogeneous
        pin.computeJointJacobians(model, data, q)
        J = pin.computeFrameJacobian(model, data, q, tip_id, pin.LOCAL_WORLD_ALIGNED)
        J = np.vstack([R0.T @ J[:3], R0.T @ J[3:]])
        D = pin.crba(model, data, q).copy()
        D = np.triu(D) + np.triu(D, 1).T
        G = pin.computeGeneralizedGravity(model, data, q).copy()
        tau = pin.rnea(model, data, q, qd, qdd).copy()
        nle = pin.nonLinearEffects(model, data, q, qd).copy()
        states.append(
            {
                "q": a, "qd": qd, "qdd": qdd, "tip_pose": pose, "jacobian": J,
                "mass_matrix": D, "gravity_torque": G, "tau": tau, "nle": nle,
            }
        )
    return states, g_root, (root_id, tip_id)


def check(model, info, states, ids, g_root):
    """The sanity checks; returns the worst figures."""
    data = model.createData()
    root_id, tip_id = ids
    worst = {"sym": 0.0, "min_eig": math.inf, "tau_rel": 0.0, "jv_fd": 0.0, "jw_fd": 0.0, "fk": 0.0, "g_fd": 0.0, "d_urdf": 0.0}
    masses = urdf_masses(HERE / info["file"], info["root"])
    h = 1e-6
    for s in states:
        D = s["mass_matrix"]
        worst["sym"] = max(worst["sym"], np.abs(D - D.T).max())
        eig = np.linalg.eigvalsh(D)
        worst["min_eig"] = min(worst["min_eig"], eig.min())
        gfd = np.zeros(model.nv)
        for i in range(model.nv):
            e = np.zeros(model.nv)
            e[i] = h
            vp = urdf_potential(masses, info["joints"], s["q"] + e, g_root)
            vm = urdf_potential(masses, info["joints"], s["q"] - e, g_root)
            gfd[i] = (vp - vm) / (2 * h)
        worst["g_fd"] = max(worst["g_fd"], np.abs(gfd - s["gravity_torque"]).max())
        d_urdf = urdf_mass_matrix(masses, info["joints"], s["q"])
        worst["d_urdf"] = max(worst["d_urdf"], np.abs(d_urdf - D).max())
        worst["fk"] = max(worst["fk"], np.abs(urdf_fk(info["chain"], s["q"]) - s["tip_pose"]).max())
        r = s["tau"] - s["nle"] - D @ s["qdd"]
        worst["tau_rel"] = max(worst["tau_rel"], np.abs(r).max() / max(1.0, np.abs(s["tau"]).max()))
        Jfd_v = np.zeros((3, model.nv))
        Jfd_w = np.zeros((3, model.nv))
        for i in range(model.nv):
            e = np.zeros(model.nv)
            e[i] = h
            Tp = tip_in_root(model, data, s["q"] + e, root_id, tip_id)
            Tm = tip_in_root(model, data, s["q"] - e, root_id, tip_id)
            Jfd_v[:, i] = (Tp.translation - Tm.translation) / (2 * h)
            # angular: dR/dq R^T = [w]x, world (root) frame
            W = (Tp.rotation - Tm.rotation) / (2 * h) @ s["tip_pose"][:3, :3].T
            Jfd_w[:, i] = [W[2, 1], W[0, 2], W[1, 0]]
        worst["jv_fd"] = max(worst["jv_fd"], np.abs(Jfd_v - s["jacobian"][:3]).max())
        worst["jw_fd"] = max(worst["jw_fd"], np.abs(Jfd_w - s["jacobian"][3:]).max())
    assert worst["sym"] == 0.0
    assert worst["min_eig"] > 0.0, worst
    assert worst["tau_rel"] < 1e-10, worst
    assert worst["jv_fd"] < 1e-7 and worst["jw_fd"] < 1e-7, worst
    assert worst["fk"] < 1e-12, worst
    assert worst["g_fd"] < 1e-6, worst
    assert worst["d_urdf"] < 1e-6, worst
    return worst


def fmt(x, indent=0):
    """JSON with one vector or matrix row per line, floats as repr."""
    pad = " " * indent
    if isinstance(x, np.ndarray):
        x = x.tolist()
    if isinstance(x, float):
        assert math.isfinite(x)
        return repr(x)
    if isinstance(x, (int, str)):
        return json.dumps(x)
    if isinstance(x, dict):
        items = [f'{pad}  {json.dumps(k)}: {fmt(v, indent + 2)}' for k, v in x.items()]
        return "{\n" + ",\n".join(items) + "\n" + pad + "}"
    if isinstance(x, (list, tuple)):
        if all(isinstance(v, (float, int, str)) for v in x):
            return "[" + ", ".join(fmt(v) for v in x) + "]"
        items = [pad + "  " + fmt(v, indent + 2) for v in x]
        return "[\n" + ",\n".join(items) + "\n" + pad + "]"
    raise TypeError(type(x))


def document(info, states, g_root):
    return {
        "pinocchio_version": pin.__version__,
        "urdf": info["file"],
        "root": info["root"],
        "tip": info["tip"],
        "joints": info["joints"],
        "locked_at_zero": info["locked"],
        "gravity": g_root,
        "seed": SEED,
        "states": [
            {k: (v.tolist() if isinstance(v, np.ndarray) else v) for k, v in s.items()}
            for s in states
        ],
    }


def main():
    check_only = "--check" in sys.argv[1:]
    ok = True
    for name in ROBOTS:
        model, info = build(name)
        states, g_root, ids = compute(model, info)
        worst = check(model, info, states, ids, g_root)
        text = fmt(document(info, states, g_root)) + "\n"
        assert json.loads(text)["states"][0]["q"] == states[0]["q"].tolist()
        out = HERE / f"{name}.pinocchio.json"
        if check_only:
            same = out.exists() and out.read_text() == text
            ok &= same
            status = "same" if same else "DIFFERS"
        else:
            out.write_text(text)
            status = "written"
        print(
            f"{name}: {info['root']} -> {info['tip']}, joints {info['joints']}, "
            f"locked {info['locked']}; |D-D^T| {worst['sym']:.1e}, min eig(D) "
            f"{worst['min_eig']:.3e}, |tau-nle-D qdd|/max(1,|tau|) {worst['tau_rel']:.1e}, "
            f"|Jv-FD| {worst['jv_fd']:.1e}, |Jw-FD| {worst['jw_fd']:.1e}, "
            f"|pose - URDF product| {worst['fk']:.1e}, |G - dV/dq (URDF, FD)| {worst['g_fd']:.1e}, "
            f"|D - D(URDF links)| {worst['d_urdf']:.1e}; "
            f"{out.name} {status}"
        )
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
