//! Signal processing for the studies: the spectrum of a free vibration and its peaks. The figures
//! of merit of a run (peak, settling, residual RMS, saturation) are `run_metrics`'s.

use rustfft::{num_complex::Complex, FftPlanner};

/// The one-sided amplitude spectrum of `x` sampled every `dt`, after a decaying half-Hann window
/// w(n) = ½(1 + cos(π n / N)) (1 at the start, 0 at the end: it keeps the strong start of a free
/// vibration, whose higher modes die within a fraction of a second, and takes the record smoothly
/// to zero at its end so the cut leaks nothing), zero-padded to `pad_to` samples (at least the
/// record's length, rounded up to a power of two). Returns (frequency [Hz], amplitude).
pub fn spectrum(x: &[f64], dt: f64, pad_to: usize) -> Vec<(f64, f64)> {
    let n = x.len();
    let len = pad_to.max(n).next_power_of_two();
    let mut buf: Vec<Complex<f64>> = x
        .iter()
        .enumerate()
        .map(|(i, &v)| {
            let w = 0.5 * (1.0 + (std::f64::consts::PI * i as f64 / n as f64).cos());
            Complex::new(v * w, 0.0)
        })
        .collect();
    buf.resize(len, Complex::new(0.0, 0.0));
    FftPlanner::new().plan_fft_forward(len).process(&mut buf);
    let df = 1.0 / (len as f64 * dt);
    buf[..len / 2 + 1]
        .iter()
        .enumerate()
        .map(|(k, c)| (k as f64 * df, c.norm()))
        .collect()
}

/// A spectral peak: the frequency from a parabola through the log amplitudes of the peak bin
/// and its two neighbours (exact for a Gaussian-shaped peak, within a small fraction of a bin
/// for the others), and the amplitude of the peak bin.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct Peak {
    /// The refined frequency [Hz].
    #[serde(rename = "frequency_hz")]
    pub frequency: f64,
    /// The peak bin's FFT magnitude of the windowed strain (relative use only).
    pub amplitude: f64,
}

/// The `count` strongest peaks of `spec` within [f_lo, f_hi], lowest frequency first. A peak is
/// a bin that is the largest within ± `half_width` Hz (so one resonance gives one peak, not its
/// ripples).
pub fn peaks(
    spec: &[(f64, f64)],
    f_lo: f64,
    f_hi: f64,
    half_width: f64,
    count: usize,
) -> Vec<Peak> {
    if spec.len() < 3 {
        return Vec::new();
    }
    let df = spec[1].0 - spec[0].0;
    let w = ((half_width / df).round() as usize).max(1);
    let mut found: Vec<Peak> = Vec::new();
    for k in 1..spec.len() - 1 {
        let (f, a) = spec[k];
        if f < f_lo || f > f_hi || a <= 0.0 {
            continue;
        }
        let lo = k.saturating_sub(w);
        let hi = (k + w).min(spec.len() - 1);
        if spec[lo..=hi].iter().any(|&(_, b)| b > a) {
            continue;
        }
        let (l, c, r) = (spec[k - 1].1.ln(), a.ln(), spec[k + 1].1.ln());
        let denom = l - 2.0 * c + r;
        let shift = if denom < 0.0 {
            (0.5 * (l - r) / denom).clamp(-0.5, 0.5)
        } else {
            0.0
        };
        found.push(Peak {
            frequency: f + shift * df,
            amplitude: a,
        });
    }
    found.sort_by(|a, b| b.amplitude.total_cmp(&a.amplitude));
    found.truncate(count);
    found.sort_by(|a, b| a.frequency.total_cmp(&b.frequency));
    found
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Two decaying sines at frequencies between bins are found to a small fraction of a bin.
    #[test]
    fn finds_decaying_sines_between_bins() {
        let dt = 1e-3;
        let (f1, f2) = (6.1234, 38.77);
        let x: Vec<f64> = (0..20_000)
            .map(|i| {
                let t = i as f64 * dt;
                (-0.2 * t).exp() * (2.0 * std::f64::consts::PI * f1 * t).sin()
                    + 0.3 * (-t).exp() * (2.0 * std::f64::consts::PI * f2 * t).cos()
            })
            .collect();
        let spec = spectrum(&x, dt, 0);
        let df = spec[1].0;
        let p = peaks(&spec, 1.0, 200.0, 2.0, 2);
        assert_eq!(p.len(), 2, "{p:?}");
        // The decay moves an amplitude peak below the undamped frequency by a hair (ζ ≈ 0.005).
        assert!((p[0].frequency - f1).abs() < 0.1 * df, "{p:?}, bin {df}");
        assert!((p[1].frequency - f2).abs() < 0.1 * df, "{p:?}, bin {df}");
        assert!(p[0].amplitude > p[1].amplitude);
    }
}
