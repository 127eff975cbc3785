/// diag(a^k_i)·r (`R_SCALE`): W_m = ξ_m⁻¹ has DC gain a^−k_i, so y_m → r at steady
/// state; all ones for a = 1.
fn scale_reference(r: &[f64; M]) -> [f64; M] {
    let mut s = *r;
    for (v, k) in s.iter_mut().zip(&R_SCALE) {
        *v *= k;
    }
    s
}

fn all_finite<const L: usize>(v: &[f64; L]) -> bool {
    v.iter().all(|x| x.is_finite())
}

fn dot<const L: usize>(a: &[f64; L], b: &[f64; L]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

fn mat_vec<const R: usize, const C: usize>(a: &[[f64; C]; R], v: &[f64; C]) -> [f64; R] {
    let mut out = [0.0; R];
    for (o, row) in out.iter_mut().zip(a) {
        *o = dot(row, v);
    }
    out
}

fn add<const L: usize>(a: &[f64; L], b: &[f64; L]) -> [f64; L] {
    let mut out = *a;
    for (o, v) in out.iter_mut().zip(b) {
        *o += v;
    }
    out
}

fn sub<const L: usize>(a: &[f64; L], b: &[f64; L]) -> [f64; L] {
    let mut out = *a;
    for (o, v) in out.iter_mut().zip(b) {
        *o -= v;
    }
    out
}

/// One sample of a discrete SISO system: returns y = C z + D u, then z ← Ad z + Bd u.
fn lag_step(
    ad: &[[f64; K]; K],
    bd: &[f64; K],
    cd: &[f64; K],
    dd: f64,
    z: &mut [f64; K],
    u: f64,
) -> f64 {
    let y = dot(cd, z) + dd * u;
    let mut next = [0.0; K];
    for ((n, row), b) in next.iter_mut().zip(ad).zip(bd) {
        *n = dot(row, z) + b * u;
    }
    *z = next;
    y
}

/// A bank of SISO filters, channel c driven by u[c].
fn bank_step<const C: usize>(
    ad: &[[[f64; K]; K]; C],
    bd: &[[f64; K]; C],
    cd: &[[f64; K]; C],
    dd: &[f64; C],
    z: &mut [[f64; K]; C],
    u: &[f64; C],
) -> [f64; C] {
    let mut y = [0.0; C];
    let channels = ad.iter().zip(bd).zip(cd).zip(dd);
    for ((((((a, b), c), d), zc), uc), yc) in channels.zip(z.iter_mut()).zip(u).zip(y.iter_mut()) {
        *yc = lag_step(a, b, c, *d, zc, *uc);
    }
    y
}

/// h(s) applied to every component of u.
fn h_step<const C: usize>(z: &mut [[f64; K]; C], u: &[f64; C]) -> [f64; C] {
    let mut y = [0.0; C];
    for ((zc, uc), yc) in z.iter_mut().zip(u).zip(y.iter_mut()) {
        *yc = lag_step(&H_AD, &H_BD, &H_CD, H_DD, zc, *uc);
    }
    y
}

/// (sin, cos) of ω_k(t + T) from those of ω_k t: the rotation through ω_k T,
/// then one Newton step for 1/|·| back to the unit circle, so rounding does not
/// grow or shrink the amplitude over long runs.
fn rotate(basis: &[[f64; 2]; NF]) -> [[f64; 2]; NF] {
    let mut next = *basis;
    for ((sc, c), s) in next.iter_mut().zip(&BASIS_COS_T).zip(&BASIS_SIN_T) {
        let (sn, cs) = (sc[0] * c + sc[1] * s, sc[1] * c - sc[0] * s);
        let g = 0.5 * (3.0 - (sn * sn + cs * cs));
        *sc = [g * sn, g * cs];
    }
    next
}
