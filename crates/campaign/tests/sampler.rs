//! The sampler against the exact analysis: deterministic draws, compensable runs
//! compensable at every failed set on the way (the analysis and the simulator's
//! gate agree), control runs not, every value within its stated range, and the
//! scenario file of a draw reading back as the same scenario.

use proptest::prelude::*;
use rotorproof_campaign::{Draw, Patterns, Ranges, Sampler, run_seed};
use rotorproof_failures::{Pattern, analyze, default_max_failures};
use rotorproof_field::OrderedField;
use rotorproof_sim::{FailureKind, Scenario, Signal, SplitMix64, first_noncompensable};
use std::sync::OnceLock;

const HORIZON: f64 = 20.0;

fn airframe(file: &str) -> rotorproof_airframe::Airframe {
    let path = format!("{}/../../models/{file}", env!("CARGO_MANIFEST_DIR"));
    rotorproof_airframe::parse_model(&std::fs::read_to_string(path).unwrap()).unwrap()
}

struct Setup {
    airframe: rotorproof_airframe::Airframe,
    analysis: rotorproof_failures::FailureAnalysis,
    sampler: Sampler,
}

/// The hexarotor of Fig. 3.2 (compensable and non-compensable patterns of 1 and 2 rotors).
fn hexa() -> &'static Setup {
    static S: OnceLock<Setup> = OnceLock::new();
    S.get_or_init(|| {
        let a = airframe("hexa-nnppnp.json");
        let an = analyze(&a, default_max_failures(&a)).unwrap();
        let sampler = Sampler::new(
            &a,
            Patterns::of(&an),
            Ranges::DEFAULT,
            HORIZON,
            "hexa-nnppnp-distributed",
            Some("hexa-nnppnp.json".into()),
        );
        Setup {
            airframe: a,
            analysis: an,
            sampler,
        }
    })
}

fn compensable(s: &Setup, failed: &[usize]) -> bool {
    s.analysis
        .get(Pattern::from_failed(failed))
        .is_some_and(|v| v.compensable)
}

fn within(x: f64, [lo, hi]: [f64; 2]) -> bool {
    lo <= x && x <= hi
}

/// Every value of a draw within its stated range.
fn check_ranges(s: &Setup, d: &Draw) {
    let r = Ranges::DEFAULT;
    let sc = &d.scenario;
    let h = s.sampler.hover_thrust();
    for f in &sc.failures {
        assert!(within(f.time / HORIZON, r.failure_time), "{f:?}");
        match &f.kind {
            FailureKind::LossOfEffectiveness { k } => assert!(within(*k, r.effectiveness)),
            FailureKind::LockInPlace { value: Some(v) } => {
                let (lo, hi) = s.sampler.lock_range(f.rotor);
                assert!(lo <= *v && *v <= hi && lo >= 0.0, "{v} in [{lo}, {hi}]");
            }
            FailureKind::LockInPlace { value: None } => {}
            FailureKind::LossOfControl { u0, terms } if terms.is_empty() => assert_eq!(*u0, 0.0),
            FailureKind::LossOfControl { u0, terms } => {
                let [t] = &terms[..] else { panic!("{terms:?}") };
                let tol = 1e-4 / h;
                let widen = |[lo, hi]: [f64; 2]| [lo - tol, hi + tol];
                assert!(within(u0 / h, widen(r.loc_offset)), "{u0}");
                assert!(within(t.amplitude / h, widen(r.loc_amplitude)), "{t:?}");
                assert!(within(t.omega, r.loc_omega), "{t:?}");
            }
        }
    }
    let times: Vec<f64> = sc.failures.iter().map(|f| f.time).collect();
    assert!(times.is_sorted(), "{times:?}");
    let o = &sc.overrides;
    for q in [&o.mass_scale, &o.inertia_scale, &o.cm_scale] {
        assert!(within(q.to_f64(), r.scale), "{q}");
    }
    let [first, manoeuvre] = &sc.reference.segments[..] else {
        panic!("two segments")
    };
    assert!(first.from == 0.0 && first.outputs.iter().all(|s| *s == Signal::Const(0.0)));
    assert!(within(manoeuvre.from / HORIZON, r.manoeuvre_time) || manoeuvre.from == 0.001);
    for (sig, a) in manoeuvre.outputs.iter().zip(r.amplitude) {
        match sig {
            Signal::Const(c) => assert!(c.abs() <= a),
            Signal::Sine {
                offset,
                amplitude,
                omega,
                phase,
            } => {
                assert!(*offset == 0.0 && (0.0..=a).contains(amplitude));
                assert!(within(*omega, r.reference_omega));
                // The sine starts at 0 with the manoeuvre.
                assert!((omega * manoeuvre.from + phase).abs() < 1e-12);
            }
            Signal::Ramp { .. } => panic!("no ramps are sampled"),
        }
    }
    let n = sc.sensor_noise.as_ref().expect("every run has noise");
    assert!((0.0..=1.0).contains(&d.noise_scale));
    let sig = [n.position, n.velocity, n.attitude, n.rate];
    for (s, m) in sig.iter().zip(r.noise) {
        assert!(*s >= 0.0 && *s <= m, "{s} > {m}");
    }
    let acc = &sc.acceptance;
    assert_eq!(
        (acc.window, acc.final_error, acc.bound),
        (r.window.min(HORIZON), Some(r.final_error), r.bound)
    );
    assert!(
        sc.failures
            .iter()
            .all(|f| f.rotor < s.airframe.rotor_count())
    );
}

fn check_patterns(s: &Setup, d: &Draw) {
    let failed: Vec<usize> = d.scenario.failures.iter().map(|f| f.rotor + 1).collect();
    assert_eq!(failed, d.failed, "the failures follow the failure order");
    let mut distinct = failed.clone();
    distinct.sort_unstable();
    distinct.dedup();
    assert_eq!(distinct.len(), failed.len(), "each rotor fails once");
    assert!(failed.len() <= s.analysis.max_failures);
    assert_eq!(d.control, s.sampler.is_control(d.index));
    assert_eq!(d.control, d.index % 10 == 9, "hexa NNPPNP has controls");
    if d.control {
        assert!(!failed.is_empty() && !compensable(s, &failed), "{failed:?}");
    } else {
        for k in 0..=failed.len() {
            assert!(compensable(s, &failed[..k]), "{:?}", &failed[..k]);
        }
        // The simulator's gate decides the same.
        assert_eq!(
            first_noncompensable(&s.airframe, &d.scenario.failures).unwrap(),
            None
        );
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    #[test]
    fn draws_are_deterministic_compensable_within_range_and_round_trip(
        campaign in any::<u64>(),
        index in 0usize..1000,
    ) {
        let s = hexa();
        let seed = run_seed(campaign, index);
        let d = s.sampler.draw(index, seed);
        prop_assert_eq!(&d, &s.sampler.draw(index, seed));
        let other = s.sampler.draw(index, seed ^ 1);
        prop_assert_ne!(&d.scenario, &other.scenario);
        check_patterns(s, &d);
        check_ranges(s, &d);
        let text = d.scenario.to_json();
        prop_assert_eq!(Scenario::parse(&text).unwrap(), d.scenario.clone());
    }
}

#[test]
fn run_seeds_are_the_splitmix_stream_of_the_campaign_seed() {
    for campaign in [0, 1, u64::MAX] {
        let mut r = SplitMix64::new(campaign);
        let seeds: Vec<u64> = (0..1000).map(|i| run_seed(campaign, i)).collect();
        assert!(seeds.iter().all(|s| *s == r.next_u64()));
        let mut unique = seeds.clone();
        unique.sort_unstable();
        unique.dedup();
        assert_eq!(unique.len(), seeds.len());
    }
}

/// Over a few hundred draws every kind of run appears: empty and multiple failures,
/// every failure type and variant, steps and sines, controls of both sizes.
#[test]
fn the_draws_cover_every_kind() {
    let s = hexa();
    let mut seen = std::collections::BTreeSet::new();
    for i in 0..400 {
        let d = s.sampler.draw(i, run_seed(7, i));
        seen.insert(format!(
            "{} failed {}",
            if d.control { "control" } else { "run" },
            d.failed.len()
        ));
        for f in &d.scenario.failures {
            seen.insert(match &f.kind {
                FailureKind::LossOfEffectiveness { .. } => "loe".into(),
                FailureKind::LockInPlace { value } => format!("lock {}", value.is_some()),
                FailureKind::LossOfControl { terms, .. } => format!("loc {}", terms.len()),
            });
        }
        for sig in &d.scenario.reference.segments[1].outputs {
            seen.insert(
                format!("{sig:?}")
                    .split([' ', '('])
                    .next()
                    .unwrap()
                    .to_string(),
            );
        }
    }
    for kind in [
        "run failed 0",
        "run failed 1",
        "run failed 2",
        "control failed 1",
        "control failed 2",
        "loe",
        "lock true",
        "lock false",
        "loc 0",
        "loc 1",
        "Const",
        "Sine",
    ] {
        assert!(seen.contains(kind), "{kind} never drawn: {seen:?}");
    }
}

/// Without a non-compensable pattern in the analysis there are no control runs.
#[test]
fn no_controls_without_a_noncompensable_pattern() {
    let a = airframe("octo-npnpnpnp.json");
    let an = analyze(&a, 1).unwrap();
    let p = Patterns::of(&an);
    assert!(p.hovers && !p.has_controls() && p.compensable().count() == 8);
    let sampler = Sampler::new(&a, p, Ranges::DEFAULT, HORIZON, "c", None);
    assert!((0..50).all(|i| !sampler.draw(i, run_seed(3, i)).control));
}
