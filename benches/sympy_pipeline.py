#!/usr/bin/env python3
"""The issue-4 pipeline in SymPy, for a side-by-side timing with rotorproof.

Quadrotor (3.1)-(3.9) with drag -c_t*v, at the general fixed attitude with
phi, theta, psi symbolic (through half-angle tangents, as rotorproof does) and
m, J_x, J_y, J_z symbolic; c_t, c_r, g from Table 6.1. Steps: trim, Jacobians,
G(s) = C (sI - A)^-1 B, relative degrees, the modified left interactor from the
Markov parameters, K_p and its leading principal minors.

    pip install sympy        # if it is not installed
    python3 benches/sympy_pipeline.py [--skip-transfer]

Prints the time of each step and the total. The Rust side is
`cargo bench --bench pipeline` (root benches/pipeline.rs).
"""
import sys
import time

import sympy as sp


def half_angle(t):
    return 2 * t / (1 + t**2), (1 - t**2) / (1 + t**2)


def model():
    xE, yE, zE, vx, vy, vz, ph, th, ps, p, q, r = sp.symbols("x_E y_E z_E vx vy vz phi theta psi p q r")
    Fz, Tx, Ty, Tz = sp.symbols("F_z T_x T_y T_z")
    m, Jx, Jy, Jz = sp.symbols("m J_x J_y J_z", positive=True)
    ct, cr, g = sp.Rational(1, 4), sp.Rational(1, 1000), sp.Rational(49, 5)
    S, C = sp.sin, sp.cos
    f = sp.Matrix([
        vx, vy, vz,
        (S(ph) * S(ps) + C(ph) * S(th) * C(ps)) * Fz / m - ct * vx,
        (C(ph) * S(th) * S(ps) - S(ph) * C(ps)) * Fz / m - ct * vy,
        C(ph) * C(th) * Fz / m - g - ct * vz,
        p + q * S(ph) * sp.tan(th) + r * C(ph) * sp.tan(th),
        q * C(ph) - r * S(ph),
        (q * S(ph) + r * C(ph)) / C(th),
        q * r * (Jy - Jz) / Jx - cr * p / Jx + Tx / Jx,
        p * r * (Jz - Jx) / Jy - cr * q / Jy + Ty / Jy,
        p * q * (Jx - Jy) / Jz - cr * r / Jz + Tz / Jz,
    ])
    x = sp.Matrix([xE, yE, zE, vx, vy, vz, ph, th, ps, p, q, r])
    u = sp.Matrix([Fz, Tx, Ty, Tz])
    return f, x, u, (m, g, ct)


def linearize(f, x, u, params):
    m, g, ct = params
    tph, tth, tps = sp.symbols("t_phi t_theta t_psi")
    (sph, cph), (sth, cth), (sps, cps) = half_angle(tph), half_angle(tth), half_angle(tps)
    Fz = m * g / (cph * cth)
    vx = (sph * sps + cph * sth * cps) * Fz / (m * ct)
    vy = (cph * sth * sps - sph * cps) * Fz / (m * ct)
    A = f.jacobian(x)
    B = f.jacobian(u)
    ph, th, ps = x[6], x[7], x[8]
    trig = {sp.sin(ph): sph, sp.cos(ph): cph, sp.sin(th): sth, sp.cos(th): cth, sp.sin(ps): sps, sp.cos(ps): cps,
            sp.tan(th): sth / cth}
    point = {x[3]: vx, x[4]: vy, x[5]: 0, x[9]: 0, x[10]: 0, x[11]: 0, u[0]: Fz, u[1]: 0, u[2]: 0, u[3]: 0}

    def at(M):
        M = M.subs(point)
        M = M.subs({sp.tan(th): sth / cth, sp.sec(th): 1 / cth}).subs(trig)
        return M.applyfunc(sp.cancel)

    return at(A), at(B)


def output_matrix():
    C = sp.zeros(4, 12)
    for row, col in enumerate([2, 1, 0, 8]):
        C[row, col] = 1
    return C


def markov(A, B, C, k_max):
    out, AkB = [], B
    for _ in range(k_max + 1):
        out.append((C * AkB).applyfunc(sp.cancel))
        AkB = (A * AkB).applyfunc(sp.cancel)
    return out


def interactor(mk, n, a=1):
    """Tao's row-by-row construction from Markov parameters; returns (xi rows as
    polynomial vectors in s, K_p)."""
    s = sp.Symbol("s")
    M = mk[0].shape[0]
    xi, kp_rows = [], []

    def limit_row(poly_row):
        # lim_{s→∞} p(s)·G(s) = Σ_c Σ_l coeff_l(p_c)·(C A^{l-1} B)[c, :]
        acc = sp.zeros(1, M)
        for c in range(M):
            if poly_row[c] == 0:
                continue
            coeffs = sp.Poly(poly_row[c], s).all_coeffs()[::-1]
            for l, cl in enumerate(coeffs):
                if l >= 1 and l - 1 < len(mk):
                    acc += cl * mk[l - 1][c, :]
        return acc.applyfunc(sp.cancel)

    for i in range(M):
        k = next(k for k in range(len(mk)) if any(e != 0 for e in mk[k][i, :])) + 1
        row = [sp.Integer(0)] * M
        row[i] = (s + a) ** k
        while True:
            lim = limit_row(row)
            if not kp_rows or sp.Matrix.vstack(sp.Matrix(kp_rows), lim).rank(simplify=True) > len(kp_rows):
                break
            alpha, _ = sp.Matrix(kp_rows).T.gauss_jordan_solve(lim.T)
            row = [sp.expand((s + a) * (row[c] - sum(alpha[j] * xi[j][c] for j in range(len(xi))))) for c in range(M)]
            row = [sp.cancel(e) for e in row]
            k += 1
            if k > n:
                raise ValueError(f"row {i} depends on the rows above")
        xi.append(row)
        kp_rows.append(list(lim))
    return xi, sp.Matrix(kp_rows)


def main():
    skip_transfer = "--skip-transfer" in sys.argv
    timings = {}
    t0 = time.perf_counter()
    f, x, u, params = model()
    A, B = linearize(f, x, u, params)
    C = output_matrix()
    timings["trim + Jacobians"] = time.perf_counter() - t0
    if not skip_transfer:
        t = time.perf_counter()
        s = sp.Symbol("s")
        G = (C * (s * sp.eye(12) - A).LUsolve(B)).applyfunc(sp.cancel)
        timings["G(s) = C(sI-A)^-1 B"] = time.perf_counter() - t
    t = time.perf_counter()
    mk = markov(A, B, C, 12)
    xi, kp = interactor(mk, 12)
    minors = [sp.cancel(kp[:k, :k].det()) for k in range(1, 5)]
    timings["Markov + interactor + K_p + minors"] = time.perf_counter() - t
    total = time.perf_counter() - t0
    for k, v in timings.items():
        print(f"{k:40s} {v:8.3f} s")
    print(f"{'total':40s} {total:8.3f} s")
    print("K_p diagonal:", [sp.simplify(kp[i, i]) for i in range(4)])
    print("minor 1:", minors[0])


if __name__ == "__main__":
    main()
