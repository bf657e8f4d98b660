"""M(q), c + g and the kinematics of a chain with symbolic joint and motor axes, as one CasADi
function for the compiled plant: `(q, qd, axes, motors) -> (M, nle, o, hq, hm, x)`.

- M: the composite-rigid-body algorithm (Featherstone, Rigid Body Dynamics Algorithms, 2008,
  ch. 6) in the base frame, spatial vectors taken at its origin: a motion is [w; v] (v the
  velocity of the body point at the origin), a force [n; f] (n the moment about the origin);
- c + g: the Newton-Euler recursion at qdd = 0 with gravity as a base acceleration, in the
  classical form (angular rates, accelerations of the joint origins and centres of mass, forces
  and moments about the joint origins), which costs fewer operations here than the spatial one.
Written out for a serial chain of revolute joints they cost 3,664 operations for seven joints
(random_chain(7, 4)), kinematics included, against 7,021 for ADAM's 6 x 6 formulation of M and
c + g alone (which stays available, `compiled_plant.rigid_body_function`). The numbers of the
chain (origins, masses, inertias, tool point) are constants that CasADi folds; the axes are
inputs, since the true chain of each seed has its own (one compile per chain, not per seed).

Outputs: M (n x n), nle = c + g (n), the world joint origins o, joint axes hq and motor axes hm
(3 x n each) and the tool point x (3), the kinematics ReferenceModel defines (joint k turns by q_k
about its unit axis in its joint frame, placed by origin_xyz / origin_rpy in its parent's).
"""

from __future__ import annotations

import casadi as ca
import numpy as np

from mrmgen.config import Chain
from mrmgen.runtime.reference import rot_rpy

NAME = "mrmgen_rigid_kin"  # the generated function's C name
OUTPUTS = ("M", "nle", "o", "hq", "hm", "x")


def _rodrigues(a, c, s):
    """c E + s [a]x + (1 - c) a a^T, the turn about the unit axis a, with each product once."""
    ua = (1 - c) * a
    sa = s * a
    d = [c + ua[i] * a[i] for i in range(3)]
    u01, u02, u12 = ua[0] * a[1], ua[0] * a[2], ua[1] * a[2]
    return ca.vertcat(
        ca.horzcat(d[0], u01 - sa[2], u02 + sa[1]),
        ca.horzcat(u01 + sa[2], d[1], u12 - sa[0]),
        ca.horzcat(u02 - sa[1], u12 + sa[0], d[2]),
    )


def _symmetric(f):
    """The symmetric 3 x 3 matrix with entries f(i, j), each computed once (i <= j)."""
    e = {(i, j): f(i, j) for i in range(3) for j in range(i, 3)}
    return ca.vertcat(*[ca.horzcat(*[e[min(i, j), max(i, j)] for j in range(3)]) for i in range(3)])


def _cross(a, b):
    return ca.vertcat(a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def _turned(R, icom):
    """R Icom R^T: an inertia given in a link's frame, in the base frame."""
    Ri = R @ icom
    return _symmetric(lambda i, j: ca.dot(Ri[i, :].T, R[j, :].T))


def _about_origin(Ic, m, com):
    """Ic + m (|c|^2 E - c c^T): the rotational inertia about the base origin of a body with
    inertia Ic about its centre of mass c (parallel axes)."""
    cc = ca.dot(com, com)
    return _symmetric(lambda i, j: Ic[i, j] + m * ((cc if i == j else 0) - com[i] * com[j]))


def _inertia_times(m, h, J, w, v):
    """The force [n; f] of a body with inertia (m, h, J) at the origin moving with [w; v]."""
    return J @ w + _cross(h, v), m * v - _cross(h, w)


def rigid_kinematics_function(chain: Chain) -> ca.Function:
    """The CasADi function of the module docstring for `chain` (its axes replaced by the inputs)."""
    n = chain.n
    q, qd = ca.SX.sym("q", n), ca.SX.sym("qd", n)
    axes, motors = ca.SX.sym("axes", 3, n), ca.SX.sym("motors", 3, n)
    R, pos = ca.SX.eye(3), ca.SX.zeros(3)
    o, hq, hm, links = [], [], [], []
    for k, j in enumerate(chain.joints):
        a = axes[:, k]
        pos = pos + R @ ca.DM(np.asarray(j.origin_xyz, float))
        T = R @ ca.DM(rot_rpy(j.origin_rpy))
        o.append(pos)
        hq.append(T @ a)
        hm.append(T @ motors[:, k])
        R = T @ _rodrigues(a, ca.cos(q[k]), ca.sin(q[k]))  # q_k about a
        # the link's inertia at the origin: (m, h = m c, R Icom R^T + m (|c|^2 E - c c^T)), c its com
        ixx, iyy, izz, ixy, ixz, iyz = j.link.inertia
        icom = ca.DM([[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]])
        m = float(j.link.mass)
        com = pos + R @ ca.DM(np.asarray(j.link.com, float))
        links.append((m, com, _turned(R, icom)))
    x = pos + R @ ca.DM(np.asarray(chain.tool_xyz, float))
    S = [(hq[k], _cross(o[k], hq[k])) for k in range(n)]  # rotation about hq_k through o_k

    # M: composite bodies tip to base (body k carries links k .. n-1), M_jk = s_j . (Ic_k s_k)
    M = ca.SX.zeros(n, n)
    mc, hc, Jc = 0.0, ca.SX.zeros(3), ca.SX.zeros(3, 3)
    for k in reversed(range(n)):
        m, com, Ic = links[k]
        mc, hc, Jc = mc + m, hc + m * com, Jc + _about_origin(Ic, m, com)
        fn, ff = _inertia_times(mc, hc, Jc, *S[k])
        for jj in range(k + 1):
            M[jj, k] = M[k, jj] = ca.dot(S[jj][0], fn) + ca.dot(S[jj][1], ff)

    # c + g: Newton-Euler at qdd = 0 with the base accelerating at -g (cheaper in this form than
    # with spatial vectors): angular rates and the accelerations of the joint origins base to tip,
    # the forces and moments about the joint origins tip to base
    w, wd, ao = ca.SX.zeros(3), ca.SX.zeros(3), ca.DM(-np.asarray(chain.gravity, float))
    own = []
    for k in range(n):
        if k:  # link k - 1 carries joint k's origin
            d = o[k] - o[k - 1]
            ao = ao + _cross(wd, d) + _cross(w, _cross(w, d))
        wz = hq[k] * qd[k]
        wd = wd + _cross(w, wz)
        w = w + wz
        m, com, Ic = links[k]
        r = com - o[k]
        ac = ao + _cross(wd, r) + _cross(w, _cross(w, r))
        F = m * ac
        own.append((F, Ic @ wd + _cross(w, Ic @ w) + _cross(r, F)))  # force, moment about o_k
    nle = ca.SX.zeros(n)
    f, nm = ca.SX.zeros(3), ca.SX.zeros(3)
    for k in reversed(range(n)):
        if k + 1 < n:
            nm = nm + _cross(o[k + 1] - o[k], f)
        f, nm = f + own[k][0], nm + own[k][1]
        nle[k] = ca.dot(hq[k], nm)

    outs = ca.cse([ca.densify(e) for e in (M, nle, ca.horzcat(*o), ca.horzcat(*hq), ca.horzcat(*hm), x)])
    return ca.Function(NAME, [q, qd, axes, motors], outs, ["q", "qd", "axes", "motors"], list(OUTPUTS))
