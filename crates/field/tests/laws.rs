//! Field laws for Q and Q(√2,√3), exact signs, and the 15° trigonometry table.

use proptest::prelude::*;
use rotorproof_field::testing::{small_q, small_q23};
use rotorproof_field::trig::{cos_15, sin_15};
use rotorproof_field::{Field, OrderedField, Q, Q23, Sign};

fn check_field_laws<F: Field>(a: F, b: F, c: F) {
    assert_eq!(a.clone() + b.clone(), b.clone() + a.clone());
    assert_eq!(a.clone() * b.clone(), b.clone() * a.clone());
    assert_eq!(
        (a.clone() + b.clone()) + c.clone(),
        a.clone() + (b.clone() + c.clone())
    );
    assert_eq!(
        (a.clone() * b.clone()) * c.clone(),
        a.clone() * (b.clone() * c.clone())
    );
    assert_eq!(
        a.clone() * (b.clone() + c.clone()),
        a.clone() * b.clone() + a.clone() * c.clone()
    );
    assert_eq!(a.clone() + F::zero(), a);
    assert_eq!(a.clone() * F::one(), a);
    assert!((a.clone() - a.clone()).is_zero());
    match a.inv() {
        Some(ai) => {
            assert!((a.clone() * ai.clone()).is_one());
            // Division has its own algorithm in Q(√2,√3) (integer norms): it
            // must agree with multiplying by the inverse.
            assert_eq!(b.clone() / a.clone(), b.clone() * ai);
            assert_eq!((b.clone() * a.clone()) / a.clone(), b);
        }
        None => assert!(a.is_zero()),
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(128))]

    #[test]
    fn q_is_a_field(a in small_q(), b in small_q(), c in small_q()) {
        check_field_laws(a, b, c);
    }

    #[test]
    fn q23_is_a_field(a in small_q23(), b in small_q23(), c in small_q23()) {
        check_field_laws(a, b, c);
    }

    /// The exact sign agrees with f64 whenever the value is far from zero.
    #[test]
    fn q23_sign_matches_float_away_from_zero(a in small_q23()) {
        let x = a.to_f64();
        prop_assume!(x.abs() > 1e-9);
        let expect = if x > 0.0 { Sign::Positive } else { Sign::Negative };
        prop_assert_eq!(a.sign(), expect);
    }

    /// Sign is multiplicative and order is compatible with addition.
    #[test]
    fn q23_order_is_a_field_order(a in small_q23(), b in small_q23(), c in small_q23()) {
        prop_assert_eq!((a.clone() * b.clone()).sign(), a.sign().times(b.sign()));
        prop_assert_eq!(a < b, a.clone() + c.clone() < b.clone() + c);
        prop_assert_eq!((a.clone() * a.clone()).sign() == Sign::Positive, !a.is_zero());
    }
}

#[test]
fn sqrt2_plus_sqrt3_squared_is_five_plus_two_sqrt6() {
    let s = Q23::sqrt2() + Q23::sqrt3();
    let rhs = Q23::from(5) + Q23::sqrt6() * Q23::from(2);
    let d = s.clone() * s - rhs;
    assert!(d.is_zero());
    assert_eq!(d.sign(), Sign::Zero);
    assert_eq!(d.to_f64(), 0.0);
}

/// (√2+√3)^(2n) = N − (√3−√2)^(2n) for an integer N: the difference from the
/// nearest integer is below 1e-20 and negative, which f64 cannot see.
#[test]
fn tiny_differences_of_algebraic_numbers_have_exact_signs() {
    let big = Q23::sqrt2() + Q23::sqrt3();
    let small = Q23::sqrt3() - Q23::sqrt2();
    for n in [24u32, 32, 40] {
        let p = big.pow(2 * n);
        let tiny = small.pow(2 * n);
        let n_int = p.clone() + tiny.clone();
        let n_int = n_int.to_q().expect("conjugate sum is rational");
        assert!(n_int.is_integer());
        let diff = p.clone() - Q23::from(n_int.clone());
        assert!(tiny.to_f64() < 1e-20, "n = {n}");
        assert_eq!(diff.sign(), Sign::Negative);
        assert!(p < Q23::from(n_int.clone()));
        // f64 rounds the difference to 0 (or a random sign): the exact sign is not visible to it.
        let float_diff = p.to_f64() - n_int.to_f64();
        assert!(float_diff.abs() > tiny.to_f64() * 1e6 || float_diff == 0.0);
        // to_f64 keeps the digits of tiny values via the norm.
        let rel = (diff.to_f64() + tiny.to_f64()).abs() / tiny.to_f64();
        assert!(rel < 1e-6, "relative error {rel}");
    }
}

#[test]
fn inverse_of_a_mixed_element() {
    let x = Q23::new(Q::from(1), Q::from(1), Q::from(1), Q::from(1));
    let y = x.inv().unwrap();
    assert!((x * y).is_one());
    assert!(Q23::zero().inv().is_none());
}

#[test]
fn trig_table_satisfies_identities() {
    for k in -30..30 {
        let (s, c) = (sin_15(k), cos_15(k));
        assert!(
            (s.clone() * s.clone() + c.clone() * c.clone()).is_one(),
            "k = {k}"
        );
        let angle = (k as f64 * 15.0).to_radians();
        assert!((s.to_f64() - angle.sin()).abs() < 1e-12, "sin k = {k}");
        assert!((c.to_f64() - angle.cos()).abs() < 1e-12, "cos k = {k}");
        // addition theorem with 15°
        let next = cos_15(k + 1);
        let expect = c.clone() * cos_15(1) - s.clone() * sin_15(1);
        assert_eq!(next, expect, "k = {k}");
    }
}

#[test]
fn rationals_parse_exactly() {
    assert_eq!(Q::parse("0.1").unwrap(), Q::new(1, 10));
    assert_eq!(Q::parse("-1.25e-2").unwrap(), Q::new(-1, 80));
    assert_eq!(Q::parse("9/40").unwrap(), Q::new(9, 40));
    assert_eq!(Q::parse("3").unwrap(), Q::from(3));
    for (s, d) in [
        ("9.8", "9.8"),
        ("-0.0025", "-0.0025"),
        ("1/3", "1/3"),
        ("7", "7"),
        ("1/8", "0.125"),
    ] {
        assert_eq!(Q::parse(s).unwrap().to_decimal_string(), d);
    }
    for bad in ["", "abc", "1/0", "1.2.3", "--1", "1e99999"] {
        assert!(Q::parse(bad).is_err(), "{bad}");
    }
}

#[test]
fn display_is_readable() {
    let x = Q23::new(Q::new(1, 2), Q::from(0), Q::new(-3, 4), Q::from(1));
    assert_eq!(x.to_string(), "1/2 - 3√3/4 + √6");
    assert_eq!(Q23::parse("sqrt2/2").unwrap().to_string(), "√2/2");
    assert_eq!(Q23::zero().to_string(), "0");
    assert_eq!((-Q23::sqrt2()).to_string(), "-√2");
}

#[test]
fn expressions_parse_exactly() {
    let e = |s: &str| Q23::parse(s).unwrap();
    assert_eq!(
        e("(8 + sqrt3)/44"),
        (Q23::from(8) + Q23::sqrt3()) / Q23::from(44)
    );
    assert_eq!(
        e("-3*√3/26 - 1/13"),
        -(Q23::sqrt3() * Q23::from(3)) / Q23::from(26) - Q23::from(Q::new(1, 13))
    );
    assert_eq!(e("sqrt2*sqrt3"), Q23::sqrt6());
    assert_eq!(
        e("0.2 * (sqrt6 + sqrt2) / 4"),
        rotorproof_field::trig::cos_15(1) * Q23::from(Q::new(1, 5))
    );
    assert_eq!(e("--1"), Q23::one());
    for bad in ["", "1/0", "sqrt5", "(1", "1 2", "2*"] {
        assert!(Q23::parse(bad).is_err(), "{bad}");
    }
}

#[test]
fn input_numbers_are_bounded_before_arithmetic() {
    let lim = rotorproof_field::NumberLimits::INPUT;
    let ok = |s: &str| Q::parse_within(s, &lim).unwrap_or_else(|e| panic!("{s}: {e}"));
    let err = |s: &str| Q::parse_within(s, &lim).expect_err(s).to_string();
    let forty = "1234567890".repeat(4);
    assert_eq!(ok(&forty), Q::parse(&forty).unwrap());
    assert_eq!(ok("1e30") * ok("1e-30"), Q::from(1));
    assert_eq!(
        ok(&format!("0.{forty}")),
        Q::parse(&forty).unwrap() / Q::parse("1e40").unwrap()
    );
    assert!(err(&format!("{forty}1")).contains("more than 40 significant digits"));
    assert!(err(&format!("1/{forty}1")).contains("denominator: more than 40"));
    assert!(err("1e31").contains("exponent beyond ±30"));
    assert!(err(&format!("0.{}1", "0".repeat(20_000))).contains("longer than 60"));
    assert!(err("1/2/3").contains("more than one '/'"));
    // The default bound is generous but finite.
    assert!(Q::parse(&format!("0.{}1", "0".repeat(20_000))).is_err());
    assert!(Q::parse("1e4097").is_err());
}

#[test]
fn errors_quote_at_most_80_characters() {
    let huge = "9".repeat(10_000_000);
    let e = Q::parse(&huge).unwrap_err().to_string();
    assert!(e.len() < 200, "{e}");
    assert!(e.contains("… (10000000 bytes)'"), "{e}");
    assert_eq!(rotorproof_field::quote("a\nb"), "'a\\nb'");
    assert_eq!(rotorproof_field::shorten(&"x".repeat(80)), "x".repeat(80));
    let cut = rotorproof_field::shorten(&"x".repeat(81));
    assert_eq!(cut, format!("{}… (81 bytes)", "x".repeat(80 - 12)));
}

/// Every form `Display` prints reads back to the same value (so a value
/// `verify` prints can be pasted into a model file), and the text is bounded.
#[test]
fn printed_q23_values_parse_back() {
    let q = |n: i64, d: i64| Q::new(n, d);
    let values = [
        Q23::new(q(0, 1), q(0, 1), q(5, 6), q(0, 1)),
        Q23::new(q(3, 16), q(1, 32), q(0, 1), q(0, 1)),
        Q23::new(q(-5, 8), q(-15, 16), q(0, 1), q(0, 1)),
        Q23::new(q(75, 1), q(25, 2), q(0, 1), q(0, 1)),
        Q23::new(q(1, 2), q(0, 1), q(-3, 4), q(1, 1)),
        Q23::new(q(0, 1), q(0, 1), q(0, 1), q(-1, 12)),
        Q23::new(q(-7, 3), q(2, 1), q(-1, 1), q(9, 5)),
        Q23::from(q(-5, 4)),
        Q23::zero(),
    ];
    for v in values {
        let printed = v.to_string();
        assert_eq!(Q23::parse(&printed), Ok(v.clone()), "{printed}");
        let lim = rotorproof_field::NumberLimits::INPUT;
        assert_eq!(Q23::parse_within(&printed, &lim), Ok(v), "{printed}");
    }
    assert_eq!(Q23::parse("5√3/6").unwrap().to_string(), "5√3/6");
    let lim = rotorproof_field::NumberLimits::INPUT;
    let err = |s: &str| Q23::parse_within(s, &lim).expect_err(s).to_string();
    assert!(err(&"1".repeat(241)).contains("longer than 240 characters"));
    assert!(err(&format!("{}√2", "9".repeat(41))).contains("more than 40 significant digits"));
    assert!(
        err(&format!("{}1{}", "(".repeat(17), ")".repeat(17))).contains("nested deeper than 16")
    );
    assert!(err("5 √3").contains("unexpected text"));
    assert!(err("√5").contains("not an exact number"));
    // 10,000 minus signs are read without recursion.
    assert_eq!(
        Q23::parse(&format!("{}1", "-".repeat(10_000))),
        Ok(Q23::one())
    );
}
