//! The Tyre FMU through its C functions (fmi2_export's Harness).

use super::*;
use fmi2_export::ffi::Status;
use fmi2_export::testing::{vr, Harness};

/// The lab manual's formula, written out: Fz D sin(C atan(B s - E (B s - atan(B s)))).
fn manual((b, c, d, e): (f64, f64, f64, f64), s: f64, fz: f64) -> f64 {
    fz * d * (c * (b * s - e * (b * s - (b * s).atan())).atan()).sin()
}

const TABLE: [(i32, (f64, f64, f64, f64)); 4] = [
    (1, (10.0, 1.9, 1.0, 0.97)),
    (2, (12.0, 2.3, 0.82, 1.0)),
    (3, (5.0, 2.0, 0.3, 1.0)),
    (4, (4.0, 2.0, 0.1, 1.0)),
];

fn set_integer(f: &Harness<Tyre>, name: &str, v: i32) -> Status {
    let r = vr::<Tyre>(name);
    unsafe { fmi2_export::abi::set_integer::<Tyre>(f.c, &r, 1, &v) }
}

fn set_boolean(f: &Harness<Tyre>, name: &str, v: bool) -> Status {
    let r = vr::<Tyre>(name);
    let v = v as i32;
    unsafe { fmi2_export::abi::set_boolean::<Tyre>(f.c, &r, 1, &v) }
}

fn close(a: f64, b: f64, what: &str) {
    assert!((a - b).abs() <= 1e-12 * b.abs(), "{what}: {a} vs {b}");
}

#[test]
fn defaults_are_dry_tarmac_at_the_manuals_load() {
    let f = Harness::<Tyre>::new("tyre");
    f.init();
    assert_eq!(f.real("Fz"), 4905.0);
    assert_eq!(f.real("Fx"), 0.0);
    let dry = TABLE[0].1;
    for k in [-1.0, -0.18, 0.05, 0.3, 1.0] {
        assert_eq!(f.set_real("kappa", k), Status::Ok);
        close(f.real("Fx"), manual(dry, k, 4905.0), "Fx");
        close(f.real("mu_x"), manual(dry, k, 1.0), "mu_x");
        assert_eq!(f.real("Fy"), 0.0);
    }
}

#[test]
fn enumeration_switches_the_coefficients() {
    for (value, coefficients) in TABLE {
        let f = Harness::<Tyre>::new("tyre");
        assert_eq!(set_integer(&f, "surface", value), Status::Ok);
        // B..E are not used unless Custom
        f.set_real("B", 3.0);
        f.init();
        for fz in [1000.0, 4905.0] {
            f.set_real("Fz", fz);
            for s in [-0.7, -0.1, 0.02, 0.25, 1.0] {
                f.set_real("kappa", s);
                f.set_real("alpha", 0.0);
                close(f.real("Fx"), manual(coefficients, s, fz), "Fx");
                f.set_real("kappa", 0.0);
                f.set_real("alpha", 2.0 * s);
                close(f.real("Fy"), manual(coefficients, 2.0 * s, fz), "Fy");
                close(f.real("mu_y"), f.real("Fy") / fz, "mu_y");
            }
        }
    }
    let f = Harness::<Tyre>::new("tyre");
    assert_eq!(set_integer(&f, "surface", 7), Status::Error);
    assert!(f.last_error().contains("\"surface\" = 7 is out of range"));
}

#[test]
fn custom_uses_b_to_e() {
    let custom = (7.0, 1.5, 0.9, 0.5);
    let f = Harness::<Tyre>::new("tyre");
    set_integer(&f, "surface", 5);
    for (name, v) in [("B", 7.0), ("C", 1.5), ("D", 0.9), ("E", 0.5)] {
        assert_eq!(f.set_real(name, v), Status::Ok);
    }
    f.init();
    f.set_real("Fz", 3000.0);
    for s in [-1.0, -0.2, 0.1, 0.6] {
        f.set_real("kappa", s);
        close(f.real("Fx"), manual(custom, s, 3000.0), "custom Fx");
    }
}

#[test]
fn outputs_follow_the_held_inputs_through_steps() {
    let f = Harness::<Tyre>::new("tyre");
    f.init();
    let t = tyre::Tyre::on(MagicFormula::DRY_TARMAC);
    let h = 1e-3;
    for k in 0..200 {
        let kappa = -1.0 + 0.01 * k as f64;
        let alpha = 0.3 - 0.003 * k as f64;
        f.set_real("kappa", kappa);
        f.set_real("alpha", alpha);
        assert_eq!(f.step(k as f64 * h, h), Status::Ok);
        let want = t.forces(kappa, alpha, 4905.0);
        assert_eq!(f.real("Fx"), want.fx);
        assert_eq!(f.real("Fy"), want.fy);
        assert_eq!(f.real("Mz"), want.mz);
        assert_eq!(f.real("mu_x"), want.mu_x);
        assert_eq!(f.real("mu_y"), want.mu_y);
        // inside the friction ellipse
        assert!(want.mu_x.hypot(want.mu_y) <= 1.0 + 1e-15);
    }
}

#[test]
fn combined_slip_can_be_turned_off() {
    let f = Harness::<Tyre>::new("tyre");
    assert_eq!(set_boolean(&f, "combined_slip", false), Status::Ok);
    f.init();
    f.set_real("kappa", 0.2);
    f.set_real("alpha", 0.2);
    let dry = TABLE[0].1;
    close(f.real("Fx"), manual(dry, 0.2, 4905.0), "independent Fx");
    close(f.real("Fy"), manual(dry, 0.2, 4905.0), "independent Fy");
    // with the default (ellipse) the same slips share the friction
    let g = Harness::<Tyre>::new("tyre");
    g.init();
    g.set_real("kappa", 0.2);
    g.set_real("alpha", 0.2);
    assert!(g.real("Fx") < 0.75 * f.real("Fx"));
    assert!((g.real("Fx") / 4905.0).hypot(g.real("Fy") / 4905.0) <= 1.0);
}

#[test]
fn no_load_gives_zeros() {
    let f = Harness::<Tyre>::new("tyre");
    f.init();
    f.set_real("kappa", 0.2);
    f.set_real("alpha", -0.1);
    let mut t = 0.0;
    for fz in [0.0, -100.0] {
        assert_eq!(f.set_real("Fz", fz), Status::Ok);
        for name in ["Fx", "Fy", "Mz", "mu_x", "mu_y"] {
            assert_eq!(f.real(name), 0.0, "{name} at Fz = {fz}");
        }
        assert_eq!(f.step(t, 1e-3), Status::Ok);
        assert_eq!(f.real("Fx"), 0.0);
        f.set_real("Fz", 4905.0);
        assert_eq!(f.step(t + 1e-3, 1e-3), Status::Ok);
        assert!(f.real("Fx") > 0.0);
        t += 2e-3;
    }
}

#[test]
fn aligning_torque_opposes_the_slip_angle() {
    let f = Harness::<Tyre>::new("tyre");
    f.init();
    f.set_real("alpha", 0.05);
    let (fy, mz) = (f.real("Fy"), f.real("Mz"));
    assert!(fy > 0.0 && mz < 0.0);
    // ψ = B C α / 3 = 19 · 0.05 / 3: t = 0.03 (1 - ψ)³ / (1 - ψ + ψ²/3)
    let psi: f64 = 19.0 * 0.05 / 3.0;
    let t = 0.03 * (1.0 - psi).powi(3) / (1.0 - psi + psi * psi / 3.0);
    close(mz, -t * fy, "Mz");
    f.set_real("alpha", 0.5); // beyond full sliding (3 / (B C) = 0.158 rad)
    assert_eq!(f.real("Mz"), 0.0);
}

#[test]
fn nan_input_is_refused_naming_the_input() {
    for input in ["kappa", "alpha", "Fz"] {
        let f = Harness::<Tyre>::new("tyre");
        f.init();
        f.set_real("kappa", 0.1);
        let before = f.real("Fx");
        for bad in [f64::NAN, f64::INFINITY] {
            assert_eq!(f.set_real(input, bad), Status::Error);
            let e = f.last_error();
            assert!(
                e.contains(&format!("\"{input}\" = ")) && e.contains("must be finite"),
                "{e}"
            );
        }
        // refused: nothing changed, the instance still works
        assert_eq!(f.real("Fx"), before);
        assert_eq!(f.step(0.0, 1e-3), Status::Ok);
        assert_eq!(f.real("Fx"), before);
    }
}

#[test]
fn invalid_parameters_are_refused_by_name() {
    let cases: [(&str, f64, &str); 6] = [
        ("B", 0.0, "B = 0 is invalid"),
        ("C", -1.0, "C = -1 is invalid"),
        ("D", 0.0, "D = 0 is invalid"),
        (
            "E",
            1.5,
            "E = 1.5 is invalid: the curvature factor must be finite and <= 1",
        ),
        ("t0", -0.01, "t0 = -0.01 m is invalid"),
        ("B", 1e-300, ""), // tiny but valid
    ];
    for (name, v, msg) in cases {
        let f = Harness::<Tyre>::new("bad");
        set_integer(&f, "surface", 5);
        assert_eq!(f.set_real(name, v), Status::Ok);
        f.setup(None, 0.0);
        f.enter();
        if msg.is_empty() {
            assert_eq!(f.exit(), Status::Ok);
        } else {
            assert_eq!(f.exit(), Status::Error, "{name} = {v}");
            assert!(f.last_error().contains(msg), "{}", f.last_error());
        }
    }
}

#[test]
fn model_structure_declares_the_feedthrough() {
    let xml = fmi2_export::xml::model_description::<Tyre>();
    let index = |name: &str| Tyre::index_of(name).unwrap() + 1;
    let inputs = format!("{} {} {}", index("kappa"), index("alpha"), index("Fz"));
    for out in ["Fx", "Fy", "Mz", "mu_x", "mu_y"] {
        let unknown = format!(
            "<Unknown index=\"{}\" dependencies=\"{inputs}\"",
            index(out)
        );
        assert!(xml.contains(&unknown), "{out}: {unknown} missing in\n{xml}");
    }
    assert!(xml.contains("<Item name=\"DryTarmac\" value=\"1\""));
    assert!(xml.contains("<Item name=\"Custom\" value=\"5\""));
}

/// Outputs over a grid of slips and loads, bit for bit.
fn sweep(f: &Harness<Tyre>) -> Vec<u64> {
    let mut out = Vec::new();
    for fz in [800.0, 4905.0, 9000.0] {
        f.set_real("Fz", fz);
        for k in -10..=10 {
            for a in -6..=6 {
                f.set_real("kappa", k as f64 * 0.07);
                f.set_real("alpha", a as f64 * 0.05);
                for n in ["Fx", "Fy", "Mz", "mu_x", "mu_y"] {
                    out.push(f.real(n).to_bits());
                }
            }
        }
    }
    out
}

#[test]
fn a_data_set_equal_to_a_surface_gives_its_forces_bit_for_bit() {
    for (surface, (b, c, d, e)) in TABLE {
        let f = Harness::<Tyre>::new("surface");
        set_integer(&f, "surface", surface);
        f.init();
        let g = Harness::<Tyre>::new("set");
        set_integer(&g, "surface", Surface::DataSet as i32);
        for axis in ["x", "y"] {
            for (n, v) in [("B", b), ("C", c), ("D", d), ("E", e)] {
                assert_eq!(g.set_real(&format!("{n}{axis}"), v), Status::Ok);
            }
        }
        g.set_real("Fz0", 6000.0); // unused without sensitivities
        g.init();
        assert_eq!(sweep(&f), sweep(&g), "surface {surface}");
    }
}

#[test]
fn a_data_set_has_separate_curves_and_a_degressive_load_dependence() {
    let f = Harness::<Tyre>::new("set");
    set_integer(&f, "surface", Surface::DataSet as i32);
    // longitudinal: dry tarmac (start values); lateral: snow, with load dependence
    for (n, v) in [("By", 5.0), ("Cy", 2.0), ("Dy", 0.3), ("Ey", 1.0)] {
        f.set_real(n, v);
    }
    f.set_real("Fz0", 4000.0);
    f.set_real("dDy", -0.2);
    f.set_real("dKy", -0.1);
    f.init();
    f.set_real("Fz", 6000.0);
    f.set_real("kappa", 0.05);
    close(
        f.real("Fx"),
        manual(TABLE[0].1, 0.05, 6000.0),
        "Fx, longitudinal curve",
    );
    // pure side slip: Dy(Fz) = 0.3 (1 - 0.2 * 0.5) = 0.27, By(Fz) = 5 (1 - 0.05)/(1 - 0.1)
    f.set_real("kappa", 0.0);
    f.set_real("alpha", 0.1);
    let by = 5.0 * 0.95 / 0.9;
    close(
        f.real("Fy"),
        manual((by, 2.0, 0.27, 1.0), 0.1, 6000.0),
        "Fy at 6000 N",
    );
}

#[test]
fn bad_data_sets_are_refused_by_name() {
    for (name, value) in [
        ("Cy", 1.0),
        ("Cx", 0.9),
        ("dDx", 0.5),
        ("dKy", -2.0),
        ("Fz0", -1.0),
    ] {
        // checked whatever the surface
        for surface in [1, Surface::DataSet as i32] {
            let f = Harness::<Tyre>::new("bad");
            set_integer(&f, "surface", surface);
            // outside a declared range (the sensitivities' [-1, 0]): refused at fmi2SetReal
            if f.set_real(name, value) != Status::Ok {
                let e = f.last_error();
                assert!(e.contains(name) && e.contains(&format!("{value}")), "{e}");
                assert!(e.contains("outside its range"), "{e}");
                continue;
            }
            f.setup(None, 0.0);
            f.enter();
            assert_eq!(f.exit(), Status::Error, "{name} = {value}");
            let e = f.last_error();
            assert!(e.contains(&format!("{name} = {value}")), "{e}");
        }
    }
}
