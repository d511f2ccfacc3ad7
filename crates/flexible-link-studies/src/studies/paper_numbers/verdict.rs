//! Study 8's verdict, written from the measured rows: the closest stable match to each of the
//! paper's cases, what the readings show, and what remains unexplained.

use super::{closest, us, PaperCase, Reading, Row, FAST_STEP};
use crate::report::Report;
use crate::studies::paper;
use std::fmt::Write as _;

/// The verdict, from the measured rows: the closest stable match to each paper case, and what
/// remains.
pub(super) fn write_verdict(
    report: &mut Report,
    rows: &[Row],
    cases: &[PaperCase],
    ei_link: f64,
    ei_stiff_patch: f64,
    h_half: f64,
) {
    let kp = paper::SIM_CONTROLLED_KP;
    let _ = write!(
        report,
        "\n**Closest match, measured.** For each of the paper's cases, the loop stable with no \
         delay (ρ < 1) whose controlled +ε peak is nearest the paper's controlled figure:\n\n"
    );
    let stable = |r: &&Row| r.radius0 < 1.0;
    for (i, case) in cases.iter().enumerate() {
        if let Some((r, e)) = closest(rows, i) {
            let _ = writeln!(
                report,
                "- {}: {} → {} µε ({:.1} %). Closest: **{}**, +ε {:.1} → {:.1} µε ({:.1} %; \
                 max |ε| {:.1} %), {:+.0} % off the paper's controlled figure; {} with one \
                 sample of delay.",
                case.source,
                case.uncontrolled,
                case.controlled,
                case.cut(),
                r.reading.label(),
                us(r.uncontrolled.0),
                us(r.controlled.0),
                r.cut(),
                r.cut_largest(),
                100.0 * e,
                if r.radius1 < 1.0 {
                    "stable"
                } else {
                    "**unstable**"
                }
            );
        }
    }
    let best_without = |pred: &dyn Fn(&Reading) -> bool| {
        rows.iter()
            .filter(stable)
            .filter(|r| pred(&r.reading))
            .map(|r| r.cut())
            .fold(f64::NEG_INFINITY, f64::max)
    };
    let unstable: Vec<String> = rows
        .iter()
        .filter(|r| r.radius0 >= 1.0 && r.one_sided && r.paper.is_none())
        .map(|r| r.reading.label())
        .collect();
    let measured_collocated: Vec<String> = rows
        .iter()
        .filter(|r| r.reading.collocated && r.one_sided && r.paper.is_none() && r.radius0 < 1.0)
        .map(|r| format!("{} {:.1} %", r.reading.label(), r.cut()))
        .collect();
    let r_stiff = kp * h_half / ei_stiff_patch;
    let r_bare = kp * h_half / ei_link;
    let _ = write!(
        report,
        "\n**What this shows.**\n\n\
         - Without (i), no stable loop cuts the +ε peak by more than {:.1} %. A gauge outboard \
           of the patch does not feel the moment pair statically, whatever the patch's \
           stiffness, the loop rate or the move.\n\
         - A collocated sensor (i) does. The forced quasi-static strain is divided by 1 + r, \
           r = Kp·(h/2)/EI_patch. With the patch's own stiffness, EI_patch = {ei_stiff_patch:.3} \
           N·m² (link {ei_link:.4} + patch {:.3}), r = {r_stiff:.2} and the quasi-static \
           cut r/(1 + r) is {:.1} %; with the link's alone (ii), EI_patch = {ei_link:.4} N·m², \
           r = {r_bare:.2} and {:.1} %. Measured +ε cuts of the stable collocated loops on \
           profile B: {}.\n\
         - {}\n\n",
        best_without(&|r| !r.collocated),
        ei_stiff_patch - ei_link,
        100.0 * r_stiff / (1.0 + r_stiff),
        100.0 * r_bare / (1.0 + r_bare),
        measured_collocated.join("; "),
        stability_story(rows, &unstable)
    );
    let one_sided_negative: Vec<String> = rows
        .iter()
        .filter(|r| r.one_sided && r.paper.is_none() && r.radius0 < 1.0 && r.reading.collocated)
        .map(|r| format!("{} {:+.1} %", r.reading.label(), -r.cut_negative()))
        .collect();
    // The text's two drivers from its one uncontrolled peak, against the closest reading's.
    let drivers = closest(rows, 0).and_then(|(best, _)| {
        let both = rows.iter().find(|r| {
            r.reading == best.reading && r.paper.is_some_and(|p| p.0 == 1) && !r.one_sided
        })?;
        Some(format!(
            "The text's both-sides cut ({:.1} %) is smaller than its one-sided one ({:.1} %). \
             Here, for {} on the text's move, both sides cut max |ε| by {:.1} % and one-sided \
             by {:.1} %: both sides act on both polarities.\n",
            cases[1].cut(),
            cases[0].cut(),
            best.reading.label(),
            both.cut_largest(),
            best.cut_largest()
        ))
    });
    let signs_differ = paper::TEXT_UNCONTROLLED.signum() != paper::TEXT_ONE_SIDED_600.signum();
    let _ = write!(
        report,
        "**What remains unexplained.**\n\n\
         - The paper's two uncontrolled figures ({} and {} µε) differ {:.1}-fold, so they \
           cannot both be node 3's strain on one move; (iv) takes each in turn.\n\
         - {}A one-sided driver acts only while ε > 0 here (E = (Kp/d₁)ε ≥ 0), so it does not \
           cut the deceleration's −ε peak. With a collocated sensor on profile B, that peak \
           changes by: {}.\n\
         - {}\
         - The paper's own move, its θ̈(t), is lost, so the match is of peaks, not of time \
           histories.\n\n",
        paper::TEXT_UNCONTROLLED,
        paper::SIM_UNCONTROLLED,
        paper::SIM_UNCONTROLLED / paper::TEXT_UNCONTROLLED,
        if signs_differ {
            "The text's controlled figures carry the opposite sign to its uncontrolled one, so \
             they may be the peak of the other polarity. "
        } else {
            ""
        },
        if one_sided_negative.is_empty() {
            "no stable case".to_string()
        } else {
            one_sided_negative.join("; ")
        },
        drivers.unwrap_or_default()
    );
}

/// What the table says of the soft collocated loop's stability, from its spectral radii.
fn stability_story(rows: &[Row], unstable: &[String]) -> String {
    let radii = |fast: bool| {
        rows.iter()
            .find(|r| {
                r.reading
                    == Reading {
                        collocated: true,
                        bare_patch: true,
                        fast_loop: fast,
                    }
            })
            .map(|r| (r.radius0, r.radius1))
    };
    let verdict = |r: f64| if r < 1.0 { "stable" } else { "unstable" };
    let mut s = format!(
        "Loops unstable with no delay: {}.",
        if unstable.is_empty() {
            "none".to_string()
        } else {
            unstable.join("; ")
        }
    );
    if let (Some(slow), Some(fast)) = (radii(false), radii(true)) {
        let _ = write!(
            s,
            " The soft collocated loop (i) + (ii) is {} at 1 kHz (ρ = {:.4} with no delay); \
             at {} ms it is {} with no delay (ρ = {:.6}) and {} with one sample of delay \
             (ρ = {:.4}).",
            verdict(slow.0),
            slow.0,
            FAST_STEP * 1e3,
            verdict(fast.0),
            fast.0,
            verdict(fast.1),
            fast.1
        );
    }
    s
}
