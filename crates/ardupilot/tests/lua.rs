//! The FRAME_CLASS 15 scripts: ArduPilot's own examples read exactly, our scripts read back
//! exactly, and hostile scripts are one-line errors naming the line (never a panic).

use rotorproof_ardupilot::lua::{ExportRotor, MAX_SCRIPT_BYTES, read_script, sqrt_q, write_script};
use rotorproof_field::trig::{cos_15, sin_15};
use rotorproof_field::{Field, Q, Q23};

fn root(rel: &str) -> String {
    std::fs::read_to_string(format!("{}/../../{rel}", env!("CARGO_MANIFEST_DIR"))).unwrap()
}

#[test]
fn the_fault_tolerant_hex_reads_exactly() {
    let s = read_script(&root(
        "models/real/ardupilot/MotorMatrix_fault_tolerant_hex.lua",
    ))
    .unwrap();
    // add_motor(num, angle, yaw, order) with angle clockwise from the nose.
    let want = [
        (90, -1, 2),
        (-90, 1, 5),
        (-30, 1, 6),
        (150, 1, 3),
        (30, -1, 1),
        (-150, -1, 4),
    ];
    assert_eq!(s.motors.len(), 6);
    for (m, (a, yaw, order)) in s.motors.iter().zip(want) {
        let k = a / 15;
        assert_eq!(m.roll, -sin_15(k), "motor {}", m.number);
        assert_eq!(m.pitch, cos_15(k), "motor {}", m.number);
        assert_eq!(m.yaw, Q23::from(Q::from(yaw)));
        assert_eq!(m.testing_order, order);
        assert!(m.exact);
    }
    assert_eq!(s.init, Some(6));
    assert_eq!(s.frame_string.as_deref(), Some("fault tolerant hex"));
    assert_eq!((s.ignored, s.inexact, s.rotation_deg.clone()), (0, 0, None));
}

#[test]
fn the_setup_example_reads_its_raw_factors() {
    let s = read_script(&root("tests/data/ardupilot/MotorMatrix_setup.lua")).unwrap();
    let got: Vec<(String, String, String, usize)> = s
        .motors
        .iter()
        .map(|m| {
            (
                m.roll.to_string(),
                m.pitch.to_string(),
                m.yaw.to_string(),
                m.testing_order,
            )
        })
        .collect();
    let t = |a: &str, b: &str, c: &str, d| (a.to_string(), b.to_string(), c.to_string(), d);
    assert_eq!(
        got,
        [
            t("-1", "0", "1", 2),
            t("1", "0", "1", 4),
            t("0", "1", "-1", 1),
            t("0", "-1", "-1", 3)
        ]
    );
}

fn rotor(x: Q23, y: Q23, ccw: bool, order: usize) -> ExportRotor {
    ExportRotor {
        x,
        y,
        z: Q23::zero(),
        ccw,
        yaw: Q::from(1),
        testing_order: order,
    }
}

#[test]
fn our_scripts_read_back_exactly() {
    let h = Q23::from(Q::new(1, 2));
    let frames: Vec<Vec<ExportRotor>> = vec![
        // A hexagon of radius 1/2 (irrational coordinates: exact comments).
        (0..6)
            .map(|j| {
                rotor(
                    h.clone() * cos_15(4 * j),
                    h.clone() * sin_15(4 * j),
                    j % 2 == 0,
                    6 - j as usize,
                )
            })
            .collect(),
        // Arms at 15°, 105°, 195°, 285°: factors such as -√2/4 + √6/4, whose exact comments
        // hold spaces.
        (0..4)
            .map(|j| {
                rotor(
                    h.clone() * cos_15(1 + 6 * j),
                    h.clone() * sin_15(1 + 6 * j),
                    j % 2 == 0,
                    j as usize + 1,
                )
            })
            .collect(),
        // A square X of half-diagonal 0.3·√2: the radius is irrational, the factors ±1/2·√2.
        [(1, 1), (-1, 1), (-1, -1), (1, -1)]
            .iter()
            .enumerate()
            .map(|(j, &(a, b))| {
                rotor(
                    Q23::from(Q::new(3 * a, 10)),
                    Q23::from(Q::new(3 * b, 10)),
                    j % 2 == 0,
                    j + 1,
                )
            })
            .collect(),
        // Coaxial pairs with heights and drag ratios 1 : 1/3 (yaw factors ±1, ±1/3).
        [(1, 1), (1, 1), (-1, -1), (-1, -1)]
            .iter()
            .enumerate()
            .map(|(j, &(a, b))| ExportRotor {
                z: Q23::from(Q::new(if j % 2 == 0 { 1 } else { -1 }, 20)),
                yaw: if j < 2 { Q::from(1) } else { Q::new(1, 3) },
                ..rotor(
                    Q23::from(Q::from(a)),
                    Q23::from(Q::from(b)),
                    j % 2 == 0,
                    j + 1,
                )
            })
            .collect(),
        // Radii with no root in Q(√2,√3): the scale is the largest |x| or |y|.
        vec![
            rotor(Q23::from(Q::new(1, 3)), Q23::from(Q::new(1, 7)), true, 1),
            rotor(Q23::from(Q::new(-2, 5)), Q23::zero(), false, 2),
            rotor(Q23::zero(), Q23::from(Q::new(-1, 3)), true, 3),
            rotor(Q23::from(Q::new(1, 9)), Q23::from(Q::new(2, 7)), false, 4),
        ],
    ];
    let turns = [None, Some(Q::parse("22.5").unwrap()), Some(Q::from(-30))];
    for (rotors, turn) in frames
        .iter()
        .flat_map(|f| turns.iter().map(move |t| (f, t)))
    {
        let text = write_script(
            "test \"frame\"\nname -- exact: roll=2\n-- rotorproof-scale: 9 ]]",
            rotors,
            turn.as_ref(),
        );
        let s = read_script(&text).unwrap_or_else(|e| panic!("{e}\n{text}"));
        assert_eq!(&s.rotation_deg, turn);
        if rotors[0].x == h.clone() * cos_15(1) && turn.is_none() {
            assert!(text.contains(" + √6/4"), "{text}");
        }
        let scale = s.scale.clone().unwrap();
        assert_eq!(s.motors.len(), rotors.len());
        for (m, r) in s.motors.iter().zip(rotors) {
            assert_eq!(scale.clone() * m.pitch.clone(), r.x, "{text}");
            assert_eq!(scale.clone() * m.roll.clone(), r.y, "{text}");
            assert_eq!(m.yaw.is_positive_q(), r.ccw);
            assert_eq!(m.yaw.abs_q(), Q23::from(r.yaw.clone()));
            assert_eq!(m.z, r.z);
            assert_eq!(m.testing_order, r.testing_order);
            assert!(m.exact, "{text}");
        }
        assert_eq!(
            s.frame_string.as_deref(),
            Some("test \"frame\" name -- exact: roll=2 -- rotorproof-scale: 9 ]]")
        );
        assert_eq!(s.ignored, 0);
    }
}

trait Positive {
    fn is_positive_q(&self) -> bool;
    fn abs_q(&self) -> Q23;
}

impl Positive for Q23 {
    fn is_positive_q(&self) -> bool {
        use rotorproof_field::OrderedField;
        self.is_positive()
    }
    fn abs_q(&self) -> Q23 {
        use rotorproof_field::OrderedField;
        self.abs()
    }
}

#[test]
fn without_exact_comments_literals_are_the_decimals_they_spell() {
    let s = read_script(
        "MotorsMatrix:add_motor_raw(0, 0.7071067811865476, 0.7071067811865476, 1, 1)\n\
         MotorsMatrix:add_motor_raw(1, -0.7071067811865476, 0.7071067811865476, -1, 2)\n",
    )
    .unwrap();
    assert_eq!(s.inexact, 4);
    assert!(!s.motors[0].exact);
    assert_eq!(
        s.motors[0].roll,
        Q23::from(Q::parse("0.7071067811865476").unwrap())
    );
    assert_ne!(s.motors[0].roll, Q23::sqrt2() * Q23::from(Q::new(1, 2)));
}

#[test]
fn exact_expressions_and_other_statements() {
    let s = read_script(
        "local k = 2 -- a constant\n\
         gcs:send_text(6, \"hello\")\n\
         MotorsMatrix:add_motor_raw(0, -math.sin(math.rad(45)), math.sqrt(2)/2, 1, 1);\n\
         MotorsMatrix:add_motor_raw(1, (1 - 3) / k, -0.5 * 2, -1, 2, 1)\n\
         --[[ a long\n comment ]] MotorsMatrix:init(2)\n",
    )
    .unwrap();
    assert_eq!(s.motors[0].roll, -(Q23::sqrt2() * Q23::from(Q::new(1, 2))));
    assert_eq!(s.motors[0].pitch, Q23::sqrt2() * Q23::from(Q::new(1, 2)));
    assert_eq!(s.motors[1].roll, -Q23::one());
    assert_eq!(s.ignored, 1);
    assert_eq!(s.init, Some(2));
    assert_eq!(
        sqrt_q(&Q::new(27, 4)),
        Some(Q23::sqrt3() * Q23::from(Q::new(3, 2)))
    );
    assert_eq!(sqrt_q(&Q::from(5)), None);
}

#[test]
fn statements_share_lines_and_values_span_lines() {
    let s = read_script(
        "local a = 1 local b = -1 x = a.b y = {1,\n 2} MotorsMatrix:add_motor_raw(0, a, 0, a, 1)\n\
         MotorsMatrix:add_motor_raw(1,\n b,\n 0,\n b, 2) z = 1 + \n 2\n",
    )
    .unwrap();
    assert_eq!(s.motors.len(), 2);
    assert_eq!(s.motors[1].roll, -Q23::one());
    assert_eq!(s.ignored, 3);
}

#[test]
fn octa_angles_in_add_motor_are_rotated() {
    let text = root("models/real/ardupilot/MotorMatrix_fault_tolerant_hex.lua");
    let text = text
        .replace("MOT_1,  90,", "MOT_1, 22.5,")
        .replace("MOT_2, -90,", "MOT_2, 112.5,")
        .replace("MOT_3, -30,", "MOT_3, -22.5,")
        .replace("MOT_4, 150,", "MOT_4, 157.5,")
        .replace("MOT_5,  30,", "MOT_5, 67.5,")
        .replace("MOT_6,-150,", "MOT_6, -157.5,");
    let s = read_script(&text).unwrap();
    assert_eq!(s.rotation_deg, Some(Q::parse("22.5").unwrap()));
    assert_eq!(s.motors[0].pitch, Q23::one());
    let bad = text.replace("MOT_6, -157.5,", "MOT_6, -150,");
    assert!(
        read_script(&bad)
            .unwrap_err()
            .0
            .contains("not multiples of 15°")
    );
}

/// Each hostile script: an error of one line that contains the wanted text.
#[test]
fn hostile_scripts_are_one_line_errors() {
    let ok =
        "MotorsMatrix:add_motor_raw(0, 1, 0, 1, 1)\nMotorsMatrix:add_motor_raw(1, -1, 0, -1, 2)\n";
    let deep = format!(
        "MotorsMatrix:add_motor_raw(0, {}1{}, 0, 1, 1)",
        "(".repeat(40),
        ")".repeat(40)
    );
    let minus = format!(
        "MotorsMatrix:add_motor_raw(0, {}1, 0, 1, 1)",
        "- ".repeat(40)
    );
    let long = format!(
        "MotorsMatrix:add_motor_raw(0, 1{}, 0, 1, 1)",
        "0".repeat(100)
    );
    let cases: Vec<(String, &str)> = vec![
        ("".into(), "adds no motor"),
        ("print(\"unterminated)\n".into(), "line 1: unterminated string"),
        ("--[[ never closed\n".into(), "unterminated long comment"),
        ("x = [==[ open\n".into(), "unterminated long string"),
        ("MotorsMatrix:add_motor_raw(0, 1, 0, 1\n".into(), "line 1: unbalanced brackets"),
        (format!("{ok}MotorsMatrix:add_motor_raw(1, 0, 1, 1, 3)\n"), "line 3: motor 1 is added twice (also line 2)"),
        ("MotorsMatrix:add_motor_raw(0, 1, 0, 1, 1)\nMotorsMatrix:add_motor_raw(2, -1, 0, -1, 2)\n".into(), "motor 1 is missing"),
        (format!("{ok}MotorsMatrix:init(3)\n"), "MotorsMatrix:init(3) but the script adds 2 motors"),
        ("MotorsMatrix:add_motor_raw(0, 1, 0, 1, 1)\nMotorsMatrix:add_motor_raw(1, -1, 0, -1, 1)\n".into(), "testing orders must be 1..=2"),
        ("MotorsMatrix:add_motor_raw(0, 1, 0, 0, 1)\n".into(), "line 1: yaw factor 0"),
        ("MotorsMatrix:add_motor_raw(0, 1, 0, 1)\n".into(), "add_motor_raw takes 5 arguments"),
        ("MotorsMatrix:add_motor_raw(0, 1, 0, 1, 1, 0.5)\n".into(), "throttle factor"),
        ("MotorsMatrix:add_motor_raw(0.5, 1, 0, 1, 1)\n".into(), "the motor number must be a whole number"),
        ("MotorsMatrix:add_motor_raw(40, 1, 0, 1, 1)\n".into(), "motor number 40 is not in 0..32"),
        ("MotorsMatrix:add_motor_raw(0, x, 0, 1, 1)\n".into(), "line 1: 'x' is not a number or a local constant"),
        ("MotorsMatrix:add_motor_raw(0, math.cos(math.rad(22.5)), 0, 1, 1)\n".into(), "math.cos of 22.5°: only multiples of 15°"),
        ("MotorsMatrix:add_motor_raw(0, math.sqrt(5), 0, 1, 1)\n".into(), "math.sqrt of a number whose root is not in Q(√2,√3)"),
        ("MotorsMatrix:add_motor_raw(0, math.floor(1), 0, 1, 1)\n".into(), "math.floor(...) is not read"),
        ("MotorsMatrix:add_motor_raw(0, 1/0, 0, 1, 1)\n".into(), "division by zero"),
        ("MotorsMatrix:add_motor_raw(0, math.rad(1), 0, 1, 1)\n".into(), "math.rad(...) used outside"),
        (deep, "nested too deeply"),
        (minus, "nested too deeply"),
        (long, "not an exact number"),
        ("MotorsMatrix:add_motor_raw(0, 0x10, 0, 1, 1)\n".into(), "not an exact number"),
        ("for i = 0, 3 do\n  MotorsMatrix:add_motor_raw(i, 1, 0, 1, i + 1)\nend\n".into(), "line 1: motors set up inside 'for'"),
        ("if true then MotorsMatrix:add_motor_raw(0, 1, 0, 1, 1) end\n".into(), "inside 'if'"),
        ("local function setup()\n MotorsMatrix:add_motor_raw(0, 1, 0, 1, 1)\nend\n".into(), "function 'setup' sets up motors"),
        ("local function add_motor(a, b, c, d)\n MotorsMatrix:add_motor_raw(a, b, b, c, d)\nend\n".into(), "not AP_MotorsMatrix's add_motor helper"),
        ("add_motor(0, 90, 1, 1)\n".into(), "without ArduPilot's add_motor helper"),
        ("Motors_dynamic:add_motor(0, 1)\n".into(), "FRAME_CLASS 17"),
        ("MotorsMatrix:set_throttle_factor(0, 0.5)\n".into(), "set_throttle_factor is not read"),
        ("local m = MotorsMatrix\n".into(), "local assignment"),
        ("local f = function() MotorsMatrix:add_motor_raw(0, 1, 0, 1, 1) end\n".into(), "local assignment"),
        ("f = function() MotorsMatrix:add_motor_raw(0, 1, 0, 1, 1) end\n".into(), "is not a statement rotorproof reads"),
        ("MotorsMatrix:add_motor_raw(0, 1, 0, 1, 1) -- exact: roll=1/2\n".into(), "the exact comment says roll=1/2 but the argument is 1"),
        ("MotorsMatrix:add_motor_raw(0, 1, 0, 1, 1) -- exact: roll=two\n".into(), "exact comment roll"),
        ("MotorsMatrix:add_motor_raw(0, 1, 0, 1, 1) -- exact: spin=1\n".into(), "unknown key 'spin'"),
        ("-- rotorproof-scale: -1\nMotorsMatrix:add_motor_raw(0, 1, 0, 1, 1)\n".into(), "rotorproof-scale must be positive"),
        ("MotorsMatrix:add_motor_raw(0, 1, 0, 1, 1) € \n".into(), "unexpected character '€'"),
        ("function\n".into(), "block without its 'end'"),
        ("MotorsMatrix:add_motor_raw(0, 1, 0, 1, 1) extra(\n".into(), "unbalanced"),
        ("= 3\n".into(), "line 1: unexpected '='"),
        ("x".repeat(MAX_SCRIPT_BYTES + 1), "the limit is 1048576"),
        ("-- rotorproof-rotation: 22.5\nMotorsMatrix:add_motor_raw(0, 1, 0, 1, 1)\n".into(), "needs exact roll= and pitch= comments"),
        ("-- rotorproof-rotation: 22.5\nMotorsMatrix:add_motor_raw(0, 1, 0, 1, 1) -- exact: roll=1 pitch=0\n".into(), "does not match the factors"),
        ("-- rotorproof-rotation: 1/0\nMotorsMatrix:add_motor_raw(0, 1, 0, 1, 1)\n".into(), "rotorproof-rotation"),
    ];
    for (text, wanted) in cases {
        let e = match read_script(&text) {
            Ok(s) => panic!("{wanted}: accepted {s:?}"),
            Err(e) => e.0,
        };
        assert!(e.contains(wanted), "wanted {wanted:?}, got {e:?}");
        assert!(!e.contains('\n') && e.chars().count() <= 200, "{e:?}");
    }
}

/// Every single-character deletion and a few replacements of the fault-tolerant hex and of
/// one of our scripts: an answer or an error, never a panic.
#[test]
fn mutated_scripts_never_panic() {
    let ours = write_script(
        "x",
        &[
            rotor(Q23::one(), Q23::zero(), true, 1),
            rotor(Q23::zero(), Q23::sqrt2(), false, 2),
        ],
        Some(&Q::parse("22.5").unwrap()),
    );
    for base in [
        root("models/real/ardupilot/MotorMatrix_fault_tolerant_hex.lua"),
        ours,
    ] {
        let chars: Vec<char> = base.chars().collect();
        for i in 0..chars.len() {
            for replacement in [None, Some('('), Some('"'), Some('-'), Some('['), Some('9')] {
                let mut m = chars.clone();
                match replacement {
                    None => {
                        m.remove(i);
                    }
                    Some(c) => m[i] = c,
                }
                let text: String = m.into_iter().collect();
                if let Err(e) = read_script(&text) {
                    assert!(!e.0.contains('\n'), "{e:?}");
                }
            }
        }
    }
}

/// Scripts of the largest size built to be slow (many strings, comments, calls, constants,
/// brackets) are answered quickly.
#[test]
fn large_hostile_scripts_are_answered_quickly() {
    let fill = |unit: &str| unit.repeat((MAX_SCRIPT_BYTES - 100) / unit.len());
    for text in [
        fill("print(\"a\")\n"),
        fill("-- exact: roll=1\n"),
        fill("MotorsMatrix:add_motor_raw(0, 1, 0, 1, 1)\n"),
        fill("local a = 1\n"),
        fill("(((("),
        fill("x = {1, 2, 3}\n"),
        format!(
            "{}MotorsMatrix:add_motor_raw(0, a, 0, 1, 1)\n",
            fill("local a = 1 ")
        ),
    ] {
        let start = std::time::Instant::now();
        let r = read_script(&text);
        let took = start.elapsed().as_secs_f64();
        assert!(took < 3.0, "{took:.1} s for {:?}…: {r:?}", &text[..30]);
        match r {
            Err(e) => assert!(!e.0.contains('\n')),
            // The one script that is valid: many statements on one line, each read.
            Ok(s) => assert_eq!(s.motors.len(), 1),
        }
    }
}
