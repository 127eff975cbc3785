use {{ lib }}::desaturate;

/// TRIM_ROTOR + D·w with the allocation's directions D = `ALLOC`.
fn alloc_thrusts(w: &[f64; 4]) -> [f64; NR] {
    core::array::from_fn(|j| TRIM_ROTOR[j] + (0..4).map(|k| ALLOC[j][k] * w[k]).sum::<f64>())
}

/// Inside [F_MIN + margin, F_MAX − margin].
fn alloc_inside(f: &[f64; NR], margin: f64) -> bool {
    (0..NR).all(|j| F_MIN[j] + margin <= f[j] && f[j] <= F_MAX[j] - margin)
}

/// The largest |w_k| the trim reaches along axis k alone.
fn alloc_reach(k: usize) -> f64 {
    (0..NR)
        .filter(|&j| ALLOC[j][k] != 0.0)
        .map(|j| (F_MAX[j] - TRIM_ROTOR[j]).min(TRIM_ROTOR[j] - F_MIN[j]) / ALLOC[j][k].abs())
        .fold(f64::INFINITY, f64::min)
}

/// The priority allocation on random demands about the trim, up to 8 times each axis'
/// reach: always inside [F_MIN, F_MAX]; the demand itself when attainable; and yaw given
/// up first: whenever the demand without yaw is attainable, F_z, T_x and T_y are
/// delivered as demanded (C_a times the thrust deviation) and yaw only scaled down.
#[test]
fn allocation_gives_up_yaw_first() {
    let mut rng = Rng(7);
    let (mut attainable, mut yaw_cut) = (0, 0);
    for i in 0..20000 {
        let size = [0.5, 2.0, 8.0][i % 3];
        let w: [f64; 4] = core::array::from_fn(|k| size * rng.unit() * alloc_reach(k));
        let f = desaturate(&TRIM_ROTOR, &w);
        assert!(alloc_inside(&f, 0.0), "{w:?}: {f:?} outside the ranges");
        let wanted = alloc_thrusts(&w);
        if alloc_inside(&wanted, 0.0) {
            assert_eq!(f, wanted, "an attainable demand changed");
            attainable += 1;
            continue;
        }
        if !alloc_inside(&alloc_thrusts(&[w[0], w[1], w[2], 0.0]), 1e-9) {
            continue;
        }
        let got: [f64; 4] =
            core::array::from_fn(|i| (0..NR).map(|j| CA[i][j] * (f[j] - TRIM_ROTOR[j])).sum());
        let scale = 1.0 + w.iter().fold(0.0, |m: f64, v| m.max(v.abs()));
        for k in 0..3 {
            assert!(
                (got[k] - w[k]).abs() <= 1e-9 * scale,
                "{w:?} delivered as {got:?}"
            );
        }
        assert!(got[3] * w[3] >= -1e-9 && got[3].abs() <= w[3].abs() + 1e-9 * scale);
        yaw_cut += 1;
    }
    assert!(
        attainable >= 100 && yaw_cut >= 100,
        "{attainable} attainable, {yaw_cut} yaw cut"
    );
}
