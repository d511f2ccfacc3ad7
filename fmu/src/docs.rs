//! The FMU's `documentation/index.html` and the README's variables table, both generated from
//! the model description so that neither can drift from the interface.

use fmi2_description::{ModelDescription, Variable};
use std::fmt::Write;

/// The fmpy example shown in the documentation and the README: a 90° cycloidal move of the motor.
pub const FMPY_EXAMPLE: &str = r#"import numpy as np
from fmpy import simulate_fmu

T, theta_f = 0.5, np.pi / 2                      # a cycloidal 90-degree move in 0.5 s
t = np.arange(0.0, 1.0 + 1e-9, 1e-3)
acc = np.where(t < T, 2 * np.pi * theta_f / T**2 * np.sin(2 * np.pi * t / T), 0.0)
signals = np.array(list(zip(t, acc)), dtype=[("time", float), ("motor_acceleration", float)])
res = simulate_fmu("target/fmu/FlexibleLinkPiezo.fmu", stop_time=1.0, output_interval=1e-3,
                   input=signals, start_values={"model": 2},
                   output=["strain", "tip_deflection", "motor_angle"])
print("peak |strain|:", abs(res["strain"]).max(), " final angle:", res["motor_angle"][-1])"#;

/// Escapes text for HTML element content and attribute values.
pub fn html_escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&#39;"),
            _ => out.push(c),
        }
    }
    out
}

/// Escapes text for a Markdown table cell.
fn md_cell(s: &str) -> String {
    s.replace('|', "\\|").replace('\n', " ")
}

fn opt(s: &Option<String>) -> &str {
    s.as_deref().unwrap_or("")
}

/// The Markdown table of all variables (inputs, outputs, parameters, calculated parameters, others).
pub fn markdown_table(md: &ModelDescription) -> String {
    let mut out = String::new();
    out.push_str("| name | causality | variability | type | unit | start | description |\n");
    out.push_str("|---|---|---|---|---|---|---|\n");
    for v in md.variables_for_display() {
        let _ = writeln!(
            out,
            "| `{}` | {} | {} | {} | {} | {} | {} |",
            md_cell(&v.name),
            v.causality,
            v.variability,
            v.type_name,
            md_cell(opt(&v.unit)),
            md_cell(opt(&v.start)),
            md_cell(&v.description)
        );
    }
    out
}

fn html_row(out: &mut String, v: &Variable) {
    let range = match (&v.min, &v.max) {
        (None, None) => String::new(),
        (a, b) => format!("[{}, {}]", opt(a), opt(b)),
    };
    let _ = writeln!(
        out,
        "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td class=\"start\">{}</td><td>{}</td><td class=\"desc\">{}</td></tr>",
        html_escape(&v.name),
        v.value_reference,
        html_escape(&v.causality),
        html_escape(&v.variability),
        html_escape(&v.type_name),
        html_escape(opt(&v.unit)),
        html_escape(opt(&v.start)),
        html_escape(&range),
        html_escape(&v.description)
    );
}

/// The interfaces the description declares, as the page names them.
fn interfaces(md: &ModelDescription) -> &'static str {
    if md.has_model_exchange {
        "Co-Simulation and Model Exchange"
    } else {
        "Co-Simulation"
    }
}

/// The whole `documentation/index.html`: `overview` (an HTML fragment the package supplies)
/// after the description's own text.
pub fn index_html(md: &ModelDescription, overview: Option<&str>) -> String {
    let title = if md.model_name.is_empty() {
        "FMU".to_string()
    } else {
        md.model_name.clone()
    };
    let mut h = String::new();
    let _ = write!(
        h,
        r#"<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<title>{t} — FMI 2.0 {kind} FMU</title>
<style>
body {{ font-family: sans-serif; max-width: 70em; margin: 2em auto; padding: 0 1em; line-height: 1.4; }}
table {{ border-collapse: collapse; }}
th, td {{ border: 1px solid #bbb; padding: 0.2em 0.5em; text-align: left; vertical-align: top; }}
th {{ background: #eee; }}
td.start {{ min-width: 5em; max-width: 10em; overflow-wrap: anywhere; }}
td.desc {{ min-width: 16em; }}
pre {{ background: #f6f6f6; padding: 0.8em; overflow-x: auto; }}
</style>
</head>
<body>
<h1>{t}</h1>
<p>{d}</p>
"#,
        t = html_escape(&title),
        d = html_escape(&md.description),
        kind = interfaces(md)
    );
    // The package's own overview (`[package.metadata.fmu] overview`), if it has one; otherwise
    // the description's text above says what the FMU is.
    if let Some(overview) = overview {
        h.push_str(overview);
    }

    h.push_str("<h2>Interface</h2>\n<table>\n");
    let mut row = |k: &str, v: &str| {
        let _ = writeln!(h, "<tr><th>{}</th><td>{}</td></tr>", k, html_escape(v));
    };
    row("FMI version", &md.fmi_version);
    row("Type", interfaces(md));
    row("modelIdentifier", opt(&md.cs_model_identifier));
    row("GUID", &md.guid);
    if let Some(v) = &md.version {
        row("Version", v);
    }
    if let Some(g) = &md.generation_tool {
        row("Generation tool", g);
    }
    row("Platform", "linux64 (binaries/linux64/)");
    if let Some(de) = &md.default_experiment {
        let s = format!(
            "start {} s, stop {} s, step {} s",
            de.start_time.as_deref().unwrap_or("?"),
            de.stop_time.as_deref().unwrap_or("?"),
            de.step_size.as_deref().unwrap_or("?")
        );
        row("Default experiment", &s);
    }
    for (k, v) in &md.cs_flags {
        row(k, v);
    }
    h.push_str("</table>\n");

    if !md.log_categories.is_empty() {
        h.push_str("<h3>Log categories</h3>\n<ul>\n");
        for (n, d) in &md.log_categories {
            let _ = writeln!(
                h,
                "<li><code>{}</code>: {}</li>",
                html_escape(n),
                html_escape(d)
            );
        }
        h.push_str("</ul>\n");
    }

    let _ = writeln!(
        h,
        "<h2>Variables</h2>\n<p>{} variables.</p>\n<table>\n<tr><th>name</th><th>value reference</th><th>causality</th><th>variability</th><th>type</th><th>unit</th><th>start</th><th>range</th><th>description</th></tr>",
        md.variables.len()
    );
    for v in md.variables_for_display() {
        html_row(&mut h, v);
    }
    h.push_str("</table>\n");

    let _ = write!(
        h,
        r#"<h2>How to use it with fmpy</h2>
<p>Install fmpy (<code>pip install fmpy</code>), then simulate with an input table. The example
moves the motor through 90&deg; with a cycloidal acceleration profile and reads the gauge strain:</p>
<pre><code>{}</code></pre>
<p>For closed-loop control, step the FMU yourself with <code>fmpy.fmi2.FMU2Slave</code>:
read <code>strain</code> after each <code>doStep</code>, set <code>actuator_voltage</code> (for
proportional control <i>E</i> = (<i>K</i><sub>p</sub>/<i>d</i><sub>1</sub>)&middot;strain),
and set <code>motor_acceleration</code> before the next step. <code>fmpy.dump</code> lists
the variables above.</p>
</body>
</html>
"#,
        html_escape(FMPY_EXAMPLE)
    );
    h
}

/// The README's markers around the generated variables table.
pub const README_BEGIN: &str =
    "<!-- variables:begin (generated by `cargo fmu variables --write-readme`) -->";
/// The end marker of the generated variables table.
pub const README_END: &str = "<!-- variables:end -->";

/// README.md with the generated variables table put between its markers.
pub fn readme_with_table(readme: &str, table: &str) -> Result<String, String> {
    let b = readme
        .find(README_BEGIN)
        .ok_or("README.md has no variables:begin marker")?;
    let e = readme
        .find(README_END)
        .ok_or("README.md has no variables:end marker")?;
    if e < b {
        return Err("README.md: variables:end comes before variables:begin".into());
    }
    Ok(format!(
        "{}{}\n{}{}",
        &readme[..b],
        README_BEGIN,
        table,
        &readme[e..]
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    const MD: &str = r#"<fmiModelDescription fmiVersion="2.0" modelName="M&amp;N" guid="{g}"
      description="desc &lt;b&gt;">
      <CoSimulation modelIdentifier="M" canGetAndSetFMUstate="true"/>
      <ModelVariables>
        <ScalarVariable name="p" valueReference="2" causality="parameter" variability="fixed"
            description="a | pipe"><Real unit="m" start="0.35"/></ScalarVariable>
        <ScalarVariable name="in" valueReference="1" causality="input" description="x &lt; y">
            <Real unit="V" start="0"/></ScalarVariable>
      </ModelVariables></fmiModelDescription>"#;

    #[test]
    fn escapes_html() {
        assert_eq!(
            html_escape(r#"a<b>&"c"'"#),
            "a&lt;b&gt;&amp;&quot;c&quot;&#39;"
        );
    }

    #[test]
    fn html_has_every_variable_escaped_and_no_raw_markup_from_the_xml() {
        let md = ModelDescription::parse(MD).unwrap();
        let h = index_html(&md, None);
        assert!(!h.contains("<h2>What the model is"));
        assert!(index_html(&md, Some("<h2>What the model is</h2>"))
            .contains("<h2>What the model is</h2>"));
        assert!(h.contains("<title>M&amp;N — FMI 2.0 Co-Simulation FMU"));
        let both = ModelDescription::parse(&MD.replace(
            "<CoSimulation",
            "<ModelExchange modelIdentifier=\"M\"/><CoSimulation",
        ))
        .unwrap();
        assert!(index_html(&both, None).contains("<td>Co-Simulation and Model Exchange</td>"));
        assert!(h.contains("desc &lt;b&gt;"));
        assert!(!h.contains("desc <b>"));
        assert!(h.contains("<code>p</code></td><td>2</td><td>parameter</td><td>fixed</td><td>Real</td><td>m</td><td class=\"start\">0.35</td>"));
        assert!(h.contains("<code>in</code></td><td>1</td><td>input</td>"));
        assert!(h.contains("x &lt; y"));
        assert!(h.contains("{g}"));
        assert!(h.contains("canGetAndSetFMUstate"));
        assert!(h.contains("simulate_fmu"));
        // The input comes before the parameter although it is second in the document.
        assert!(h.find("<code>in</code>").unwrap() < h.find("<code>p</code>").unwrap());
        assert!(h.trim_end().ends_with("</html>"));
    }

    #[test]
    fn markdown_table_rows_and_escaping() {
        let md = ModelDescription::parse(MD).unwrap();
        let t = markdown_table(&md);
        let lines: Vec<&str> = t.lines().collect();
        assert_eq!(lines.len(), 4, "{t}");
        assert_eq!(
            lines[2],
            "| `in` | input | continuous | Real | V | 0 | x < y |"
        );
        assert_eq!(
            lines[3],
            "| `p` | parameter | fixed | Real | m | 0.35 | a \\| pipe |"
        );
    }

    #[test]
    fn readme_table_is_replaced_between_markers_only() {
        let readme = format!("# T\nintro\n{README_BEGIN}\nold table\n{README_END}\nafter\n");
        let new = readme_with_table(&readme, "| a |\n").unwrap();
        assert_eq!(
            new,
            format!("# T\nintro\n{README_BEGIN}\n| a |\n{README_END}\nafter\n")
        );
        assert!(readme_with_table("no markers", "x").is_err());
    }

    /// The README shows the same fmpy example as the FMU's documentation (tests/python runs it).
    #[test]
    fn readme_has_the_fmpy_example() {
        let root = crate::build::workspace_root();
        let readme = std::fs::read_to_string(root.join("README.md")).unwrap();
        assert!(
            readme.contains(&format!("```python\n{FMPY_EXAMPLE}\n```")),
            "README.md's fmpy example differs from docs::FMPY_EXAMPLE"
        );
    }

    /// The README's table is the one generated from the repository's modelDescription.xml.
    #[test]
    fn readme_table_matches_model_description() {
        let root = crate::build::workspace_root();
        let (_, md) = crate::build::read_description(&root).expect("the plant's description");
        let readme = std::fs::read_to_string(root.join("README.md")).unwrap();
        let expected = readme_with_table(&readme, &markdown_table(&md)).unwrap();
        assert!(
            readme == expected,
            "README.md's variables table is out of date: run `cargo fmu variables --write-readme`"
        );
    }
}
