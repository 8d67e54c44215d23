//! LaTeX, in the look of eq. 1.9: `c(\theta)` shorthand or `\cos\theta`.

use super::Names;
use crate::sequence::Rotating;
use crate::solve::{Derivation, EntryRef, MiddleKind, MiddleValue};
use crate::symbolic::{Arg, Factor, Mat3, Poly};

/// Which notation for sine and cosine.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Style {
    /// `c(\theta)`, `s(\phi + \psi)`: the notes' shorthand.
    Shorthand,
    /// `\cos\theta`, `\sin(\phi + \psi)`.
    Trig,
}

fn arg(a: &Arg, names: &Names) -> String {
    let mut s = String::new();
    for (i, &(x, k)) in a.terms().iter().enumerate() {
        if i > 0 {
            s.push_str(if k < 0 { " - " } else { " + " });
        } else if k < 0 {
            s.push('-');
        }
        if k.abs() != 1 {
            s.push_str(&k.abs().to_string());
        }
        s.push_str(&names.latex[x.index()]);
    }
    s
}

fn trig(f: &str, a: &Arg, k: u32, style: Style, names: &Names) -> String {
    let pow = if k == 1 {
        String::new()
    } else {
        format!("^{{{k}}}")
    };
    let inner = arg(a, names);
    match style {
        Style::Shorthand => format!("{}{pow}({inner})", &f[..1]),
        Style::Trig => {
            // `\cos\theta` for a lone Greek letter, parentheses otherwise.
            let bare = a.single().is_some() && inner.starts_with('\\') && !inner.contains('{');
            if bare {
                format!("\\{f}{pow}{inner}")
            } else {
                format!("\\{f}{pow}({inner})")
            }
        }
    }
}

/// A polynomial in LaTeX.
pub fn poly(p: &Poly, style: Style, names: &Names) -> String {
    if p.terms.is_empty() {
        return "0".into();
    }
    let mut out = String::new();
    for (i, t) in p.terms.iter().enumerate() {
        let factors: Vec<String> = t
            .mono
            .powers()
            .map(|(f, k)| match f {
                Factor::Sin(a) => trig("sin", a, k, style, names),
                Factor::Cos(a) => trig("cos", a, k, style, names),
                Factor::Entry(r, c) if k == 1 => format!("t_{{{}{}}}", r + 1, c + 1),
                Factor::Entry(r, c) => format!("t_{{{}{}}}^{{{k}}}", r + 1, c + 1),
            })
            .collect();
        let mag = t.coef.unsigned_abs();
        let body = match (mag, factors.is_empty()) {
            (_, true) => mag.to_string(),
            (1, false) => factors.join(" "),
            (_, false) => format!("{mag} {}", factors.join(" ")),
        };
        match (i, t.coef < 0) {
            (0, true) => out.push('-'),
            (0, false) => {}
            (_, true) => out.push_str(" - "),
            (_, false) => out.push_str(" + "),
        }
        out.push_str(&body);
    }
    out
}

/// `\begin{bmatrix} ... \end{bmatrix}`.
pub fn matrix(m: &Mat3, style: Style, names: &Names) -> String {
    let rows: Vec<String> = m
        .rows
        .iter()
        .map(|r| {
            r.iter()
                .map(|p| poly(p, style, names))
                .collect::<Vec<_>>()
                .join(" & ")
        })
        .collect();
    format!(
        "\\begin{{bmatrix}} {} \\end{{bmatrix}}",
        rows.join(" \\\\ ")
    )
}

fn entry(e: EntryRef) -> String {
    format!(
        "{}t_{{{}{}}}",
        if e.sign < 0 { "-" } else { "" },
        e.row + 1,
        e.col + 1
    )
}

fn value(v: MiddleValue) -> &'static str {
    match v {
        MiddleValue::HalfPi => "\\frac{\\pi}{2}",
        MiddleValue::MinusHalfPi => "-\\frac{\\pi}{2}",
        MiddleValue::Zero => "0",
        MiddleValue::Pi => "\\pi",
    }
}

/// The product the matrix is: `T = R_z(\psi) R_y(\theta) R_x(\phi)`.
pub fn product(d: &Derivation, names: &Names) -> String {
    let (lhs, r) = match d.form.rotating() {
        Rotating::Frame => ("T", "R"),
        Rotating::Vector => ("A", "V"),
    };
    let fs: Vec<String> = d
        .form
        .factors(d.sequence)
        .iter()
        .map(|e| {
            format!(
                "{r}_{}({})",
                e.axis.letter().to_ascii_lowercase(),
                names.latex[e.angle.index()]
            )
        })
        .collect();
    format!("{lhs} = {}", fs.join(" "))
}

/// The equations of a derivation, each a display formula body (no
/// delimiters): the matrix, the three angles in evaluation order, and the
/// two singular cases.
pub fn equations(d: &Derivation, style: Style, names: &Names) -> Vec<String> {
    let [n1, n2, n3] = &names.latex;
    let mut v = vec![format!(
        "{} = {}",
        product(d, names),
        matrix(&d.matrix, style, names)
    )];
    let [s3, c3] = d.a3_pair;
    let bare = |e: EntryRef| format!("t_{{{}{}}}", e.row + 1, e.col + 1);
    let hyp = format!("\\sqrt{{{}^2 + {}^2}}", bare(s3), bare(c3));
    let mid = entry(d.middle);
    v.push(match d.middle_kind {
        MiddleKind::SineLike => {
            format!("{n2} = \\operatorname{{atan2}}\\left({mid}, {hyp}\\right)")
        }
        MiddleKind::CosineLike => {
            format!("{n2} = \\operatorname{{atan2}}\\left({hyp}, {mid}\\right)")
        }
    });
    v.push(format!(
        "{n3} = \\operatorname{{atan2}}\\left({}, {}\\right)",
        entry(s3),
        entry(c3)
    ));
    v.push(format!(
        "{n1} = \\operatorname{{atan2}}\\left({}, {}\\right)",
        poly(&d.a1_sin, style, names),
        poly(&d.a1_cos, style, names)
    ));
    for l in &d.locks {
        v.push(format!(
            "{n2} = {}: \\quad {} = {}, \\quad {} = \\operatorname{{atan2}}\\left({}, {}\\right)",
            value(l.middle),
            product(d, names).split(" = ").next().unwrap_or("T"),
            matrix(&l.reduced, style, names),
            arg(&l.combination, names),
            entry(l.sin),
            entry(l.cos)
        ));
    }
    v
}

/// A LaTeX fragment: a comment line naming the form, then one `\[ ... \]`
/// per equation.
pub fn derivation(d: &Derivation, style: Style, names: &Names) -> String {
    let mut out = format!(
        "% {} ({}), generated by rotseq\n",
        d.sequence,
        d.form.label()
    );
    for e in equations(d, style, names) {
        out.push_str(&format!("\\[ {e} \\]\n"));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sequence::{Form, Sequence};

    #[test]
    fn eq_1_9_look() {
        let d = Derivation::new(Sequence::parse("XYZ").unwrap(), Form::FrameIntrinsic).unwrap();
        let n = Names::standard();
        let e = equations(&d, Style::Shorthand, &n);
        assert!(e[0].starts_with(
            r"T = R_z(\psi) R_y(\theta) R_x(\phi) = \begin{bmatrix} c(\theta) c(\psi) & s(\phi) s(\theta) c(\psi) + c(\phi) s(\psi)"
        ));
        let t = equations(&d, Style::Trig, &n);
        assert!(t[0].contains(r"\cos\theta \cos\psi"));
        assert!(t[4].contains(r"\sin(\phi + \psi)"));
    }
}
