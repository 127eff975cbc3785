/// The priority allocation (crate doc): the rotor thrusts for the wrench deviation
/// `w` = (F_z, T_x, T_y, T_z) about the thrusts `base`, always inside [`F_MIN`, `F_MAX`].
/// base + D·w itself when that is attainable (D = `ALLOC_D`, C_a·D = I); otherwise yaw
/// is scaled down first, then the thrust shifted to the nearest value that keeps roll and
/// pitch, and roll and pitch are scaled only when no thrust attains them. A fixed number
/// of passes over the rotors, no iteration, no panic; the same steps as
/// `rotorproof_codegen::allocate::desaturate` (crates/codegen/src/allocate.rs).
pub fn desaturate(base: &[f64; NR], w: &[f64; 4]) -> [f64; NR] {
    let wanted = thrusts(base, w, [true; 4]);
    if inside(&wanted) {
        return wanted;
    }
    let base: [f64; NR] = core::array::from_fn(|j| clamp(base[j], F_MIN[j], F_MAX[j]));
    let rest = thrusts(&base, w, [true, true, true, false]);
    let placed = if inside(&rest) {
        rest
    } else {
        let roll_pitch = [false, true, true, false];
        let last = thrusts(&base, w, roll_pitch);
        let dir: [f64; NR] = core::array::from_fn(|j| ALLOC_D[j][0]);
        let (s_lo, s_hi) = span(&last, &dir);
        if s_lo <= s_hi {
            along(&last, &dir, clamp(w[0], s_lo, s_hi))
        } else {
            let c = thrusts(&[0.0; NR], w, roll_pitch);
            let s = largest_scale(&base, &c, &dir);
            let scaled = along(&base, &c, s);
            let (t_lo, t_hi) = span(&scaled, &dir);
            along(&scaled, &dir, clamp(w[0], t_lo, t_hi))
        }
    };
    let first = thrusts(&[0.0; NR], w, [false, false, false, true]);
    let (s_lo, s_hi) = span(&placed, &first);
    let s = if s_lo <= s_hi {
        clamp(s_hi, 0.0, 1.0)
    } else {
        0.0
    };
    let f = along(&placed, &first, s);
    core::array::from_fn(|j| clamp(f[j], F_MIN[j], F_MAX[j]))
}

/// max(lo, min(hi, x)): no panic when rounding leaves lo > hi (unlike `f64::clamp`).
fn clamp(x: f64, lo: f64, hi: f64) -> f64 {
    x.max(lo).min(hi)
}

/// base + Σ_{k in axes} D_k·w_k.
fn thrusts(base: &[f64; NR], w: &[f64; 4], axes: [bool; 4]) -> [f64; NR] {
    core::array::from_fn(|j| {
        let mut sum = 0.0;
        for k in 0..4 {
            sum += if axes[k] { ALLOC_D[j][k] * w[k] } else { 0.0 };
        }
        base[j] + sum
    })
}

/// a + s·d.
fn along(a: &[f64; NR], d: &[f64; NR], s: f64) -> [f64; NR] {
    core::array::from_fn(|j| a[j] + s * d[j])
}

fn inside(f: &[f64; NR]) -> bool {
    (0..NR).all(|j| F_MIN[j] <= f[j] && f[j] <= F_MAX[j])
}

/// The s with F_MIN ≤ a + s·d ≤ F_MAX, as [s_lo, s_hi] (empty: s_lo > s_hi).
fn span(a: &[f64; NR], d: &[f64; NR]) -> (f64, f64) {
    let (mut s_lo, mut s_hi) = (f64::NEG_INFINITY, f64::INFINITY);
    for j in 0..NR {
        let (lo, hi) = (F_MIN[j], F_MAX[j]);
        if d[j] == 0.0 {
            if !(lo <= a[j] && a[j] <= hi) {
                return (f64::INFINITY, f64::NEG_INFINITY);
            }
        } else {
            let (p, q) = ((lo - a[j]) / d[j], (hi - a[j]) / d[j]);
            s_lo = s_lo.max(p.min(q));
            s_hi = s_hi.min(p.max(q));
        }
    }
    (s_lo, s_hi)
}

/// The largest s in [0, 1] for which some t puts b + s·c + t·d inside: rotor j bounds t
/// to [L_j − s·g_j, U_j − s·g_j] (g_j = c_j/d_j), and these meet iff L_j − s·g_j ≤
/// U_k − s·g_k for every pair j, k; a rotor without d bounds s alone.
fn largest_scale(b: &[f64; NR], c: &[f64; NR], d: &[f64; NR]) -> f64 {
    let mut s: f64 = 1.0;
    let mut bounds = [(0.0, 0.0, 0.0); NR];
    for j in 0..NR {
        let (lo, hi) = (F_MIN[j] - b[j], F_MAX[j] - b[j]);
        if d[j] == 0.0 {
            if c[j] > 0.0 {
                s = s.min(hi / c[j]);
            } else if c[j] < 0.0 {
                s = s.min(lo / c[j]);
            }
            bounds[j] = (f64::NEG_INFINITY, f64::INFINITY, 0.0);
        } else {
            let (p, q) = (lo / d[j], hi / d[j]);
            bounds[j] = (p.min(q), p.max(q), c[j] / d[j]);
        }
    }
    for &(l, _, gj) in &bounds {
        for &(_, u, gk) in &bounds {
            if gk > gj {
                s = s.min((u - l) / (gk - gj));
            }
        }
    }
    s.max(0.0)
}
