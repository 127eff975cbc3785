//! Priority allocation of a wrench demand into the rotors' thrust ranges: the output
//! stage of the rotor-commanding crates (`distributed`, `failure`), written once here
//! in f64 for the reference laws and for any caller (a flight-stack comparison), and
//! once more, with the fixed order [`Priority::FLIGHT`], in the generated `no_std`
//! crates (templates/common/allocate.rs).
//!
//! The rotor thrusts are f = b + D·ŵ: b a base (the trim), D (n × 4, row-major) the
//! distributor whose column k is the thrust direction of wrench axis k
//! (F_z, T_x, T_y, T_z), so that C_a·D = I makes ŵ the delivered wrench deviation.
//! When the demand w leaves the ranges [lo_j, hi_j], the allocation follows PX4's
//! sequential desaturation (`ControlAllocationSequentialDesaturation`: yaw given up
//! first, thrust shifted to keep roll and pitch) with each step solved exactly instead
//! of by a gain heuristic:
//! 1. f = b + D·w inside the ranges: f itself, unchanged;
//! 2. b is clipped into the ranges (the trim already is; a failure law's null-space
//!    part may not be), so ŵ = 0 is attainable and every step below has a solution;
//! 3. the `first` group (yaw) removed: if the rest is attainable, the group is scaled
//!    back in by the largest s ∈ \[0, 1\] that stays inside (the feasible s of a segment
//!    in a box is an interval);
//! 4. otherwise the `shift` axis (thrust) is moved to the nearest value at which the
//!    `last` group (roll, pitch) is attainable as demanded, when one exists;
//! 5. otherwise the `last` group is scaled by the largest s ∈ \[0, 1\] for which some
//!    thrust is attainable (a two-variable linear program: one thrust interval per rotor,
//!    affine in s, all with a common point iff every lower bound lies below every upper
//!    one, n² pairs), the thrust nearest the demand taken at that s;
//! 6. after 4 or 5 the `first` group is scaled back in as in 3; then every thrust is
//!    clamped into its range (rounding only: the steps keep it inside up to an ulp).
//!
//! Guarantees (tests/allocate.rs checks each, and that a wrong order breaks them):
//! always inside the ranges; equal to the demand when it is attainable; when the demand
//! without the first group is attainable, the shift and last axes delivered as demanded;
//! when the last group is attainable at some value of the shift axis, it is delivered as
//! demanded; else it is delivered scaled by the largest attainable factor. Work: a fixed
//! number of passes over the rotors (O(n²) in step 5), no iteration to convergence.

/// The wrench axes of a demand: F_z, T_x, T_y, T_z (the rows of C_a).
pub const AXES: usize = 4;

/// Which axes give way first: the `first` group is scaled down first, then the `shift`
/// axis moves, the `last` group is scaled only when nothing else helps.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Priority<'a> {
    pub first: &'a [usize],
    pub shift: usize,
    pub last: &'a [usize],
}

impl Priority<'static> {
    /// Total thrust and roll/pitch kept, yaw given up first (what the crates bake).
    pub const FLIGHT: Priority<'static> = Priority {
        first: &[3],
        shift: 0,
        last: &[1, 2],
    };
}

/// The rotor thrusts for the wrench deviation `demand` about `base`, inside
/// \[lo_j, hi_j\], with the priorities of [`Priority::FLIGHT`]. `cd` is D row by row
/// (one row of four per rotor); `lo`, `hi`, `base` have one entry per rotor, lo ≤ hi
/// (hi may be `f64::MAX`: no limit).
///
/// # Panics
/// If `lo`, `hi` or `base` has not one entry per row of `cd`.
pub fn desaturate(
    cd: &[[f64; AXES]],
    lo: &[f64],
    hi: &[f64],
    base: &[f64],
    demand: &[f64; AXES],
) -> Vec<f64> {
    desaturate_in_order(cd, lo, hi, base, demand, Priority::FLIGHT)
}

/// [`desaturate`] with any order of the axes (the tests show a wrong order fails).
///
/// # Panics
/// If `lo`, `hi` or `base` has not one entry per row of `cd`, or an axis is not below 4.
pub fn desaturate_in_order(
    cd: &[[f64; AXES]],
    lo: &[f64],
    hi: &[f64],
    base: &[f64],
    demand: &[f64; AXES],
    order: Priority<'_>,
) -> Vec<f64> {
    let n = cd.len();
    assert!(
        lo.len() == n && hi.len() == n && base.len() == n,
        "desaturate: lo, hi and base need one entry per row of cd ({n})"
    );
    let box_ = Ranges { lo, hi };
    let wanted = thrusts(cd, base, demand, &[0, 1, 2, 3]);
    if box_.inside(&wanted) {
        return wanted;
    }
    let base: Vec<f64> = (0..n).map(|j| clamp(base[j], lo[j], hi[j])).collect();
    let mut kept: Vec<usize> = order.last.to_vec();
    kept.push(order.shift);
    let rest = thrusts(cd, &base, demand, &kept);
    let placed = if box_.inside(&rest) {
        rest
    } else {
        let last = thrusts(cd, &base, demand, order.last);
        let dir = direction(cd, order.shift);
        let (s_lo, s_hi) = box_.span(&last, &dir);
        if s_lo <= s_hi {
            along(&last, &dir, clamp(demand[order.shift], s_lo, s_hi))
        } else {
            let c = thrusts(cd, &vec![0.0; n], demand, order.last);
            let s = box_.largest_scale(&base, &c, &dir);
            let scaled = along(&base, &c, s);
            let (t_lo, t_hi) = box_.span(&scaled, &dir);
            along(&scaled, &dir, clamp(demand[order.shift], t_lo, t_hi))
        }
    };
    let first = thrusts(cd, &vec![0.0; n], demand, order.first);
    let (s_lo, s_hi) = box_.span(&placed, &first);
    let s = if s_lo <= s_hi {
        clamp(s_hi, 0.0, 1.0)
    } else {
        0.0
    };
    let f = along(&placed, &first, s);
    (0..n).map(|j| clamp(f[j], lo[j], hi[j])).collect()
}

/// max(lo, min(hi, x)) without `f64::clamp`'s panic when rounding leaves lo > hi.
fn clamp(x: f64, lo: f64, hi: f64) -> f64 {
    x.max(lo).min(hi)
}

/// b + Σ_{k ∈ axes} D_k·w_k.
fn thrusts(cd: &[[f64; AXES]], base: &[f64], w: &[f64; AXES], axes: &[usize]) -> Vec<f64> {
    cd.iter()
        .zip(base)
        .map(|(row, b)| {
            b + (0..AXES)
                .map(|k| {
                    if axes.contains(&k) {
                        row[k] * w[k]
                    } else {
                        0.0
                    }
                })
                .sum::<f64>()
        })
        .collect()
}

/// Column k of D.
fn direction(cd: &[[f64; AXES]], k: usize) -> Vec<f64> {
    cd.iter().map(|row| row[k]).collect()
}

/// a + s·d.
fn along(a: &[f64], d: &[f64], s: f64) -> Vec<f64> {
    a.iter().zip(d).map(|(a, d)| a + s * d).collect()
}

struct Ranges<'a> {
    lo: &'a [f64],
    hi: &'a [f64],
}

impl Ranges<'_> {
    fn inside(&self, f: &[f64]) -> bool {
        f.iter()
            .zip(self.lo.iter().zip(self.hi))
            .all(|(f, (lo, hi))| lo <= f && f <= hi)
    }

    /// The s with lo ≤ a + s·d ≤ hi, as \[s_lo, s_hi\] (empty: s_lo > s_hi).
    fn span(&self, a: &[f64], d: &[f64]) -> (f64, f64) {
        let (mut s_lo, mut s_hi) = (f64::NEG_INFINITY, f64::INFINITY);
        for j in 0..a.len() {
            let (lo, hi) = (self.lo[j], self.hi[j]);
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

    /// The largest s ∈ \[0, 1\] for which some t puts b + s·c + t·d inside: rotor j
    /// bounds t to \[L_j − s·g_j, U_j − s·g_j\] (g_j = c_j/d_j), and the intervals meet
    /// iff L_j − s·g_j ≤ U_k − s·g_k for every pair; a rotor without d bounds s alone.
    fn largest_scale(&self, b: &[f64], c: &[f64], d: &[f64]) -> f64 {
        let n = b.len();
        let mut s: f64 = 1.0;
        let mut bounds = vec![(0.0, 0.0, 0.0); n];
        for j in 0..n {
            let (lo, hi) = (self.lo[j] - b[j], self.hi[j] - b[j]);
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
}
