"""The chain as a Pinocchio model: the rigid-body dynamics library behind the plant's tau_c
(docs/explanation/model.md, section 7) and an independent check of the kinematics and of omegadot in eq. (3)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from mrmgen.config import Chain


@dataclass
class PinocchioChain:
    model: pin.Model
    data: pin.Data
    tool_frame_id: int
    joint_ids: list[int]


def _rpy(rpy) -> np.ndarray:
    return pin.rpy.rpyToMatrix(*map(float, rpy))  # URDF: Rz(yaw) Ry(pitch) Rx(roll)


def build_pinocchio(chain: Chain, axes=None) -> PinocchioChain:
    """One RevoluteUnaligned joint per module; `axes` (3 x n, joint frame) overrides the axes."""
    model = pin.Model()
    model.name = chain.name
    model.gravity = pin.Motion(np.array(chain.gravity, float), np.zeros(3))
    parent, ids = 0, []
    for k, j in enumerate(chain.joints):
        axis = np.asarray(j.axis if axes is None else np.asarray(axes)[:, k], float)
        placement = pin.SE3(_rpy(j.origin_rpy), np.array(j.origin_xyz, float))
        parent = model.addJoint(parent, pin.JointModelRevoluteUnaligned(axis / np.linalg.norm(axis)), placement, j.name)
        ixx, iyy, izz, ixy, ixz, iyz = j.link.inertia
        inertia = np.array([[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]])
        model.appendBodyToJoint(
            parent, pin.Inertia(j.link.mass, np.array(j.link.com, float), inertia), pin.SE3.Identity()
        )
        ids.append(parent)
    tool = model.addFrame(
        pin.Frame("tool", parent, pin.SE3(np.eye(3), np.array(chain.tool_xyz, float)), pin.FrameType.OP_FRAME)
    )
    return PinocchioChain(model, model.createData(), tool, ids)


def fk(pc: PinocchioChain, q) -> np.ndarray:
    pin.framesForwardKinematics(pc.model, pc.data, np.asarray(q, float))
    return pc.data.oMf[pc.tool_frame_id].translation.copy()


def jacobian(pc: PinocchioChain, q) -> np.ndarray:
    """3 x n: linear rows of the tool frame Jacobian, LOCAL_WORLD_ALIGNED."""
    J = pin.computeFrameJacobian(
        pc.model, pc.data, np.asarray(q, float), pc.tool_frame_id, pin.ReferenceFrame.LOCAL_WORLD_ALIGNED
    )
    return np.array(J).reshape(6, -1)[:3].copy()  # eigenpy squeezes 6 x 1 to (6,)


def link_angular_accelerations(pc: PinocchioChain, q, qd, qdd) -> np.ndarray:
    """3 x (n+1): world-frame omegadot of the base (zero) and links 1..n, eq. (3)."""
    pin.forwardKinematics(pc.model, pc.data, *(np.asarray(x, float) for x in (q, qd, qdd)))
    out = np.zeros((3, pc.model.njoints))
    for i in range(1, pc.model.njoints):
        out[:, i] = pc.data.oMi[i].rotation @ pc.data.a[i].angular
    return out


def idc_pinocchio(pc: PinocchioChain, chain: Chain, q, qd, qdd, motor_axes=None) -> np.ndarray:
    """L_i = I_m,i h_m,i . omegadot_{i-1}, eq. (2), with h_m,i placed by Pinocchio's frames."""
    wd = link_angular_accelerations(pc, q, qd, qdd)  # also fills data.oMi
    L = np.zeros(chain.n)
    for k, (j, jid) in enumerate(zip(chain.joints, pc.joint_ids)):
        hm = np.asarray(j.motor_axis if motor_axes is None else np.asarray(motor_axes)[:, k], float)
        par = pc.model.parents[jid]
        hm_world = pc.data.oMi[par].rotation @ pc.model.jointPlacements[jid].rotation @ (hm / np.linalg.norm(hm))
        L[k] = j.rotor_inertia * hm_world @ wd[:, par]
    return L


def rnea(pc: PinocchioChain, q, qd, qdd) -> np.ndarray:
    """Joint torques the links need: M(q) qdd + c(q, qd) + g(q) (the sensor's tau_c,
    docs/explanation/model.md, section 7)."""
    return pin.rnea(pc.model, pc.data, *(np.asarray(x, float) for x in (q, qd, qdd))).copy()


def mass_matrix(pc: PinocchioChain, q) -> np.ndarray:
    M = np.array(pin.crba(pc.model, pc.data, np.asarray(q, float))).reshape(pc.model.nv, pc.model.nv)
    return np.triu(M) + np.triu(M, 1).T  # crba fills the upper triangle


def nonlinear_effects(pc: PinocchioChain, q, qd) -> np.ndarray:
    """c(q, qd) + g(q)."""
    return pin.nonLinearEffects(pc.model, pc.data, np.asarray(q, float), np.asarray(qd, float)).copy()
