#!/usr/bin/env python3
"""The exact stability limit of velocity Verlet on a linearised periodic hexagonal patch of bonded
discs, against the pair style's timestep estimate (src/core/stable_timestep.h), recomputed here:

  /usr/bin/python3 bench/timestep_patch.py

The patch is that of the stability suite (unittest/lammps/extreme.lmp): discs of diameter 0.02 m
and density 2600, kn 1e10, ks = kn / 2.5, the bonded width of a formation overlap of 1e-4 d,
dashpots 2 zeta sqrt(m k b) (m the mean mass), the rolling spring kn b^3 / 12. The estimate is
Gershgorin's bound on the rows of the mass-scaled stiffness K and dashpot matrix C with the
condition dt^2 K + 2 dt C <= 4; the exact limit is the largest dt at which the amplification
matrix of the scheme (dashpots read from the half-step velocity) has no eigenvalue beyond 1
(bisection). Prints their ratio for each damping ratio (docs/stability.md).
"""
import numpy as np

n = 6
r, rho = 0.01, 2600.0
m = rho * np.pi * r * r
inertia = 0.5 * m * r * r
kn = 1e10
ks = kn / 2.5
b = 2 * np.sqrt(2 * 2e-4 * r / (2 / r))
N = n * n


def links():
    """Each contact once: (i, j, unit normal from i to j), across the periodic boundaries."""
    out = []
    for row in range(n):
        for col in range(n):
            for dc, dr in ((1, 0), (0, 1), (-1, 1)):
                j = ((row + dr) % n) * n + (col + dc) % n
                e = np.array([dc + 0.5 * dr, np.sqrt(3) / 2 * dr])
                out.append((row * n + col, j, e / np.linalg.norm(e)))
    return out


def matrices(zeta):
    K = np.zeros((3 * N, 3 * N))
    C = np.zeros((3 * N, 3 * N))
    k = (kn * b, ks * b, kn * b ** 3 / 12)
    c = (2 * zeta * np.sqrt(m * kn * b), 2 * zeta * np.sqrt(m * ks * b),
         2 * zeta * np.sqrt(m * kn / b) * b ** 3 / 12)
    sm, si = 1 / np.sqrt(m), 1 / np.sqrt(inertia)
    for i, j, nv in links():
        t = np.array([-nv[1], nv[0]])
        g = np.zeros((3, 3 * N))    # normal, tangential, rolling
        g[0, 3 * i:3 * i + 2], g[0, 3 * j:3 * j + 2] = -nv * sm, nv * sm
        g[1, 3 * i:3 * i + 2], g[1, 3 * j:3 * j + 2] = -t * sm, t * sm
        g[1, 3 * i + 2] = g[1, 3 * j + 2] = -r * si
        g[2, 3 * i + 2], g[2, 3 * j + 2] = -si, si
        for ch in range(3):
            K += k[ch] * np.outer(g[ch], g[ch])
            C += c[ch] * np.outer(g[ch], g[ch])
    return K, C


def spectral_radius(K, C, dt):
    # state (x_n, u_n = x_n - x_{n-1}): u' = (I - dt C) u - dt^2 K x, x' = x + u'
    eye = np.eye(len(K))
    A = np.block([[eye - dt * dt * K, eye - dt * C], [-dt * dt * K, eye - dt * C]])
    return max(abs(np.linalg.eigvals(A)))


def estimate(K, C):
    rk, rc = np.abs(K).sum(1), np.abs(C).sum(1)
    return min(2 / (0.5 * c + np.sqrt(0.25 * c * c + k)) for k, c in zip(rk, rc))


def exact_limit(K, C, hi):
    lo = 0.0
    for _ in range(50):
        mid = 0.5 * (lo + hi)
        # the rigid motions are eigenvalues 1 with Jordan blocks: a tolerance above round-off
        if spectral_radius(K, C, mid) <= 1 + 1e-6:
            lo = mid
        else:
            hi = mid
    return lo


def main():
    print("| zeta | estimate (s) | exact limit (s) | limit / estimate |")
    print("| --- | --- | --- | --- |")
    for zeta in (0.0, 0.1, 0.5, 1.0, 5.0):
        K, C = matrices(zeta)
        est = estimate(K, C)
        lim = exact_limit(K, C, 10 * est)
        print(f"| {zeta:g} | {est:.4e} | {lim:.4e} | {lim / est:.3f} |")


if __name__ == "__main__":
    main()
