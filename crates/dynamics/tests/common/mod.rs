//! Shared test helpers: an independent f64 transcription of the nonlinear
//! equations (real sin/cos, no symbolic code), central differences, and
//! conversions of exact results to doubles.

#![allow(dead_code, clippy::needless_range_loop)]

use rotorproof_dynamics::{Angle, Drag, Linearization, Model, Param, Params, RatFunc, State};
use rotorproof_field::{Field, OrderedField, Q};

/// Numeric parameters used throughout (exact rationals; the doubles below
/// are their nearest values).
pub const M: (i64, i64) = (3, 2);
pub const JX: (i64, i64) = (1, 50);
pub const JY: (i64, i64) = (3, 100);
pub const JZ: (i64, i64) = (1, 20);
pub const CT: (i64, i64) = (1, 4);
pub const CR: (i64, i64) = (1, 100);
pub const G: (i64, i64) = (981, 100);

pub fn qq((n, d): (i64, i64)) -> Q {
    Q::new(n, d)
}

pub fn numeric_params() -> Params {
    Params::symbolic()
        .with(Param::Mass, qq(M))
        .with(Param::Jx, qq(JX))
        .with(Param::Jy, qq(JY))
        .with(Param::Jz, qq(JZ))
        .with(Param::Ct, qq(CT))
        .with(Param::Cr, qq(CR))
        .with(Param::Gravity, qq(G))
}

/// The parameters as doubles, for the f64 model.
#[derive(Clone, Copy, Debug)]
pub struct P {
    pub m: f64,
    pub jx: f64,
    pub jy: f64,
    pub jz: f64,
    pub ct: f64,
    pub cr: f64,
    pub g: f64,
}

fn fr((n, d): (i64, i64)) -> f64 {
    n as f64 / d as f64
}

pub fn numeric_p() -> P {
    P {
        m: fr(M),
        jx: fr(JX),
        jy: fr(JY),
        jz: fr(JZ),
        ct: fr(CT),
        cr: fr(CR),
        g: fr(G),
    }
}

/// (3.1)–(3.9) (`full = false`, u = (F_z, T_x, T_y, T_z)) or (3.17)–(3.25)
/// (`full = true`, u = (F_x, F_y, F_z, T_x, T_y, T_z)), typed directly from
/// the printed equations with real trigonometry.
pub fn f_nl(x: &[f64; 12], u: &[f64], p: &P, full: bool, drag: Drag) -> [f64; 12] {
    let [_, _, _, xd, yd, zd, phi, th, psi, pr, qr, rr] = *x;
    let (fx, fy, fz, tx, ty, tz) = if full {
        (u[0], u[1], u[2], u[3], u[4], u[5])
    } else {
        (0.0, 0.0, u[0], u[1], u[2], u[3])
    };
    let (sf, cf, st, ct, sp, cp) = (
        phi.sin(),
        phi.cos(),
        th.sin(),
        th.cos(),
        psi.sin(),
        psi.cos(),
    );
    let tt = st / ct;
    let k = match drag {
        Drag::Absolute => p.ct,
        Drag::PerMass => p.ct / p.m,
    };
    let xdd = ct * cp * fx / p.m
        + (sf * st * cp - cf * sp) * fy / p.m
        + (sf * sp + cf * st * cp) * fz / p.m
        - k * xd;
    let ydd = ct * sp * fx / p.m
        + (cf * cp + sf * st * sp) * fy / p.m
        + (cf * st * sp - sf * cp) * fz / p.m
        - k * yd;
    let zdd = -st * fx / p.m + sf * ct * fy / p.m + cf * ct * fz / p.m - p.g - k * zd;
    let pd = qr * rr * (p.jy - p.jz) / p.jx - p.cr * pr / p.jx + tx / p.jx;
    let qd = pr * rr * (p.jz - p.jx) / p.jy - p.cr * qr / p.jy + ty / p.jy;
    let rd = pr * qr * (p.jx - p.jy) / p.jz - p.cr * rr / p.jz + tz / p.jz;
    let phid = pr + qr * sf * tt + rr * cf * tt;
    let thd = qr * cf - rr * sf;
    let psid = (qr * sf + rr * cf) / ct;
    [xd, yd, zd, xdd, ydd, zdd, phid, thd, psid, pd, qd, rd]
}

/// Central-difference Jacobians (∂f/∂x, ∂f/∂u) of [`f_nl`].
pub fn fd_jacobians(
    x: &[f64; 12],
    u: &[f64],
    p: &P,
    full: bool,
    drag: Drag,
) -> (Vec<Vec<f64>>, Vec<Vec<f64>>) {
    let h = 1e-5;
    let mut a = vec![vec![0.0; 12]; 12];
    for j in 0..12 {
        let (mut xp, mut xm) = (*x, *x);
        let hj = h * x[j].abs().max(1.0);
        xp[j] += hj;
        xm[j] -= hj;
        let (fp, fm) = (f_nl(&xp, u, p, full, drag), f_nl(&xm, u, p, full, drag));
        for i in 0..12 {
            a[i][j] = (fp[i] - fm[i]) / (2.0 * hj);
        }
    }
    let mut b = vec![vec![0.0; u.len()]; 12];
    for j in 0..u.len() {
        let (mut up, mut um) = (u.to_vec(), u.to_vec());
        let hj = h * u[j].abs().max(1.0);
        up[j] += hj;
        um[j] -= hj;
        let (fp, fm) = (f_nl(x, &up, p, full, drag), f_nl(x, &um, p, full, drag));
        for i in 0..12 {
            b[i][j] = (fp[i] - fm[i]) / (2.0 * hj);
        }
    }
    (a, b)
}

/// The double of a constant rational function (panics otherwise: a test bug).
pub fn num(r: &RatFunc) -> f64 {
    r.as_constant()
        .unwrap_or_else(|| panic!("not a constant: {r}"))
        .to_f64()
}

pub fn angle_f64(a: &Angle) -> f64 {
    2.0 * num(a.half_tan()).atan()
}

/// The state as doubles (angles through 2·atan(t)).
pub fn state_f64(s: &State) -> [f64; 12] {
    let mut x = [0.0; 12];
    for i in 0..3 {
        x[i] = num(&s.position[i]);
        x[3 + i] = num(&s.velocity[i]);
        x[6 + i] = angle_f64(&s.attitude[i]);
        x[9 + i] = num(&s.rates[i]);
    }
    x
}

pub fn close(exact: f64, approx: f64) -> bool {
    (exact - approx).abs() <= 1e-6 * exact.abs().max(1.0)
}

/// Asserts that the exact A and B of a fully numeric linearization match
/// central differences of the f64 model at the same point.
pub fn assert_matches_fd(lin: &Linearization, full: bool, drag: Drag) {
    let x = state_f64(&lin.x_o);
    let u: Vec<f64> = lin.u_o.iter().map(num).collect();
    let (a_fd, b_fd) = fd_jacobians(&x, &u, &numeric_p(), full, drag);
    for i in 0..12 {
        for j in 0..12 {
            let e = num(&lin.a[(i, j)]);
            assert!(
                close(e, a_fd[i][j]),
                "{}: A[{i}][{j}] exact {e} vs fd {}",
                lin.condition,
                a_fd[i][j]
            );
        }
        for j in 0..u.len() {
            let e = num(&lin.b[(i, j)]);
            assert!(
                close(e, b_fd[i][j]),
                "{}: B[{i}][{j}] exact {e} vs fd {}",
                lin.condition,
                b_fd[i][j]
            );
        }
    }
    // The offset is f(x_o, u_o) less the nominal drift ξ̇_o in the position rows.
    let mut f = f_nl(&x, &u, &numeric_p(), full, drag);
    for i in 0..3 {
        f[i] -= x[3 + i];
    }
    for i in 0..12 {
        let e = num(&lin.offset[i]);
        assert!(
            close(e, f[i]),
            "{}: offset[{i}] exact {e} vs f64 {}",
            lin.condition,
            f[i]
        );
    }
}

/// Exact equality as functions: the difference is the zero function. (Does
/// not rely on both sides being in canonical form.)
pub fn same(a: &RatFunc, b: &RatFunc) -> bool {
    (a - b).is_zero()
}

/// [`same`] entrywise, with a readable failure message.
#[track_caller]
pub fn assert_same(found: &[RatFunc], expected: &[RatFunc]) {
    assert_eq!(found.len(), expected.len());
    for (i, (f, e)) in found.iter().zip(expected).enumerate() {
        assert!(same(f, e), "entry {i}: found {f}, expected {e}");
    }
}

pub fn under(drag: Drag) -> Model {
    Model::under_actuated(drag)
}

pub fn full(drag: Drag) -> Model {
    Model::fully_actuated(drag)
}

pub fn t(n: i64, d: i64) -> Angle {
    Angle::from_half_tan(Q::new(n, d))
}

pub fn rq(n: i64, d: i64) -> RatFunc {
    RatFunc::constant(Q::new(n, d))
}

pub fn var(name: &str) -> RatFunc {
    RatFunc::var(name)
}
