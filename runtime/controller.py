"""Python reference of the discrete-time adaptive fuzzy impedance controller (docs/explanation/model.md, sections 2-6).

Written from docs/explanation/model.md with NumPy, not from the templates: it derives its own constants (g, h as
polynomial roots, the filter discretisations with scipy's matrix exponential), evaluates the fuzzy
bases literally (product of memberships over every rule, divided by the sum over the rules, in
the log domain), solves the inverse kinematics in the 3 x 3 form for every chain, and takes the
model from `ReferenceModel`. It follows the order of operations documented in the generated
`<name>_controller.h`, so that the C and this agree step by step to rounding:

 0. inputs checked finite, else status NONFINITE_INPUT; |qd_j| <= joint_speed_limit,
    |f_i| <= force_limit, |q_j| <= joint_angle_limit and |tau_c_j| <= torque_sensor_limit_j
    (plausible), then position_lower_j <= q_j <= position_upper_j and |qd_j| <= velocity_limit_j
    (where > 0), else IMPLAUSIBLE_INPUT; a q0 beyond joint_angle_limit is BAD_INIT;
 1. x = fk(q), J = J(q), xd = J qd, tau_jf = J^T f;
 2. x_hd_i = W1_i^T zeta1_i(f_i, x_i, xd_i) with the W1 of the start of the step (x0 if intention off);
 3. q_t: `ik_iterations` damped least-squares steps towards x_hd, from the last q_t (damping
    grows with the residual; n > 3: plus a null-space pull towards q0);
 4. reference filter (q_d, qd_d) advanced one period, ZOH on q_t; qdd_d from the filter ODE;
 5. tau_jfl advanced one period, ZOH on tau_jf;
 6. e = q_d - q, ed = qd_d - qd, z = ed + g e + tau_jfl;
 7. tau_u = W2^T S1(e, ed) + K_g1 z - tau_jf + L_hat(q, qd, qdd_d) - I_m beta C(qd, tau_c), W2 of
    the start of the step, with the - tau_jf only for controller.interaction_path = "motor"
    (docs/explanation/model.md, section 9: on the "link" path the torque sensors measure the human's torque and C
    already feeds it forward); L_hat the nominal IDC of eq. (2) at the reference's accelerations qdd_d;
 8. everything above finite, else status NONFINITE_INTERNAL;
 9. tau = clip(clip(tau_u, tau_prev +- rate T_s), +- limit);
10. W1 += T_s a f zeta1 (projected to x0 +- max_offset), W2 += T_s Lambda (z S1 - delta W2)
    (projected to +- weight_bound), forward Euler; store the new states.
A non-zero status commands zero torque and advances nothing but tau_prev = 0.

The switches (runtime.switches) remove parts of the law for an ablation: `fuzzy` the W2^T S1 of
7., `idc` its L_hat, `jtf` the joint torque feedback tau_c / beta in C of 7. (C with tau_c = 0),
`adaptation` the W2 update of 10., `intention` the estimate of 2. (held at x0) and W1's update.
"""

from __future__ import annotations

import numpy as np

from mrmgen.config import Chain, ConfigError
from mrmgen.dynamics.fuzzy import fuzzy_basis, table_i_levels
from mrmgen.runtime.reference import ReferenceModel
from mrmgen.runtime.switches import FlagSwitches
from mrmgen.status import BAD_INIT, IMPLAUSIBLE_INPUT, NONFINITE_INPUT, NONFINITE_INTERNAL, OK


class _SharedPass(ReferenceModel):
    """ReferenceModel whose fk(q) and jacobian(q) at one q share one pass over the chain (speed only)."""

    _key: bytes | None = None

    def _frames(self, q):
        key = np.asarray(q, float).tobytes()
        if key != self._key:
            self._key, self._cached = key, super()._frames(q)
        return tuple(a.copy() for a in self._cached)


class ReferenceController(FlagSwitches):
    """The controller of docs/explanation/model.md, sections 3-6 for `chain`, at rest at `q0`.

    `switches` (runtime.switches, each on unless given False): `adaptation=False` freezes W2;
    `intention=False` holds the estimate at the start point x0 (and freezes W1); `fuzzy`, `idc`,
    `jtf` remove their part of the law. They can be changed between steps. Attributes: W1
    (3 x rules), W2 (n x 25), x0, x_hd, q_t, q_d, qd_d, qdd_d, tau_jfl, z, tau_prev, g, h, status."""

    kind = "python"  # as make_controller and Trajectory name it

    def __init__(self, chain: Chain, q0, *, model: ReferenceModel | None = None, **switches: bool):
        from mrmgen.design import ensure_designed

        chain = ensure_designed(chain)  # the gains of the design stage (mrmgen.design)
        self.chain, self.n = chain, chain.n
        self.model = model or _SharedPass(chain)
        self.set_switches(**switches)
        c, it = chain.controller, chain.intention
        n, ts = self.n, c.sample_period
        self.ts = ts

        # impedance, eq. (27)-(28): g, h roots of s^2 - K_b s + K_c, g the larger
        md, cd, gd = (np.array(v, float) for v in (c.impedance_inertia, c.impedance_damping, c.impedance_stiffness))
        ka, kb, kc = 1.0 / md, cd / md, gd / md
        disc = (kb / 2) ** 2 - kc
        if np.any(disc < -0.25e-12 * kb**2):
            i = int(np.argmax(disc < -0.25e-12 * kb**2))
            raise ConfigError(
                chain.source,
                "controller.impedance_stiffness",
                f"complex roots of s^2 - K_b s + K_c at joint {i} (under-damped target)",
            )
        self.g = kb / 2 + np.sqrt(np.maximum(disc, 0.0))
        self.h = kb - self.g
        # tau_jfl_dot = K_a tau_jf - h tau_jfl, exact with zero-order hold (Van Loan): rows (decay, gain)
        from scipy.linalg import expm  # here: SciPy's import is a quarter second the C path never needs

        self.lp = np.array([expm(np.array([[-self.h[i], ka[i]], [0.0, 0.0]]) * ts)[0] for i in range(n)])
        # reference filter x = (q_d, qd_d), xdot = A x + B q_t, critically damped at wn
        wn = c.reference_bandwidth
        self.wn = wn
        A = np.array([[0.0, 1.0], [-wn * wn, -2.0 * wn]])
        B = np.array([0.0, wn * wn])
        M = np.zeros((3, 3))
        M[:2, :2], M[:2, 2] = A, B
        E = expm(M * ts)
        self.rf_A, self.rf_B = E[:2, :2], E[:2, 2]

        self.k_g1 = np.array(c.k_g1, float)
        self.motor_path = c.interaction_path == "motor"  # docs/explanation/model.md, section 9
        self.im_beta = self.model.im * self.model.beta
        self.lam, self.delta = np.array(c.adaptation_gain), np.array(c.sigma)
        self.w_bound = np.array(c.weight_bound)
        self.tau_limit, self.tau_rate = np.array(c.torque_limit), np.array(c.torque_rate_limit)
        self.force_limit, self.speed_limit = c.force_limit, c.joint_speed_limit
        # the joints' own ranges and speed bounds (a module database's limits)
        self.q_lower, self.q_upper = np.array(c.position_lower), np.array(c.position_upper)
        self.qd_limit = np.array([v if v > 0 else np.inf for v in c.velocity_limit])
        self.angle_limit, self.tau_c_limit = c.joint_angle_limit, np.array(c.torque_sensor_limit, float)
        self.s1_centres = (np.array(c.error_centres), np.array(c.rate_centres))
        self.s1_widths = (c.error_width, c.rate_width)
        self.ik_iterations, self.ik_damping = c.ik_iterations, c.ik_damping
        reach = sum(np.linalg.norm(j.origin_xyz) for j in chain.joints) + np.linalg.norm(chain.tool_xyz)
        self.ik_residual = c.ik_residual_damping * reach
        self.ik_posture = c.ik_posture_gain
        self.a, self.max_offset = it.rate, it.max_offset
        self.b_widths = (it.force_width, it.position_width, it.velocity_width)
        self._intention_centres = (
            np.array(it.force_centres),
            np.array(it.position_offsets),
            np.array(it.velocity_centres),
        )
        self.rules1 = int(np.prod([len(x) for x in self._intention_centres]))
        self._w2_init = np.array(c.output_scale)[:, None] * table_i_levels().ravel()[None, :]
        self.reset(q0)

    def reset(self, q0) -> None:
        """Back to rest at q0 (the C init)."""
        n = self.n
        q0 = np.array(q0, float)
        self.fault = not np.all(np.isfinite(q0)) or bool(np.any(np.abs(q0) > self.angle_limit))
        if self.fault:
            q0 = np.zeros(n)
        self.q_t, self.q_d, self.q_rest = q0.copy(), q0.copy(), q0.copy()
        self.qd_d, self.qdd_d, self.tau_jfl, self.z, self.tau_prev = (np.zeros(n) for _ in range(5))
        self.x0 = self.model.fk(q0)
        self.x_hd = self.x0.copy()
        self.W1 = np.repeat(self.x0[:, None], self.rules1, axis=1)  # estimate starts at x0
        self.W2 = self._w2_init.copy()
        self.status = OK

    def desired(self):
        return self.q_d.copy(), self.x_hd.copy()

    def _safe(self, status: int):
        self.tau_prev = np.zeros(self.n)
        self.status = status
        return np.zeros(self.n), status

    def ik_step(self, x, q):
        """dq = J^T (J J^T + lambda I)^-1 r, r = x - fk(q), eq. (24); lambda grows with |r|; a
        redundant chain (n > 3) adds k N (q_rest - q), N = I - J^T (J J^T + lambda I)^-1 J."""
        J = self.model.jacobian(q)
        r = x - self.model.fk(q)
        lam = self.ik_damping + self.ik_residual * np.linalg.norm(r)
        A = J @ J.T + lam * np.eye(3)
        dq = J.T @ np.linalg.solve(A, r)
        if self.n > 3:
            N = np.eye(self.n) - J.T @ np.linalg.solve(A, J)
            dq = dq + self.ik_posture * N @ (self.q_rest - q)
        return q + dq

    def step(self, q, qd, tau_c, force):
        if self.fault:
            return self._safe(BAD_INIT)
        q, qd, tau_c, f = (np.asarray(v, float) for v in (q, qd, tau_c, force))
        if not all(np.all(np.isfinite(v)) for v in (q, qd, tau_c, f)):
            return self._safe(NONFINITE_INPUT)
        if (
            np.any(np.abs(qd) > self.speed_limit)
            or np.any(np.abs(f) > self.force_limit)
            or np.any(np.abs(q) > self.angle_limit)
            or np.any(np.abs(tau_c) > self.tau_c_limit)
        ):
            return self._safe(IMPLAUSIBLE_INPUT)
        if np.any(q < self.q_lower) or np.any(q > self.q_upper) or np.any(np.abs(qd) > self.qd_limit):
            return self._safe(IMPLAUSIBLE_INPUT)
        with np.errstate(all="ignore"):
            # 1. kinematics
            x = self.model.fk(q)
            J = self.model.jacobian(q)
            xd = J @ qd
            tau_jf = J.T @ f
            # 2. intention, eq. (17): b_i = (f_i, x_i, xd_i); position labels around x0
            if self.intention:
                b = np.column_stack([f, x, xd])
                centres = self._intention_centres
                zeta1 = np.stack(
                    [
                        fuzzy_basis(b[i], (centres[0], self.x0[i] + centres[1], centres[2]), self.b_widths)
                        for i in range(3)
                    ]
                )
                x_hd = np.sum(self.W1 * zeta1, axis=1)
            else:
                zeta1, x_hd = None, self.x0.copy()
            # 3. inverse kinematics, warm-started
            q_t = self.q_t.copy()
            for _ in range(self.ik_iterations):
                q_t = self.ik_step(x_hd, q_t)
            # 4. reference filter, 5. filtered interaction torque
            xs = self.rf_A @ np.vstack([self.q_d, self.qd_d]) + self.rf_B[:, None] * q_t
            q_d, qd_d = xs[0], xs[1]
            qdd_d = self.wn**2 * (q_t - q_d) - 2.0 * self.wn * qd_d
            tau_jfl = self.lp[:, 0] * self.tau_jfl + self.lp[:, 1] * tau_jf
            # 6. errors and z (eq. 30 corrected)
            e, ed = q_d - q, qd_d - qd
            z = ed + self.g * e + tau_jfl
            # 7. control law, eq. (35)
            S1 = fuzzy_basis(np.column_stack([e, ed]), self.s1_centres, self.s1_widths)
            C = self.model.known_dynamics(qd, tau_c if self.jtf else np.zeros(self.n))
            tau_u = self.k_g1 * z - self.im_beta * C
            if self.fuzzy:
                tau_u = tau_u + np.sum(self.W2 * S1, axis=1)
            if self.idc:  # the coupling of eq. (2) the nominal axes predict, at the reference's qdd_d
                tau_u = tau_u + self.model.idc(q, qd, qdd_d)
            if self.motor_path:  # eq. (35) as written, for the paper's eq. (1) plant
                tau_u = tau_u - tau_jf
            # 8. finiteness
            if not all(np.all(np.isfinite(v)) for v in (x_hd, q_t, q_d, qd_d, qdd_d, tau_jfl, z, tau_u)):
                return self._safe(NONFINITE_INTERNAL)
            # 9. rate limit, then torque limit
            step = self.tau_rate * self.ts
            tau = np.clip(tau_u, self.tau_prev - step, self.tau_prev + step)
            tau = np.clip(tau, -self.tau_limit, self.tau_limit)
            # 10. adaptive laws, forward Euler, projection
            if self.intention:
                assert zeta1 is not None  # step 2 sets it whenever the intention is on
                # +a f zeta1 (docs/explanation/model.md, section 3)
                W1 = self.W1 + self.ts * self.a * f[:, None] * zeta1
                self.W1 = np.clip(W1, self.x0[:, None] - self.max_offset, self.x0[:, None] + self.max_offset)
            if self.adaptation:
                W2 = self.W2 + self.ts * self.lam[:, None] * (z[:, None] * S1 - self.delta[:, None] * self.W2)
                self.W2 = np.clip(W2, -self.w_bound[:, None], self.w_bound[:, None])
        self.x_hd, self.q_t, self.q_d, self.qd_d, self.qdd_d = x_hd, q_t, q_d, qd_d, qdd_d
        self.tau_jfl, self.z, self.tau_prev, self.status = tau_jfl, z, tau, OK
        return tau, OK
