"""CasADi nonlinear MPC that tracks a reference with attitude + collective-thrust commands.

Command level: ``CommandLevel.ATTITUDE`` (roll, pitch, yaw, collective thrust N). The shared
flight controller turns these into body rates and motor inputs, so the MPC flies the same
airframe as every other method and never moves a UAV itself.

Prediction model (a reduction of the shared quadrotor, numbers taken from
`QuadrotorParams` and `ControllerGains`):

* translational dynamics of the rigid body, ``p̈ = (T/m)·R(φ, θ, ψ)·e3 − g·e3 − (c/m)·ṗ``
  (mass m, gravity g, linear drag c of the airframe; ψ held at the commanded heading);
* the cascade's attitude loop as a first-order lag ``φ̇ = (φ_cmd − φ)/τ``, same for θ, with
  ``τ = 1/att_kp_rp + 1/rate_kp_rp`` (attitude-loop plus rate-loop time constants).

Motor lag (5 ms) and rotational dynamics are faster than the 0.1 s decision period and are
left out; this is why the reduced model, not the full one, runs in the MPC.

State ``x = [p (3), v (3), φ, θ]``, input ``u = [φ_cmd, θ_cmd, T]``, held for one decision
period (the simulation's zero-order hold). Multiple shooting over `MPCConfig.horizon`
steps, RK4 with `MPCConfig.substeps` per step. Constraints: thrust between
``thrust_min_ratio·m·g`` and ``thrust_max_ratio·4·F_max``; tilt |φ|, |θ| ≤ the controller's
``max_tilt`` (commands and states); attitude rate |φ_cmd − φ|/τ ≤ ``max_rate_rp``;
altitude ≥ `MPCConfig.min_altitude`. Cost: weighted position and velocity errors, input
deviation from the reference's feed-forward (thrust and tilt that produce the reference
acceleration), input changes, and a separation term
``w·max(0, d − n_k·(p_k − o_k))²`` against the predicted positions ``o_k`` of the nearest
teammates (their previous solutions, shifted one step), ``n_k`` the unit vector from
``o_k`` to this UAV's own previous prediction: a convex linearisation of
``|p_k − o_k| ≥ d`` that keeps every QP convex, so UAVs steer round each other.

Solver: CasADi ``sqpmethod`` with the ``qrqp`` active-set QP solver, a fixed small number of
SQP iterations (a real-time-iteration flavour), warm-started from the previous solution
shifted by one step. When that solve fails (the iterate leaves the bounds or is not finite), a
second solve with more iterations (`MPCConfig.rescue_iterations`) starts from the reference;
so does the next solve of a UAV whose last one fell back. Both are rescues, counted in
`MPCTracker.rescues`, at most `MPCConfig.rescues_per_decision` in one decision; when a rescue
fails too, or none is left in the decision, the command falls back to braking (tilt against
the velocity by a damping law, thrust holding altitude), counted in `MPCTracker.failures`.
Every QP stops after `MPCConfig.qp_iterations` active-set iterations, so one decision's
work is bounded by iteration counts, never by a clock.
"""

from __future__ import annotations

import math
from typing import Annotated

import casadi as ca
import numpy as np
from pydantic import Field

from toolkit.config import FloatTriple, Settings
from toolkit.sim.control import ControllerGains
from toolkit.sim.quadrotor import QuadrotorParams

NX = 8
NU = 3
#: Coordinate used for absent neighbours, m (far outside any arena).
FAR = 1.0e4


class MPCConfig(Settings):
    """Horizon, weights, limits and solver settings of the tracker."""

    horizon: Annotated[int, Field(ge=1)] = 15
    """Prediction steps (each one decision period long)."""
    substeps: Annotated[int, Field(ge=1)] = 2
    """RK4 sub-steps per prediction step."""
    q_pos: FloatTriple = (20.0, 20.0, 30.0)
    """Weights on x, y, z position error (1/m²)."""
    q_vel: FloatTriple = (2.0, 2.0, 2.0)
    """Weights on velocity error (s²/m²)."""
    r_input: FloatTriple = (1.0, 1.0, 0.05)
    """Weights on roll, pitch (1/rad²) and thrust (1/N²) deviation from the feed-forward."""
    r_change: FloatTriple = (5.0, 5.0, 0.1)
    """Weights on input changes between steps (same units)."""
    thrust_max_ratio: Annotated[float, Field(gt=0.0, le=1.0)] = 0.9
    """Largest collective thrust as a fraction of the four rotors' maximum."""
    thrust_min_ratio: Annotated[float, Field(ge=0.0)] = 0.2
    """Smallest collective thrust as a fraction of the weight."""
    min_altitude: float = 0.5
    """Lowest altitude the prediction may use, m."""
    sqp_iterations: Annotated[int, Field(ge=1)] = 2
    """SQP iterations per solve (warm-started)."""
    neighbours: Annotated[int, Field(ge=0)] = 3
    """Nearest teammates whose predicted paths the cost keeps clear of."""
    separation_distance: float = 1.5
    """Distance to a teammate's predicted position below which the cost penalises, m."""
    separation_weight: float = 1000.0
    """Weight of the squared separation shortfall (1/m²)."""
    right_hand_bias: float = 0.3
    """Sideways share added to each separating normal (right-hand rule against deadlock)."""
    rescue_iterations: Annotated[int, Field(ge=0)] = 10
    """SQP iterations of a cold-started solve (from the reference): the rescue when the
    warm-started solve fails, the first solve after a fallback, and the first solve of an
    episode. On ``tests/data/slow_swarm.yaml`` (seed 0) every cold solve that succeeded
    took at most 10 but one (17); those that ran on to 12-20 iterations, their QPs at the
    cap, failed all the same, after 120-210 ms of CPU each. It was 20 before."""
    qp_iterations: Annotated[int, Field(ge=1)] = 50
    """Most active-set iterations of one QP (qrqp) inside an SQP iteration, which bounds a
    solve's work. The QPs that converge on the shipped scenarios take at most 25; a
    degenerate one cycles between two active sets (one rate bound enforced, dropped,
    enforced …) with an unchanged iterate until the cap, which was qrqp's default 1000
    (about 100 ms per QP) before."""
    rescues_per_decision: Annotated[int, Field(ge=1)] = 2
    """Most rescue solves in one decision (`MPCTracker.begin_decision`): cold-started solves
    of a UAV whose warm-started solve failed in this decision, or whose last solve fell
    back to braking. A further such UAV brakes (the fallback) instead, so that a decision's
    work stays bounded when many solves fail together (one rescue costs up to
    ``rescue_iterations`` SQP iterations, about 100 ms of CPU when its QPs reach their cap).
    A UAV's first solve of an episode (or after `MPCTracker.reset`) is cold too, and not
    counted; the first solve after a fallback was not counted before either."""
    brake_gain: float = 1.0
    """Velocity damping of the fallback command, 1/s."""


class MPCTracker:
    """One NMPC problem built once and re-solved for any UAV of one airframe.

    Warm starts are kept per UAV index; `failures` counts fallbacks per UAV.
    """

    def __init__(
        self,
        params: QuadrotorParams,
        gains: ControllerGains,
        dt: float,
        cfg: MPCConfig = MPCConfig(),
        n_uavs: int = 1,
    ) -> None:
        self.params = params
        self.gains = gains
        self.cfg = cfg
        self.dt = float(dt)
        self.mass = float(params.mass)
        self.g = float(params.gravity)
        self.drag = float(params.linear_drag)
        self.tau = 1.0 / gains.att_kp_rp + 1.0 / gains.rate_kp_rp
        self.tilt = float(gains.max_tilt)
        self.t_min = cfg.thrust_min_ratio * self.mass * self.g
        self.t_max = cfg.thrust_max_ratio * 4.0 * float(params.max_thrust)
        self._build()
        self.failures = np.zeros(n_uavs, dtype=np.int64)
        self.solves = np.zeros(n_uavs, dtype=np.int64)
        self.rescues = np.zeros(n_uavs, dtype=np.int64)
        self._fell_back = np.zeros(n_uavs, dtype=bool)
        self._rescues_left = cfg.rescues_per_decision
        self._warm: list[np.ndarray | None] = [None] * n_uavs
        self._last_u: list[np.ndarray] = [self.hover_input() for _ in range(n_uavs)]

    # ---------------------------------------------------------------- model
    def _dynamics(self, x: ca.SX, u: ca.SX, psi: ca.SX) -> ca.SX:
        phi, th = x[6], x[7]
        zx = ca.cos(phi) * ca.sin(th) * ca.cos(psi) + ca.sin(phi) * ca.sin(psi)
        zy = ca.cos(phi) * ca.sin(th) * ca.sin(psi) - ca.sin(phi) * ca.cos(psi)
        zz = ca.cos(phi) * ca.cos(th)
        a = u[2] / self.mass
        acc = ca.vertcat(a * zx, a * zy, a * zz - self.g) - (self.drag / self.mass) * x[3:6]
        return ca.vertcat(x[3:6], acc, (u[0] - phi) / self.tau, (u[1] - th) / self.tau)

    def _build(self) -> None:
        cfg = self.cfg
        n = cfg.horizon
        x = ca.SX.sym("x", NX)
        u = ca.SX.sym("u", NU)
        psi = ca.SX.sym("psi")
        h = self.dt / cfg.substeps
        xn = x
        for _ in range(cfg.substeps):
            k1 = self._dynamics(xn, u, psi)
            k2 = self._dynamics(xn + h / 2 * k1, u, psi)
            k3 = self._dynamics(xn + h / 2 * k2, u, psi)
            k4 = self._dynamics(xn + h * k3, u, psi)
            xn = xn + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        self.step_fn = ca.Function("step", [x, u, psi], [xn])
        X = ca.SX.sym("X", NX, n + 1)
        U = ca.SX.sym("U", NU, n)
        x0 = ca.SX.sym("x0", NX)
        ref = ca.SX.sym("ref", 6, n + 1)
        uref = ca.SX.sym("uref", NU, n)
        yaw = ca.SX.sym("yaw")
        uprev = ca.SX.sym("uprev", NU)
        kn = cfg.neighbours
        others = ca.SX.sym("others", 3 * kn, n + 1)
        normals = ca.SX.sym("normals", 3 * kn, n + 1)
        sq = np.sqrt
        qp, qv = sq(np.array(cfg.q_pos)), sq(np.array(cfg.q_vel))
        ru, rd = sq(np.array(cfg.r_input)), sq(np.array(cfg.r_change))
        cost = 0
        cons = [X[:, 0] - x0]
        for k in range(n):
            e = X[:6, k + 1] - ref[:, k + 1]
            cost += ca.sumsqr(qp * e[:3]) + ca.sumsqr(qv * e[3:])
            cost += ca.sumsqr(ru * (U[:, k] - uref[:, k]))
            prev = uprev if k == 0 else U[:, k - 1]
            cost += ca.sumsqr(rd * (U[:, k] - prev))
            for q in range(kn):
                gap = X[:3, k + 1] - others[3 * q : 3 * q + 3, k + 1]
                along = ca.dot(normals[3 * q : 3 * q + 3, k + 1], gap)
                cost += cfg.separation_weight * ca.fmax(0.0, cfg.separation_distance - along) ** 2
            cons.append(X[:, k + 1] - self.step_fn(X[:, k], U[:, k], yaw))
            cons.append((U[0:2, k] - X[6:8, k]) / self.tau)
        nlp = {
            "x": ca.vertcat(ca.vec(X), ca.vec(U)),
            "p": ca.vertcat(
                x0, ca.vec(ref), ca.vec(uref), yaw, uprev, ca.vec(others), ca.vec(normals)
            ),
            "f": cost,
            "g": ca.vertcat(*cons),
        }
        quiet = {"print_iter": False, "print_header": False, "print_info": False,
                 "max_iter": cfg.qp_iterations}
        opts = {
            "qpsol": "qrqp",
            "max_iter": cfg.sqp_iterations,
            "print_header": False,
            "print_iteration": False,
            "print_status": False,
            "print_time": False,
            "error_on_fail": False,
            "show_eval_warnings": False,
            "qpsol_options": {**quiet, "error_on_fail": False},
        }
        self.solver = ca.nlpsol("mpc", "sqpmethod", nlp, opts)
        rescue_opts = {**opts, "max_iter": cfg.rescue_iterations}
        self.rescue = ca.nlpsol("mpc_rescue", "sqpmethod", nlp, rescue_opts)
        nxv = NX * (n + 1)
        self._nx = nxv
        xl = np.full((n + 1, NX), -np.inf)
        xu = np.full((n + 1, NX), np.inf)
        xl[1:, 2] = self.cfg.min_altitude
        xl[1:, 6:8] = -self.tilt
        xu[1:, 6:8] = self.tilt
        ul = np.tile([-self.tilt, -self.tilt, self.t_min], n)
        uu = np.tile([self.tilt, self.tilt, self.t_max], n)
        self.lbx = np.r_[xl.ravel(), ul]
        self.ubx = np.r_[xu.ravel(), uu]
        rate = float(self.gains.max_rate_rp)
        self.lbg = np.r_[np.zeros(NX), np.tile(np.r_[np.zeros(NX), -rate, -rate], n)]
        self.ubg = np.r_[np.zeros(NX), np.tile(np.r_[np.zeros(NX), rate, rate], n)]

    # ---------------------------------------------------------------- helpers
    def hover_input(self) -> np.ndarray:
        """Level attitude and the thrust that balances the weight."""
        return np.array([0.0, 0.0, self.mass * self.g])

    def feedforward(self, vel: np.ndarray, acc: np.ndarray, yaw: float) -> np.ndarray:
        """Roll, pitch, thrust (K, 3) that produce acceleration ``acc`` at velocity ``vel``."""
        f = self.mass * (acc + np.array([0.0, 0.0, self.g])) + self.drag * vel
        thrust = np.linalg.norm(f, axis=1)
        b3 = f / np.maximum(thrust, 1e-9)[:, None]
        c, s = math.cos(yaw), math.sin(yaw)
        # rotate into the yaw frame, then z = [cφ sθ, −sφ, cφ cθ]
        bx = c * b3[:, 0] + s * b3[:, 1]
        by = -s * b3[:, 0] + c * b3[:, 1]
        roll = np.arcsin(np.clip(-by, -1.0, 1.0))
        pitch = np.arctan2(bx, b3[:, 2])
        out = np.column_stack([roll, pitch, thrust])
        out[:, :2] = np.clip(out[:, :2], -self.tilt, self.tilt)
        out[:, 2] = np.clip(out[:, 2], self.t_min, self.t_max)
        return out

    def begin_decision(self, rescues: int | None = None) -> None:
        """Start a decision: its rescue solves are counted anew, at most ``rescues`` of them
        (default ``rescues_per_decision``; 0: a UAV that needs a rescue brakes instead)."""
        self._rescues_left = self.cfg.rescues_per_decision if rescues is None else int(rescues)

    def reset(self, uav: int | None = None) -> None:
        """Forget warm starts (one UAV or all)."""
        idx = range(len(self._warm)) if uav is None else [uav]
        for i in idx:
            self._warm[i] = None
            self._last_u[i] = self.hover_input()
            self._fell_back[i] = False

    def brake(self, vel: np.ndarray, z: float, z_ref: float, yaw: float) -> np.ndarray:
        """Fallback command: tilt against the velocity, thrust towards altitude ``z_ref``."""
        acc = -self.cfg.brake_gain * np.asarray(vel, dtype=float)
        acc[2] += self.gains.pos_kp_z * (z_ref - z)
        return self.feedforward(np.asarray(vel)[None], acc[None], yaw)[0]

    # ---------------------------------------------------------------- solve
    def solve(
        self,
        uav: int,
        pos: np.ndarray,
        vel: np.ndarray,
        roll_pitch: np.ndarray,
        yaw: float,
        ref_pos: np.ndarray,
        ref_vel: np.ndarray,
        ref_acc: np.ndarray,
        others: np.ndarray | None = None,
    ) -> tuple[np.ndarray, bool]:
        """One MPC solve; returns ``(roll, pitch, thrust)`` and whether the solve succeeded.

        ``ref_*`` are (horizon + 1, 3) samples of the reference at the prediction times,
        starting now. On failure the braking command is returned and counted.
        """
        n = self.cfg.horizon
        x0 = np.r_[pos, vel, roll_pitch]
        ff = self.feedforward(ref_vel[:n], ref_acc[:n], yaw)
        ref = np.hstack([ref_pos, ref_vel]).T
        guess = self.predicted_positions(uav)
        if guess is None:
            guess = np.repeat(np.asarray(pos, dtype=float)[None], n + 1, axis=0)
        p = np.r_[
            x0,
            ref.ravel(order="F"),
            ff.ravel(),
            yaw,
            self._last_u[uav],
            self._others(others, guess),
        ]
        xs = np.hstack([ref_pos, ref_vel, np.zeros((n + 1, 2))])
        xs[0] = x0
        cold = np.r_[xs.ravel(), ff.ravel()]
        self.solves[uav] += 1
        if not (np.all(np.isfinite(p)) and np.all(np.isfinite(cold))):
            return self._fallback(uav, pos, vel, ref_pos, yaw)
        lbx = self.lbx
        if pos[2] < self.cfg.min_altitude + 0.05:  # taking off: the floor starts below the UAV
            lbx = lbx.copy()
            lbx[NX + 2 : self._nx : NX] = min(self.cfg.min_altitude, float(pos[2]) - 0.05)
        # warm-started fast solve first; if it fails, a longer solve from the reference. A
        # cold solve that follows a failure (the warm solve's now, or the last solve's
        # fallback) is a rescue, drawn from the decision's budget.
        attempts = [(self.solver, self._warm[uav])] if self._warm[uav] is not None else []
        rescue = bool(attempts) or bool(self._fell_back[uav])
        if not rescue or self._rescues_left > 0:
            attempts.append((self.rescue, cold))
        w = None
        for solver, guess in attempts:
            if solver is self.rescue and rescue:
                self._rescues_left -= 1
            w = self._attempt(solver, guess, p, lbx)
            if w is not None:
                self.rescues[uav] += int(solver is self.rescue and rescue)
                break
        if w is None:
            return self._fallback(uav, pos, vel, ref_pos, yaw)
        xs = w[: self._nx].reshape(n + 1, NX)
        us = w[self._nx :].reshape(n, NU)
        self._warm[uav] = np.r_[
            np.vstack([xs[1:], xs[-1:]]).ravel(), np.vstack([us[1:], us[-1:]]).ravel()
        ]
        self._fell_back[uav] = False
        u = np.clip(us[0], [-self.tilt, -self.tilt, self.t_min], [self.tilt, self.tilt, self.t_max])
        self._last_u[uav] = u
        return u, True

    def _others(self, others: np.ndarray | None, guess: np.ndarray) -> np.ndarray:
        """Neighbour predictions and separating normals, packed for the solver.

        ``others`` (K, horizon + 1, 3); absent neighbours sit far away. The normal at each
        step points from the neighbour to this UAV's own guess (its previous prediction), so
        the separation term is a convex half-space penalty (a buffered-Voronoi style
        linearisation of ``|p − o| ≥ d``).
        """
        n, kn = self.cfg.horizon, self.cfg.neighbours
        packed = np.full((kn, n + 1, 3), FAR)
        if others is not None and len(others):
            k = min(kn, len(others))
            packed[:k] = np.asarray(others, dtype=float)[:k]
        diff = guess[None] - packed
        norm = np.linalg.norm(diff, axis=2, keepdims=True)
        normals = np.where(norm > 1e-6, diff / np.maximum(norm, 1e-6), [1.0, 0.0, 0.0])
        # right-hand rule: tilt each normal towards this UAV's right as seen when facing the
        # neighbour, so two UAVs meeting head-on both give way to their right, not stall
        right = np.stack([-normals[..., 1], normals[..., 0], np.zeros(normals.shape[:2])], -1)
        normals = normals + self.cfg.right_hand_bias * right
        normals /= np.maximum(np.linalg.norm(normals, axis=2, keepdims=True), 1e-9)
        # column-major (3·K, n+1): column k stacks the neighbours' vectors at step k
        pack = packed.transpose(1, 0, 2).reshape(n + 1, 3 * kn).ravel()
        nrm = normals.transpose(1, 0, 2).reshape(n + 1, 3 * kn).ravel()
        return np.r_[pack, nrm]

    def predicted_positions(self, uav: int) -> np.ndarray | None:
        """The last solve's predicted positions (horizon + 1, 3) shifted one step, or None."""
        warm = self._warm[uav]
        if warm is None:
            return None
        return warm[: self._nx].reshape(self.cfg.horizon + 1, NX)[:, :3].copy()

    def _attempt(
        self, solver: ca.Function, guess: np.ndarray, p: np.ndarray, lbx: np.ndarray
    ) -> np.ndarray | None:
        """One solver call; the primal solution, or None when it failed."""
        try:
            res = solver(x0=guess, p=p, lbx=lbx, ubx=self.ubx, lbg=self.lbg, ubg=self.ubg)
        except RuntimeError:
            return None
        w = np.asarray(res["x"]).ravel()
        ok = bool(solver.stats().get("success", False)) or self._acceptable(w)
        return w if ok and np.all(np.isfinite(w)) else None

    def _fallback(
        self, uav: int, pos: np.ndarray, vel: np.ndarray, ref_pos: np.ndarray, yaw: float
    ) -> tuple[np.ndarray, bool]:
        """Count a failure and return the braking command (altitude: reference or current)."""
        self.failures[uav] += 1
        self._warm[uav] = None
        self._fell_back[uav] = True
        z_ref = float(ref_pos[0, 2]) if np.isfinite(ref_pos[0, 2]) else float(pos[2])
        u = self.brake(vel, float(pos[2]), z_ref, yaw)
        self._last_u[uav] = u
        return u, False

    def _acceptable(self, w: np.ndarray) -> bool:
        """An iteration-limited SQP stop is fine when the iterate satisfies the bounds."""
        if not np.all(np.isfinite(w)):
            return False
        us = w[self._nx :].reshape(-1, NU)
        lo = np.array([-self.tilt, -self.tilt, self.t_min]) - 1e-6
        hi = np.array([self.tilt, self.tilt, self.t_max]) + 1e-6
        return bool(np.all(us >= lo) and np.all(us <= hi))
