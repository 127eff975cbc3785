//! Filter banks: one chain of first-order lags per channel, discretised by
//! zero-order hold (the reference model W_m, ē's filter and h of Ch. 7).

use crate::design::MracDesign;
use crate::discrete::{lag_chain, zoh};
use nalgebra::DMatrix;
use rotorproof_field::{OrderedField, Q};

/// A bank of SISO filters 1/(s + a)^{k_i}, each padded to order K (padding
/// states have zero rows and columns, so they stay at zero).
pub(crate) struct Bank {
    pub(crate) ad: Vec<DMatrix<f64>>,
    pub(crate) bd: Vec<Vec<f64>>,
    pub(crate) cd: Vec<Vec<f64>>,
    pub(crate) dd: Vec<Q>,
}

pub(crate) fn bank(shift: &Q, orders: &[usize], kmax: usize, t: f64) -> Bank {
    let mut b = Bank {
        ad: Vec::new(),
        bd: Vec::new(),
        cd: Vec::new(),
        dd: Vec::new(),
    };
    for &k in orders {
        let r = lag_chain(shift, k);
        let (ad, bd) = zoh(&r.a, &r.b, t);
        let mut pad = DMatrix::zeros(kmax, kmax);
        pad.view_mut((0, 0), (k, k)).copy_from(&ad);
        b.ad.push(pad);
        b.bd.push(
            (0..kmax)
                .map(|i| if i < k { bd[(i, 0)] } else { 0.0 })
                .collect(),
        );
        // C of the chain is exact (0 or 1): rounding is the identity.
        b.cd.push(
            (0..kmax)
                .map(|i| if i < k { r.c[(0, i)].to_f64() } else { 0.0 })
                .collect(),
        );
        b.dd.push(r.d);
    }
    b
}

/// ē's bank: diag(c_i)·ξ_m·h = diag(c_i/(s + a)^(K − k_i)), the output rows scaled by the
/// design's exact c_i.
pub(crate) fn ebar_bank(d: &MracDesign, t: f64) -> Bank {
    let k = d.kmax();
    let orders: Vec<usize> = d.row_degrees.iter().map(|ki| k - ki).collect();
    let mut b = bank(&d.shift, &orders, k, t);
    for (i, c) in d.ebar_scale.iter().enumerate() {
        let f = c.to_f64();
        b.cd[i].iter_mut().for_each(|v| *v *= f);
        b.dd[i] = b.dd[i].clone() * c.clone();
    }
    b
}
