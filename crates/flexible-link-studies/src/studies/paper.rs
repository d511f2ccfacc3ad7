//! What the paper reports: reference values only, shown beside the computed ones and labelled
//! "paper" (docs/MODEL.md lists them with the model's equations).

/// Model I eigen analysis [Hz].
pub const EIGEN_HZ: [f64; 3] = [6.10, 38.22, 107.19];
/// FFT of the simulated free vibration [Hz] (6.07 Hz was also the measured f1).
pub const FFT_HZ: [f64; 3] = [6.07, 38.00, 105.40];
/// "The motor turned π/2 rad for 2.05 s": the angle [rad].
pub const MOVE_ANGLE: f64 = std::f64::consts::FRAC_PI_2;
/// … and the time [s].
pub const MOVE_TIME: f64 = 2.05;
/// Gauge strain [µε], simulated, uncontrolled.
pub const SIM_UNCONTROLLED: f64 = -452.5;
/// The gain of the paper's simulated controlled case [N·m], with the one-sided driver.
pub const SIM_CONTROLLED_KP: f64 = 600.0;
/// Gauge strain [µε], simulated, Kp = 600 N·m with the one-sided driver.
pub const SIM_ONE_SIDED_600: f64 = -111.5;
/// Strain "at Node 3" [µε], simulated, as the text gives it: uncontrolled …
pub const TEXT_UNCONTROLLED: f64 = -92.40;
/// … with Kp = 600 N·m and the one-sided driver …
pub const TEXT_ONE_SIDED_600: f64 = 23.70;
/// … and with the both-sides driver.
pub const TEXT_BOTH_SIDES_600: f64 = 33.50;
/// Gauge strain [µε], measured, uncontrolled.
pub const MEAS_UNCONTROLLED: f64 = -448.5;
/// Measured controlled peaks [µε]: (Kp [N·m], one-sided driver?, peak).
pub const MEAS_CONTROLLED: [(f64, bool, f64); 4] = [
    (600.0, true, -327.0),
    (800.0, true, -241.0),
    (600.0, false, -348.8),
    (1000.0, false, -272.7),
];

/// The measured reduction of the peak [%] for a measured controlled peak `peak` [µε].
pub fn measured_reduction(peak: f64) -> f64 {
    (1.0 - peak.abs() / MEAS_UNCONTROLLED.abs()) * 100.0
}

/// The frequencies as the report lists them, "6.10 / 38.22 / 107.19".
pub fn list(hz: &[f64]) -> String {
    hz.iter()
        .map(|f| format!("{f:.2}"))
        .collect::<Vec<_>>()
        .join(" / ")
}
