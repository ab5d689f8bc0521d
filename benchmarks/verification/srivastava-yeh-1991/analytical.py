#!/usr/bin/env python3
"""Srivastava & Yeh (1991), set 1: the analytical pressure heads of
reference.json, from the paper's series solution (their eq. 7, 10, 12).

Gardner soil, K = Ks exp(alpha psi), theta = theta_r + (theta_s - theta_r)
exp(alpha psi); column L = 1 m above a water table (psi = 0 at z = 0); steady
under q_A = 0.1 cm/h, top flux q_B = 0.9 cm/h from t = 0. With these models
the Richards equation is linear in K:
    (theta_s - theta_r)/Ks dK/dt = (1/alpha) d2K/dz2 + dK/dz,
    K_q(z) = q + (Ks - q) exp(-alpha z)                       (eq. 7)
    K(z,t) = K_B(z) + exp(-alpha z/2) sum a_n sin(l_n z)
             exp(-(l_n^2/alpha + alpha/4) Ks t/(theta_s - theta_r))
with l_n the roots of l cos(l L) + (alpha/2) sin(l L) = 0 (eq. 10) and a_n the
sine projections of exp(alpha z/2) (K_A - K_B) (eq. 12). Independent of the
C++ test's implementation (tests/fem/test_srivastava_yeh_1991.cc) except for
the formulae.

    python3 analytical.py   # prints the psi values at the probes
"""
import math

L, ks, alpha = 1.0, 0.01 / 3600.0, 10.0
theta_s, theta_r = 0.40, 0.06
q_a, q_b = 0.1 * ks, 0.9 * ks


def k_steady(q, z):
    return q + (ks - q) * math.exp(-alpha * z)


def root(n):
    f = lambda l: l * math.cos(l * L) + 0.5 * alpha * math.sin(l * L)
    lo, hi = (n - 0.5) * math.pi / L, n * math.pi / L
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if f(lo) * f(mid) <= 0:
            hi = mid
        else:
            lo = mid
    return 0.5 * (lo + hi)


def coefficient(l, m=4000):
    # Gauss-Legendre-free: composite Simpson on [0, L] with m intervals.
    num = den = 0.0
    for i in range(m + 1):
        z = L * i / m
        w = 1 if i in (0, m) else (4 if i % 2 else 2)
        w0 = math.exp(0.5 * alpha * z) * (k_steady(q_a, z) - k_steady(q_b, z))
        num += w * w0 * math.sin(l * z)
        den += w * math.sin(l * z) ** 2
    return num / den


terms = [(l, coefficient(l)) for l in (root(n) for n in range(1, 201))]


def psi(z, t):
    s = sum(a * math.sin(l * z) * math.exp(-(l * l / alpha + alpha / 4) * ks * t / (theta_s - theta_r))
            for l, a in terms)
    return math.log((k_steady(q_b, z) + math.exp(-0.5 * alpha * z) * s) / ks) / alpha


if __name__ == "__main__":
    for hours in (1, 5, 10, 20, 100):
        print(hours, [round(psi(z, hours * 3600.0), 6) for z in (0.25, 0.5, 0.75, 1.0)])
