"""Dryden turbulence, low-altitude form of MIL-F-8785C (also MIL-HDBK-1797), as a filter per UAV.

Scale lengths and intensities (MIL-F-8785C §3.7.2.3, h < 1000 ft, h and L in feet)::

    L_w = h,   L_u = L_v = h / (0.177 + 0.000823 h)^1.2
    sigma_w = 0.1 W20,   sigma_u = sigma_v = sigma_w / (0.177 + 0.000823 h)^0.4

with W20 the wind speed 20 ft above ground. The spectra (MIL-F-8785C Table 4) in time at
airspeed V give the autocorrelations::

    R_u(t) = sigma_u^2 exp(-V t / L_u)
    R_v(t) = sigma_v^2 (1 - V t / (2 L_v)) exp(-V t / L_v)     (w alike)

produced by the shaping filters ``H_u(s) ~ 1 / (1 + (L_u/V) s)`` and
``H_v(s) ~ (1 + sqrt(3) (L_v/V) s) / (1 + (L_v/V) s)^2`` driven by white noise. Each filter
is discretised exactly for the step ``dt``: with the continuous state ``x' = A x + B eta``,
``x_{k+1} = Phi x_k + G n_k`` with ``Phi = exp(A dt)``, ``n_k ~ N(0, I)`` and
``G G^T = P - Phi P Phi^T`` (P the stationary covariance, ``A P + P A^T + B B^T = 0``), so
the sampled gusts have the spectrum's variance and autocorrelation at every lag that is a
multiple of ``dt``, for any ``dt``. The filter is started from its stationary distribution.

Choice: the reference altitude and airspeed are fixed per scenario (time-invariant filters);
each UAV gets its own independent gust process (the model says nothing of the correlation
between nearby aircraft).
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import numba as nb
import numpy as np
from scipy.linalg import expm, solve_continuous_lyapunov

__all__ = ["N_GUST_STATES", "DrydenFilter", "dryden_advance", "scales", "shaping_model"]

FT = 0.3048
"""Metres per foot."""
MIN_ALTITUDE_FT = 10.0
"""Lowest altitude of the low-altitude form (MIL-F-8785C), ft."""
N_GUST_STATES = 5
"""Filter states per UAV: 1 for u, 2 for v, 2 for w."""


def scales(altitude_m: float, w20: float) -> tuple[np.ndarray, np.ndarray]:
    """Scale lengths ``(L_u, L_v, L_w)`` (m) and intensities ``(sigma_u, sigma_v, sigma_w)``
    (units of ``w20``) at ``altitude_m`` (held at 10 ft at least)."""
    h = max(altitude_m / FT, MIN_ALTITUDE_FT)
    base = 0.177 + 0.000823 * h
    l_uv = h / base**1.2 * FT
    sigma_w = 0.1 * w20
    sigma_uv = sigma_w / base**0.4
    return np.array([l_uv, l_uv, h * FT]), np.array([sigma_uv, sigma_uv, sigma_w])


def shaping_model(kind: str, sigma: float, tau: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Continuous state space ``(A, B, C)`` of one Dryden shaping filter with output variance
    ``sigma^2`` and time scale ``tau = L / V`` (s); ``kind`` ``"u"`` (first order) or ``"vw"``."""
    if kind == "u":
        a = np.array([[-1.0 / tau]])
        b = np.array([[1.0]])
        c = np.array([[1.0]])
    else:
        a = np.array([[0.0, 1.0], [-1.0 / tau**2, -2.0 / tau]])
        b = np.array([[0.0], [1.0]])
        c = np.array([[1.0, math.sqrt(3.0) * tau]])
    p = solve_continuous_lyapunov(a, -b @ b.T)
    var = float((c @ p @ c.T)[0, 0])
    return a, b, c * (sigma / math.sqrt(var)) if var > 0.0 else c * 0.0


@dataclass(frozen=True, eq=False)
class DrydenFilter:
    """The three shaping filters, exactly discretised for ``dt`` and stacked block-diagonally."""

    phi: np.ndarray
    """(5, 5) state transition over one step."""
    gain: np.ndarray
    """(5, 5) lower-triangular noise gain G, ``G G^T = P - Phi P Phi^T``."""
    out: np.ndarray
    """(3, 5) output rows: gusts (u, v, w) = out @ x, m/s."""
    start: np.ndarray
    """(5, 5) lower-triangular factor of the stationary covariance, to draw a start state."""
    sigma: np.ndarray
    """(3,) intensities sigma_u, sigma_v, sigma_w, m/s."""
    length: np.ndarray
    """(3,) scale lengths L_u, L_v, L_w, m."""
    airspeed: float
    """Reference airspeed V, m/s."""

    @classmethod
    @functools.cache
    def cached(cls, altitude_m: float, w20: float, airspeed: float, dt: float) -> DrydenFilter:
        """:meth:`design`, computed once per set of arguments (the filter is read-only)."""
        return cls.design(altitude_m, w20, airspeed, dt)

    @classmethod
    def design(cls, altitude_m: float, w20: float, airspeed: float, dt: float) -> DrydenFilter:
        """The filter at ``altitude_m`` for wind ``w20`` (m/s), airspeed V (m/s), step ``dt``."""
        length, sigma = scales(altitude_m, w20)
        phi = np.zeros((N_GUST_STATES, N_GUST_STATES))
        cov = np.zeros_like(phi)
        out = np.zeros((3, N_GUST_STATES))
        blocks = ((0, 1, "u"), (1, 3, "vw"), (3, 5, "vw"))
        for axis, (lo, hi, kind) in enumerate(blocks):
            a, b, c = shaping_model(kind, float(sigma[axis]), float(length[axis]) / airspeed)
            p = solve_continuous_lyapunov(a, -b @ b.T)
            phi[lo:hi, lo:hi] = expm(a * dt)
            cov[lo:hi, lo:hi] = p
            out[axis, lo:hi] = c[0]
        q = cov - phi @ cov @ phi.T
        q = 0.5 * (q + q.T)
        return cls(phi, np.linalg.cholesky(q), out, np.linalg.cholesky(cov), sigma, length,
                   float(airspeed))


@nb.njit(cache=True)
def dryden_advance(state, phi, gain, out, noise, gusts):
    """Advance every UAV's filter one step per noise row and write the gusts, in place.

    Shapes: state (P, 5); phi, gain (5, 5); out (3, 5); noise (P, S, 5) standard normals;
    gusts (P, S, 3) written with (u, v, w) after each of the S steps.

    The matrices are block-diagonal over the states (u), (v, v'), (w, w') as
    :meth:`DrydenFilter.design` builds them, so only the blocks are multiplied: the sums
    are those of the full products without their zero terms, in the same order.
    """
    p00 = phi[0, 0]
    p11, p12, p21, p22 = phi[1, 1], phi[1, 2], phi[2, 1], phi[2, 2]
    p33, p34, p43, p44 = phi[3, 3], phi[3, 4], phi[4, 3], phi[4, 4]
    g00, g11, g21, g22 = gain[0, 0], gain[1, 1], gain[2, 1], gain[2, 2]
    g33, g43, g44 = gain[3, 3], gain[4, 3], gain[4, 4]
    o00, o11, o12, o23, o24 = out[0, 0], out[1, 1], out[1, 2], out[2, 3], out[2, 4]
    for i in range(state.shape[0]):
        s0, s1, s2, s3, s4 = state[i, 0], state[i, 1], state[i, 2], state[i, 3], state[i, 4]
        for k in range(noise.shape[1]):
            x0 = p00 * s0 + g00 * noise[i, k, 0]
            x1 = p11 * s1 + p12 * s2 + g11 * noise[i, k, 1]
            x2 = p21 * s1 + p22 * s2 + g21 * noise[i, k, 1] + g22 * noise[i, k, 2]
            x3 = p33 * s3 + p34 * s4 + g33 * noise[i, k, 3]
            x4 = p43 * s3 + p44 * s4 + g43 * noise[i, k, 3] + g44 * noise[i, k, 4]
            s0, s1, s2, s3, s4 = x0, x1, x2, x3, x4
            gusts[i, k, 0] = o00 * x0
            gusts[i, k, 1] = o11 * x1 + o12 * x2
            gusts[i, k, 2] = o23 * x3 + o24 * x4
        state[i, 0], state[i, 1], state[i, 2], state[i, 3], state[i, 4] = s0, s1, s2, s3, s4
