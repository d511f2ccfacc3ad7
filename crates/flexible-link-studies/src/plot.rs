//! PNG line plots with plotters' bitmap backend: panels of curves, labelled reference lines
//! (the paper's values) and markers, axes with units, legends.
//!
//! Text needs a TrueType font, read at run time from Debian's `fonts-dejavu-core` package
//! (`/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf`); `DEMO_FONT` names another file.

use plotters::prelude::*;
use plotters::series::DashedLineSeries;
use plotters::style::FontStyle;
use std::path::Path;
use std::sync::OnceLock;

const FONT_FILES: [&str; 3] = [
    "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/TTF/DejaVuSans.ttf",
];

/// Registers the font as "sans-serif" once; an error names the package to install.
pub fn register_font() -> Result<(), String> {
    static DONE: OnceLock<Result<(), String>> = OnceLock::new();
    DONE.get_or_init(|| {
        let candidates: Vec<String> = std::env::var("DEMO_FONT")
            .into_iter()
            .chain(FONT_FILES.iter().map(|s| s.to_string()))
            .collect();
        let (path, bytes) = candidates
            .iter()
            .find_map(|p| std::fs::read(p).ok().map(|b| (p, b)))
            .ok_or_else(|| {
                format!(
                    "no font for the plots: install Debian's fonts-dejavu-core \
                     (apt-get install fonts-dejavu-core) or set DEMO_FONT to a .ttf file; looked at {}",
                    candidates.join(", ")
                )
            })?;
        let bytes: &'static [u8] = Box::leak(bytes.into_boxed_slice());
        plotters::style::register_font("sans-serif", FontStyle::Normal, bytes)
            .map_err(|_| format!("{path} is not a usable TrueType font"))
    })
    .clone()
}

/// Colours that stay apart on white.
pub const PALETTE: [RGBColor; 6] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(255, 127, 14),
    RGBColor(148, 103, 189),
    RGBColor(23, 190, 207),
];
pub const GREY: RGBColor = RGBColor(90, 90, 90);

/// One curve.
pub struct Series {
    pub label: String,
    pub points: Vec<(f64, f64)>,
    pub color: RGBColor,
    pub dashed: bool,
    /// Drawn as dots instead of a line.
    pub dots: bool,
}

impl Series {
    pub fn line(label: impl Into<String>, points: Vec<(f64, f64)>, color: RGBColor) -> Series {
        Series {
            label: label.into(),
            points,
            color,
            dashed: false,
            dots: false,
        }
    }

    pub fn dashed(mut self) -> Series {
        self.dashed = true;
        self
    }

    pub fn dots(mut self) -> Series {
        self.dots = true;
        self
    }
}

/// A reference value drawn across the panel as a dashed line, labelled in the legend.
pub struct Reference {
    pub label: String,
    pub value: f64,
    pub color: RGBColor,
}

/// One set of axes.
pub struct Panel {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    pub series: Vec<Series>,
    /// Horizontal reference lines (y values).
    pub h_refs: Vec<Reference>,
    /// Vertical reference lines (x values).
    pub v_refs: Vec<Reference>,
    pub x_range: Option<(f64, f64)>,
    pub y_range: Option<(f64, f64)>,
    pub legend: SeriesLabelPosition,
}

impl Panel {
    pub fn new(title: impl Into<String>, x_label: &str, y_label: &str) -> Panel {
        Panel {
            title: title.into(),
            x_label: x_label.into(),
            y_label: y_label.into(),
            series: Vec::new(),
            h_refs: Vec::new(),
            v_refs: Vec::new(),
            x_range: None,
            y_range: None,
            legend: SeriesLabelPosition::UpperRight,
        }
    }

    fn ranges(&self) -> ((f64, f64), (f64, f64)) {
        let mut xs = (f64::INFINITY, f64::NEG_INFINITY);
        let mut ys = xs;
        for s in &self.series {
            for &(x, y) in &s.points {
                if x.is_finite() && y.is_finite() {
                    xs = (xs.0.min(x), xs.1.max(x));
                }
            }
        }
        let x_range = self.x_range.unwrap_or(xs);
        for s in &self.series {
            for &(x, y) in &s.points {
                if x >= x_range.0 && x <= x_range.1 && y.is_finite() {
                    ys = (ys.0.min(y), ys.1.max(y));
                }
            }
        }
        for r in &self.h_refs {
            ys = (ys.0.min(r.value), ys.1.max(r.value));
        }
        let y_range = self.y_range.unwrap_or_else(|| {
            let pad = 0.06 * (ys.1 - ys.0).max(1e-12);
            (ys.0 - pad, ys.1 + pad)
        });
        let fix = |r: (f64, f64)| {
            if r.0.is_finite() && r.1.is_finite() && r.1 > r.0 {
                r
            } else {
                (0.0, 1.0)
            }
        };
        (fix(x_range), fix(y_range))
    }
}

/// Draws `panels` stacked vertically into a PNG of `width` × `height` pixels.
pub fn draw(path: &Path, panels: &[Panel], width: u32, height: u32) -> Result<(), String> {
    register_font()?;
    let err = |e: &dyn std::fmt::Display| format!("plot {}: {e}", path.display());
    let root = BitMapBackend::new(path, (width, height)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| err(&e))?;
    let areas = root.split_evenly((panels.len(), 1));
    for (panel, area) in panels.iter().zip(areas) {
        let ((x0, x1), (y0, y1)) = panel.ranges();
        let mut chart = ChartBuilder::on(&area)
            .caption(&panel.title, ("sans-serif", 20))
            .margin(12)
            .x_label_area_size(42)
            .y_label_area_size(70)
            .build_cartesian_2d(x0..x1, y0..y1)
            .map_err(|e| err(&e))?;
        chart
            .configure_mesh()
            .x_desc(&panel.x_label)
            .y_desc(&panel.y_label)
            .label_style(("sans-serif", 14))
            .axis_desc_style(("sans-serif", 16))
            .light_line_style(RGBColor(235, 235, 235))
            .draw()
            .map_err(|e| err(&e))?;
        for r in &panel.h_refs {
            let c = r.color;
            let anno = chart
                .draw_series(DashedLineSeries::new(
                    [(x0, r.value), (x1, r.value)],
                    8,
                    5,
                    c.stroke_width(1),
                ))
                .map_err(|e| err(&e))?;
            if !r.label.is_empty() {
                anno.label(&r.label)
                    .legend(move |(x, y)| PathElement::new([(x, y), (x + 20, y)], c));
            }
        }
        for r in &panel.v_refs {
            let c = r.color;
            let anno = chart
                .draw_series(DashedLineSeries::new(
                    [(r.value, y0), (r.value, y1)],
                    8,
                    5,
                    c.stroke_width(1),
                ))
                .map_err(|e| err(&e))?;
            if !r.label.is_empty() {
                anno.label(&r.label)
                    .legend(move |(x, y)| PathElement::new([(x, y), (x + 20, y)], c));
            }
        }
        for s in &panel.series {
            let c = s.color;
            let pts = s
                .points
                .iter()
                .copied()
                .filter(|&(x, y)| x.is_finite() && y.is_finite() && x >= x0 && x <= x1);
            let anno = if s.dots {
                chart
                    .draw_series(pts.map(|p| Circle::new(p, 4, c.filled())))
                    .map_err(|e| err(&e))?
            } else if s.dashed {
                chart
                    .draw_series(DashedLineSeries::new(pts, 10, 6, c.stroke_width(2)))
                    .map_err(|e| err(&e))?
            } else {
                chart
                    .draw_series(LineSeries::new(pts, c.stroke_width(2)))
                    .map_err(|e| err(&e))?
            };
            if !s.label.is_empty() {
                anno.label(&s.label).legend(move |(x, y)| {
                    PathElement::new([(x, y), (x + 20, y)], c.stroke_width(2))
                });
            }
        }
        let labelled = panel.series.iter().any(|s| !s.label.is_empty())
            || panel.h_refs.iter().any(|r| !r.label.is_empty())
            || panel.v_refs.iter().any(|r| !r.label.is_empty());
        if labelled {
            chart
                .configure_series_labels()
                .position(panel.legend.clone())
                .background_style(WHITE.mix(0.85))
                .border_style(RGBColor(180, 180, 180))
                .label_font(("sans-serif", 13))
                .draw()
                .map_err(|e| err(&e))?;
        }
    }
    root.present().map_err(|e| err(&e))?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Draws a two-panel plot with every element kind; needs the font (fonts-dejavu-core).
    #[test]
    fn draws_a_png_with_text() {
        let dir = std::env::temp_dir().join(format!("demo-plot-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("p.png");
        let mut a = Panel::new("sine", "time t [s]", "strain ε [µε]");
        a.series.push(Series::line(
            "sin",
            (0..100)
                .map(|i| (i as f64 * 0.01, (i as f64 * 0.1).sin()))
                .collect(),
            PALETTE[0],
        ));
        a.series
            .push(Series::line("dots", vec![(0.5, 0.5)], PALETTE[1]).dots());
        a.h_refs.push(Reference {
            label: "paper".into(),
            value: -0.5,
            color: GREY,
        });
        let mut b = Panel::new("dashed", "x [m]", "y [-]");
        b.series
            .push(Series::line("", vec![(0.0, 0.0), (1.0, 1.0)], PALETTE[2]).dashed());
        b.v_refs.push(Reference {
            label: String::new(),
            value: 0.3,
            color: GREY,
        });
        draw(&path, &[a, b], 400, 400).unwrap();
        let bytes = std::fs::read(&path).unwrap();
        assert_eq!(&bytes[1..4], b"PNG");
        assert!(bytes.len() > 2000, "{} bytes", bytes.len());
        let _ = std::fs::remove_dir_all(dir);
    }

    #[test]
    fn ranges_cover_the_data_and_the_references() {
        let mut p = Panel::new("", "", "");
        p.series
            .push(Series::line("", vec![(1.0, 2.0), (3.0, 4.0)], GREY));
        p.h_refs.push(Reference {
            label: String::new(),
            value: -6.0,
            color: GREY,
        });
        let ((x0, x1), (y0, y1)) = p.ranges();
        assert_eq!((x0, x1), (1.0, 3.0));
        assert!(y0 < -6.0 && y1 > 4.0, "{y0} {y1}");
    }
}
