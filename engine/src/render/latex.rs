//! LaTeX, in the look of eq. 1.9: `c(\theta)` shorthand or `\cos\theta`.

use super::{Names, axis_letter, frame_word, poly_with, product_parts};
use crate::derive::{Derivation, EntryRef, LockAt, MiddleTrig};
use crate::rates::Inverse;
use crate::symbolic::{Arg, Factor, Mat3, Poly, Symbol, VelocityFrame};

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
    // TeX ignores the space between factors: words need a visible product.
    let times = if names.are_words() { r" \cdot " } else { " " };
    poly_with(p, times, |f, k| match f {
        Factor::Sin(a) => trig("sin", a, k, style, names),
        Factor::Cos(a) => trig("cos", a, k, style, names),
        Factor::Entry(r, c) if k == 1 => format!("t_{{{}{}}}", r + 1, c + 1),
        Factor::Entry(r, c) => format!("t_{{{}{}}}^{{{k}}}", r + 1, c + 1),
        Factor::Sym(s) if k == 1 => symbol(*s, names),
        Factor::Sym(s) => format!("{}^{{{k}}}", symbol(*s, names)),
    })
}

/// A rate symbol: `\dot{\phi}`, `\ddot{\phi}`, `\omega_{m,x}`.
pub fn symbol(s: Symbol, names: &Names) -> String {
    match s {
        Symbol::Rate(a) => format!("\\dot{{{}}}", names.latex[a.index()]),
        Symbol::Accel(a) => format!("\\ddot{{{}}}", names.latex[a.index()]),
        Symbol::Omega(frame, i) => {
            format!("\\omega_{{{},{}}}", &frame_word(frame)[..1], axis_letter(i))
        }
    }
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

fn value(v: LockAt) -> &'static str {
    match v {
        LockAt::HalfPi => "\\frac{\\pi}{2}",
        LockAt::MinusHalfPi => "-\\frac{\\pi}{2}",
        LockAt::Zero => "0",
        LockAt::Pi => "\\pi",
    }
}

/// The product the matrix is: `T = R_z(\psi) R_y(\theta) R_x(\phi)`.
pub fn product(d: &Derivation, names: &Names) -> String {
    let (lhs, r, factors) = product_parts(d);
    let fs: Vec<String> = factors
        .iter()
        .map(|(axis, a)| format!("{r}_{axis}({})", names.latex[a.index()]))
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
    v.push(match d.middle_trig {
        MiddleTrig::SineLike => {
            format!("{n2} = \\operatorname{{atan2}}\\left({mid}, {hyp}\\right)")
        }
        MiddleTrig::CosineLike => {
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
            value(l.at),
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

fn inverse_rate(inv: &Inverse, i: usize, lock: &Factor, style: Style, names: &Names) -> String {
    let divisor = poly(&Poly::factor(lock.clone()), style, names);
    let (whole, over) = (&inv.whole[i], &inv.over[i]);
    let frac = format!("\\frac{{{}}}{{{divisor}}}", poly(over, style, names));
    match (whole.is_zero(), over.is_zero()) {
        (_, true) => poly(whole, style, names),
        (true, false) => frac,
        (false, false) => format!("{} + {frac}", poly(whole, style, names)),
    }
}

/// The rate equations, each a display formula body: w_m = E_m (rates),
/// w_f = E_f (rates), the angle rates from w_m and from w_f with the
/// singular factor as the one divisor, alpha_m, and where it is singular.
pub fn rate_equations(d: &Derivation, style: Style, names: &Names) -> Vec<String> {
    let r = &d.rates;
    let rates_vec = format!(
        "\\begin{{bmatrix}} {} \\end{{bmatrix}}",
        (0..3)
            .map(|i| symbol(crate::rates::RATES[i], names))
            .collect::<Vec<_>>()
            .join(" \\\\ ")
    );
    let lock = poly(&Poly::factor(r.lock_factor.clone()), style, names);
    let det = |sign: i64| {
        if sign < 0 {
            format!("-{lock}")
        } else {
            lock.clone()
        }
    };
    let mut v = vec![
        format!(
            "\\omega_m = E_m {rates_vec} = {} {rates_vec}, \\quad \\det E_m = {}",
            matrix(&r.e_moving, style, names),
            det(r.det_moving_sign)
        ),
        format!(
            "\\omega_f = E_f {rates_vec} = {} {rates_vec}, \\quad \\det E_f = {}",
            matrix(&r.e_fixed, style, names),
            det(r.det_fixed_sign)
        ),
    ];
    for frame in [VelocityFrame::Moving, VelocityFrame::Fixed] {
        let inv = r.inverse(frame);
        let lines: Vec<String> = (0..3)
            .map(|i| {
                format!(
                    "{} &= {}",
                    symbol(crate::rates::RATES[i], names),
                    inverse_rate(inv, i, &r.lock_factor, style, names)
                )
            })
            .collect();
        v.push(format!(
            "\\text{{from }} \\omega_{}: \\begin{{aligned}} {} \\end{{aligned}}",
            &frame_word(frame)[..1],
            lines.join(" \\\\ ")
        ));
    }
    let alpha: Vec<String> = r
        .alpha_moving
        .iter()
        .enumerate()
        .map(|(i, p)| {
            format!(
                "\\alpha_{{m,{}}} &= {}",
                axis_letter(i as u8),
                poly(p, style, names)
            )
        })
        .collect();
    v.push(format!(
        "\\begin{{aligned}} {} \\end{{aligned}}",
        alpha.join(" \\\\ ")
    ));
    v.push(format!("\\text{{singular where }} {lock} = 0"));
    v
}

/// The rate equations as a LaTeX fragment, like [`derivation`].
pub fn rates(d: &Derivation, style: Style, names: &Names) -> String {
    let mut out = format!(
        "% {} ({}) rates, generated by rotseq\n",
        d.sequence,
        d.form.label()
    );
    for e in rate_equations(d, style, names) {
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
