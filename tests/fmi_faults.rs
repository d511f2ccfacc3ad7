//! Numerical faults through the FMU: the Kane–Ryan–Banerjee spin-up (J. Guidance 10(2), 1987)
//! at Ωs = 10 rad/s. Without geometric stiffening the linear model diverges once θ̇ passes the
//! beam's first frequency: the FMU must say so with fmi2Error and a log line, never hand out a
//! NaN or infinite output first. With stiffening the same run stays OK and bounded.

use std::f64::consts::PI;

use flexible_link_piezo::*;
use fmi_sys::fmi2::*;
use testkit::*;

// The uniform beam of Kane, Ryan & Banerjee.
const E: f64 = 6.8952e10; // Pa
const RHO: f64 = 2766.67; // kg/m³
const S: f64 = 7.2968e-5; // m²
const IZ: f64 = 8.2189e-9; // m⁴
const L: f64 = 10.0; // m, from the motor axis to the tip
/// A short clamp piece of the same section [m]. Not 1 mm: see
/// `a_one_millimetre_clamp_piece_keeps_the_first_frequency`.
const CLAMP: f64 = 1e-2;
// The spin-up: θ̇ = (Ωs/T)(t − (T/2π) sin(2πt/T)) for t < T, then Ωs.
const OMEGA_S: f64 = 10.0; // rad/s
const T_UP: f64 = 15.0; // s
const H: f64 = 1e-3;
const T_END: f64 = 30.0;

fn acceleration(t: f64) -> f64 {
    if t < T_UP {
        OMEGA_S / T_UP * (1.0 - (2.0 * PI * t / T_UP).cos())
    } else {
        0.0
    }
}

fn acceleration_rate(t: f64) -> f64 {
    if t < T_UP {
        OMEGA_S / T_UP * (2.0 * PI / T_UP) * (2.0 * PI * t / T_UP).sin()
    } else {
        0.0
    }
}

fn speed(t: f64) -> f64 {
    let t = t.min(T_UP);
    OMEGA_S / T_UP * (t - T_UP / (2.0 * PI) * (2.0 * PI * t / T_UP).sin())
}

/// First bending frequency of a uniform clamped-free beam of length L [rad/s]:
/// (β₁L)² √(EI/(ρS L⁴)), β₁L = 1.875104 (the root of cos βL cosh βL = −1).
fn first_frequency() -> f64 {
    1.875_104_068_711_961_f64.powi(2) * (E * IZ / (RHO * S * L.powi(4))).sqrt()
}

/// The KRB beam as Model I, 2 × (1 + 5) elements.
fn krb_instance(stiffening: bool) -> Fmu {
    krb_instance_with_clamp(stiffening, CLAMP)
}

fn krb_instance_with_clamp(stiffening: bool, clamp: f64) -> Fmu {
    let f = Fmu::instantiate(if stiffening { "krb-stiff" } else { "krb" }, false);
    assert_eq!(f.set_integer(vr::MODEL, 1), OK);
    assert_eq!(f.set_integer(vr::MESH_REFINEMENT, 2), OK);
    assert_eq!(f.set_boolean(vr::GEOMETRIC_STIFFENING, stiffening), OK);
    let reals = [
        (vr::LINK_LENGTH, L - clamp),
        (vr::LINK_YOUNGS_MODULUS, E),
        (vr::LINK_AREA, S),
        (vr::LINK_AREA_MOMENT, IZ),
        (vr::LINK_DENSITY, RHO),
        (vr::CLAMP_LENGTH, clamp),
        (vr::CLAMP_YOUNGS_MODULUS, E),
        (vr::CLAMP_AREA, S),
        (vr::CLAMP_AREA_MOMENT, IZ),
        (vr::CLAMP_DENSITY, RHO),
        // The case is undamped.
        (vr::STIFFNESS_DAMPING, 0.0),
        (vr::MASS_DAMPING, 0.0),
    ];
    for (r, x) in reals {
        assert_eq!(f.set_real(r, x), OK, "vr {r} = {x}: {:?}", f.messages());
    }
    unsafe {
        assert_eq!(fmi2SetupExperiment(f.c, 0, 0.0, 0.0, 1, T_END), OK);
        assert_eq!(fmi2EnterInitializationMode(f.c), OK);
        assert_eq!(fmi2ExitInitializationMode(f.c), OK, "{:?}", f.messages());
    }
    f
}

fn outputs(f: &Fmu) -> [f64; 5] {
    let mut y = [f64::NAN; 5];
    let s = unsafe { fmi2GetReal(f.c, OUTPUTS.as_ptr(), OUTPUTS.len(), y.as_mut_ptr()) };
    assert_eq!(s, OK, "{:?}", f.messages());
    y
}

/// Steps the spin-up; returns (time and status of the first non-OK step, largest |tip|).
fn spin_up(f: &Fmu) -> (Option<(f64, fmi2Status)>, f64) {
    let mut max_tip: f64 = 0.0;
    let steps = (T_END / H).round() as usize;
    for n in 0..steps {
        let t = n as f64 * H;
        assert_eq!(f.set_real(vr::MOTOR_ACCELERATION, acceleration(t)), OK);
        let rate = acceleration_rate(t);
        let order = 1;
        let s =
            unsafe { fmi2SetRealInputDerivatives(f.c, &vr::MOTOR_ACCELERATION, 1, &order, &rate) };
        assert_eq!(s, OK);
        let status = f.step(t, H);
        if status != OK {
            return (Some((t, status)), max_tip);
        }
        let y = outputs(f);
        for (r, x) in OUTPUTS.iter().zip(y) {
            assert!(x.is_finite(), "t = {t}: output vr {r} = {x} with fmi2OK");
        }
        let tip = y[1];
        assert!(
            tip.abs() <= L,
            "t = {t}: |tip| = {tip} beyond the link with fmi2OK"
        );
        max_tip = max_tip.max(tip.abs());
    }
    (None, max_tip)
}

/// ω1 of the FMU's mesh against beam theory. Consistent-mass cubic elements are a
/// Rayleigh–Ritz discretisation: their ω1 lies above the exact one, and 12 elements put it
/// within 1e-5 of it.
fn check_first_frequency(clamp: f64) {
    let f = krb_instance_with_clamp(false, clamp);
    let fmu = f.get_real(vr::NATURAL_FREQUENCY_1) * 2.0 * PI;
    let exact = first_frequency();
    let rel = (fmu - exact) / exact;
    assert!(
        (-1e-9..1e-5).contains(&rel),
        "clamp {clamp} m: ω1 = {fmu} rad/s, beam theory {exact} (relative {rel:e})"
    );
}

#[test]
fn the_fmu_has_the_beams_first_frequency() {
    check_first_frequency(CLAMP);
}

/// A 1 mm clamp piece (two 0.5 mm elements beside 1 m ones at mesh_refinement 2): λmax of the
/// 0.5 mm element is ~4e16 rad²/s² against ω1² = 3.47, so a dense eigen solve whose absolute
/// error is ε·λmax once gave ω1 0.51 % low. The low modes now come from the inverse problem
/// and Rayleigh quotients (docs/MODEL.md, section Eigen analysis) and keep beam theory here.
#[test]
fn a_one_millimetre_clamp_piece_keeps_the_first_frequency() {
    check_first_frequency(1e-3);
}

#[test]
fn without_stiffening_the_divergence_is_an_error_not_nan() {
    let f = krb_instance(false);
    let (failure, max_tip) = spin_up(&f);
    let Some((t, status)) = failure else {
        panic!(
            "the unstiffened spin-up to 10 rad/s ran 30 s without an error (max |tip| {max_tip})"
        );
    };
    f.expect_error(status, &["fmi2DoStep"]);
    eprintln!("unstiffened KRB spin-up: fmi2Error at t = {t} s, θ̇ = {:.3} rad/s, max |tip| before {max_tip:.3} m", speed(t));
    // Reported for what it is: a diverged state or a deflection beyond the link.
    f.clear();
    let s = f.step(t, H);
    assert_eq!(s, ERROR, "a step after the failure must be refused");
    let words = f.messages();
    assert!(
        words
            .iter()
            .any(|m| m.text.contains("not allowed in state Error")),
        "{words:?}"
    );
    // The linear model becomes unstable only once θ̇ exceeds ω1 (its first mode's stiffness
    // ω1² − θ̇² turns negative), so the error cannot come before that.
    let w1 = first_frequency();
    assert!(
        speed(t) > w1,
        "error at t = {t} s, θ̇ = {} rad/s, before θ̇ passed ω1 = {w1} rad/s",
        speed(t)
    );
    // The outputs still read are the last good state's: finite and within the link.
    let y = outputs(&f);
    assert!(y.iter().all(|x| x.is_finite()) && y[1].abs() <= L, "{y:?}");
}

#[test]
fn the_divergence_message_names_the_cause() {
    let f = krb_instance(false);
    let (failure, _) = spin_up(&f);
    let (_, status) = failure.expect("diverges");
    let msgs = f.messages();
    assert_eq!(status, ERROR);
    assert!(
        msgs.iter().any(|m| m.is_error()
            && (m.text.contains("exceeds the link's length") || m.text.contains("diverged"))),
        "{msgs:?}"
    );
}

#[test]
fn with_stiffening_the_spin_up_stays_bounded() {
    let f = krb_instance(true);
    let (failure, max_tip) = spin_up(&f);
    assert!(
        failure.is_none(),
        "the stiffened spin-up failed: {failure:?} {:?}",
        f.messages()
    );
    // Physics bound: the inertial load of the hub acceleration is ρS θ̈ x, largest at the tip,
    // q0 = ρS θ̈max L with θ̈max = 2Ωs/T. The static tip deflection of a cantilever under that
    // linearly increasing load is 11 q0 L⁴/(120 EI) (4.35 m here), computed with the beam's
    // stiffness at rest, which the net centrifugal stiffening only raises. The load is a smooth
    // 1 − cos pulse lasting T = 15 s, several periods of the first mode (2π/ω1 = 3.4 s), for
    // which the dynamic amplification stays near 1: a factor 1.5 is ample.
    let q0 = RHO * S * (2.0 * OMEGA_S / T_UP) * L;
    let static_tip = 11.0 * q0 * L.powi(4) / (120.0 * E * IZ);
    let bound = 1.5 * static_tip;
    assert!(
        bound < L,
        "the bound {bound} m must itself be below the link length"
    );
    assert!(
        max_tip < bound,
        "max |tip| = {max_tip} m exceeds the physics bound {bound} m"
    );
    // At the end the hub turns at Ωs (θ̇ integrated by the FMU from θ̈).
    let y = outputs(&f);
    assert!((y[3] - OMEGA_S).abs() < 1e-6, "final speed {}", y[3]);
    eprintln!(
        "stiffened KRB spin-up: max |tip| = {max_tip:.4} m, bound {bound:.3} m, \
         static {static_tip:.3} m"
    );
}

/// The warnings (fmi2Warning) among the instance's messages.
fn warnings(f: &Fmu) -> Vec<String> {
    f.messages()
        .into_iter()
        .filter(|m| m.level == log::Level::Warn)
        .map(|m| m.text)
        .collect()
}

/// The time a softening warning names ("at t = … s").
fn warning_time(text: &str) -> f64 {
    let rest = text
        .split("at t = ")
        .nth(1)
        .expect("the warning names its time");
    rest.split(' ').next().unwrap().parse().expect("a number")
}

#[test]
fn without_stiffening_a_warning_comes_once_before_the_divergence() {
    let f = krb_instance(false);
    let (failure, _) = spin_up(&f);
    let (t_error, _) = failure.expect("diverges");
    let w = warnings(&f);
    assert_eq!(w.len(), 1, "one warning, with logging off: {w:?}");
    assert!(
        w[0].contains("mode 1") && w[0].contains("geometric_stiffening"),
        "{w:?}"
    );
    // Given at the end of the first step whose speed reached 0.9 ω1 (beam theory's ω1; the
    // mesh's is within 1e-5 of it, far less than one step's change of speed).
    let t = warning_time(&w[0]);
    let bound = 0.9 * first_frequency();
    assert!(speed(t) >= bound * (1.0 - 1e-5), "θ̇({t}) = {}", speed(t));
    assert!(
        speed(t - H) < bound * (1.0 + 1e-5),
        "θ̇({}) = {}",
        t - H,
        speed(t - H)
    );
    assert!(t <= t_error, "warning at {t} s, error at {t_error} s");
}

#[test]
fn with_stiffening_or_with_warnings_switched_off_nothing_is_warned() {
    let f = krb_instance(true);
    assert_eq!(spin_up(&f).0, None);
    assert_eq!(warnings(&f), Vec::<String>::new());

    let f = krb_instance(false);
    let category = c"logStatusWarning";
    let s = unsafe { fmi2SetDebugLogging(f.c, 0, 1, &category.as_ptr()) };
    assert_eq!(s, OK);
    assert!(spin_up(&f).0.is_some(), "diverges");
    assert_eq!(warnings(&f), Vec::<String>::new());
}
