//! Piecewise references for the outputs (z_E, y_E, x_E, ψ): each segment starts
//! at `from` and holds until the next one starts; per output a constant, a ramp
//! (value at the segment start plus slope·(t − from)) or a sine of absolute time
//! (offset + amplitude·sin(omega·t + phase), as the text writes 0.1 sin(t)).

#[derive(Clone, Debug, PartialEq)]
pub enum Signal {
    Const(f64),
    Ramp {
        value: f64,
        slope: f64,
    },
    Sine {
        offset: f64,
        amplitude: f64,
        omega: f64,
        phase: f64,
    },
}

#[derive(Clone, Debug, PartialEq)]
pub struct Segment {
    pub from: f64,
    pub outputs: [Signal; 4],
}

/// Segments sorted by `from`, the first starting at 0.
#[derive(Clone, Debug, PartialEq)]
pub struct Reference {
    pub segments: Vec<Segment>,
}

impl Signal {
    fn at(&self, t: f64, from: f64) -> f64 {
        match self {
            Signal::Const(c) => *c,
            Signal::Ramp { value, slope } => value + slope * (t - from),
            Signal::Sine {
                offset,
                amplitude,
                omega,
                phase,
            } => offset + amplitude * (omega * t + phase).sin(),
        }
    }
}

impl Reference {
    /// r(t); before the first segment (never, once validated) the first one applies.
    pub fn at(&self, t: f64) -> [f64; 4] {
        let seg = self
            .segments
            .iter()
            .rev()
            .find(|s| s.from <= t)
            .unwrap_or(&self.segments[0]);
        let mut r = [0.0; 4];
        for (ri, s) in r.iter_mut().zip(&seg.outputs) {
            *ri = s.at(t, seg.from);
        }
        r
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn segments_switch_and_ramps_start_at_their_segment() {
        let c = Signal::Const;
        let r = Reference {
            segments: vec![
                Segment {
                    from: 0.0,
                    outputs: [c(2.0), c(0.0), c(0.0), c(0.0)],
                },
                Segment {
                    from: 10.0,
                    outputs: [
                        c(2.0),
                        c(0.0),
                        Signal::Ramp {
                            value: 0.0,
                            slope: 4.0,
                        },
                        Signal::Sine {
                            offset: 0.0,
                            amplitude: 0.1,
                            omega: 1.0,
                            phase: 0.0,
                        },
                    ],
                },
            ],
        };
        assert_eq!(r.at(9.999), [2.0, 0.0, 0.0, 0.0]);
        let v = r.at(12.0);
        assert!(
            (v[2] - 8.0).abs() < 1e-12 && (v[3] - 0.1 * 12f64.sin()).abs() < 1e-12,
            "{v:?}"
        );
    }
}
