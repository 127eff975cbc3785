// What every generated crate's tests share: random numbers, the output map, the
// reference model and piecewise-constant references.

/// xorshift64*: reproducible randomness without dependencies.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }

    /// Uniform in [-1, 1).
    fn unit(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 52) as f64 - 1.0
    }

    /// Mostly ordinary values, sometimes huge, NaN or infinite.
    fn wild(&mut self) -> f64 {
        match self.next() % 16 {
            0 => f64::NAN,
            1 => f64::INFINITY,
            2 => f64::NEG_INFINITY,
            3 => 1e300 * self.unit(),
            4 => f64::MIN_POSITIVE * self.unit(),
            _ => 10.0 * self.unit(),
        }
    }
}

fn output(x: &[f64; N]) -> [f64; M] {
    let mut y = [0.0; M];
    for i in 0..M {
        y[i] = (0..N).map(|j| PLANT_C[i][j] * x[j]).sum();
    }
    y
}

/// W_m[r] from the baked realisation, written independently of the controller.
struct Reference([[f64; K]; M]);

impl Reference {
    /// W_m[diag(a^k_i) r]: the scaled reference, whose model output tends to r.
    fn step(&mut self, r: &[f64; M]) -> [f64; M] {
        let r: [f64; M] = core::array::from_fn(|c| r[c] * R_SCALE[c]);
        let mut y = [0.0; M];
        for c in 0..M {
            let z = self.0[c];
            y[c] = (0..K).map(|j| REF_CD[c][j] * z[j]).sum::<f64>() + REF_DD[c] * r[c];
            for i in 0..K {
                self.0[c][i] =
                    (0..K).map(|j| REF_AD[c][i][j] * z[j]).sum::<f64>() + REF_BD[c][i] * r[c];
            }
        }
        y
    }
}

/// A piecewise-constant random reference, held for `hold` samples.
fn references(rng: &mut Rng, steps: usize, hold: usize) -> Vec<[f64; M]> {
    let mut r = [0.0; M];
    (0..steps)
        .map(|k| {
            if k % hold == 0 {
                r = core::array::from_fn(|_| rng.unit());
            }
            r
        })
        .collect()
}
