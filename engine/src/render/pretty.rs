//! The aligned, readable layout of a derivation, as in the snapshots.
//!
//! The matrix with short names (`cθ·cψ`), then the inverse and singular
//! formulas. Snapshots and the Markdown pages
//! use it; it reads without any script.

use super::{Names, arg_text, axis_letter, frame_word, poly_with, product_parts, text};
use crate::derive::{Derivation, MiddleTrig};
use crate::symbolic::{Arg, Factor, Mat3, Poly, Symbol};

fn short_refs(names: &Names) -> [&str; 3] {
    [&names.short[0], &names.short[1], &names.short[2]]
}

fn trig(f: &str, a: &Arg, names: &Names) -> String {
    let refs = short_refs(names);
    match a.single() {
        Some(x) if refs[x.index()].chars().count() == 1 => format!("{f}{}", refs[x.index()]),
        _ => format!("{f}({})", arg_text(a, &refs).replace(' ', "")),
    }
}

/// A rate symbol with short names: `dφ`, `ddφ`, `ω_mx`, `ω_fz`.
pub fn symbol(s: Symbol, names: &Names) -> String {
    match s {
        Symbol::Rate(a) => format!("d{}", names.short[a.index()]),
        Symbol::Accel(a) => format!("dd{}", names.short[a.index()]),
        Symbol::Omega(frame, i) => format!("ω_{}{}", &frame_word(frame)[..1], axis_letter(i)),
    }
}

/// A polynomial with short names: `-sφ·sθ·sψ + cφ·cψ`.
pub fn poly(p: &Poly, names: &Names) -> String {
    poly_with(p, "·", |f, k| {
        let base = match f {
            Factor::Sin(a) => trig("s", a, names),
            Factor::Cos(a) => trig("c", a, names),
            Factor::Entry(r, c) => format!("t{}{}", r + 1, c + 1),
            Factor::Sym(s) => symbol(*s, names),
        };
        if k == 1 { base } else { format!("{base}^{k}") }
    })
}

/// The matrix, one row a line between bars, columns aligned.
pub fn matrix(m: &Mat3, names: &Names) -> String {
    let cells: Vec<Vec<String>> = m
        .rows
        .iter()
        .map(|r| r.iter().map(|p| poly(p, names)).collect())
        .collect();
    let width = |j: usize| {
        cells
            .iter()
            .map(|r| r[j].chars().count())
            .max()
            .unwrap_or(0)
    };
    let widths = [width(0), width(1), width(2)];
    let mut out = String::new();
    for r in &cells {
        out.push('|');
        for (j, c) in r.iter().enumerate() {
            let pad = widths[j] - c.chars().count();
            out.push_str("  ");
            out.push_str(c);
            out.push_str(&" ".repeat(pad));
        }
        out.push_str("  |\n");
    }
    out
}

/// `T = Rz(ψ) Ry(θ) Rx(φ)`: the product the matrix is.
pub fn product(d: &Derivation, names: &Names) -> String {
    let (lhs, r, factors) = product_parts(d);
    let fs: Vec<String> = factors
        .iter()
        .map(|(axis, a)| format!("{r}{axis}({})", names.short[a.index()]))
        .collect();
    format!("{lhs} = {}", fs.join(" "))
}

/// The range line: `θ in [-π/2, π/2]; φ, ψ in (-π, π]`.
pub fn ranges(d: &Derivation, names: &Names) -> String {
    let [n1, n2, n3] = short_refs(names);
    let r2 = match d.middle_trig {
        MiddleTrig::SineLike => "[-π/2, π/2]",
        MiddleTrig::CosineLike => "[0, π]",
    };
    format!("{n2} in {r2}; {n1}, {n3} in (-π, π]")
}

/// The whole derivation in the aligned layout.
pub fn derivation(d: &Derivation, names: &Names) -> String {
    let refs = short_refs(names);
    let mut out = format!(
        "{} ({})\n{}\n\n",
        d.sequence,
        d.form.label(),
        product(d, names)
    );
    out.push_str(&matrix(&d.matrix, names));
    out.push_str(&format!(
        "\ninverse, in evaluation order ({}):\n",
        ranges(d, names)
    ));
    for l in text::inverse_lines(d, names) {
        out.push_str(&l);
        out.push('\n');
    }
    let singular = match d.middle_trig {
        MiddleTrig::SineLike => "cos",
        MiddleTrig::CosineLike => "sin",
    };
    for (l, line) in d.locks.iter().zip(text::lock_lines(d, names)) {
        out.push_str(&format!(
            "\ngimbal lock at {} = {} ({singular} {} = 0): the matrix depends on {} alone\n",
            refs[1],
            l.at.text().replace("pi", "π"),
            refs[1],
            arg_text(&l.combination, &refs)
        ));
        out.push_str(&matrix(&l.reduced, names));
        out.push_str(&line);
        out.push_str(&format!(
            "\ndecomposition there: {} = 0, {} = {}\n",
            names.text[2],
            names.text[0],
            arg_text(&l.combination, &names.text_refs())
        ));
    }
    out
}

/// The rates of a derivation in the aligned layout: E_m and E_f with their
/// determinants (the lock factor), then the `--rates` text lines.
pub fn rates(d: &Derivation, names: &Names) -> String {
    let r = &d.rates;
    let [n1, n2, n3] = short_refs(names);
    let lock = poly(&Poly::factor(r.lock_factor.clone()), names);
    let det = |sign: i64| {
        if sign < 0 {
            format!("-{lock}")
        } else {
            lock.clone()
        }
    };
    let mut out = format!(
        "ω_m = E_m (d{n1}, d{n2}, d{n3}), det E_m = {}\n",
        det(r.det_moving_sign)
    );
    out.push_str(&matrix(&r.e_moving, names));
    out.push_str(&format!(
        "ω_f = E_f (d{n1}, d{n2}, d{n3}), det E_f = {}\n",
        det(r.det_fixed_sign)
    ));
    out.push_str(&matrix(&r.e_fixed, names));
    out.push_str(&format!("dE_m/dt\n{}", matrix(&r.de_moving, names)));
    out.push('\n');
    out.push_str(&text::rates(d, names));
    out.push_str("\nthe angle rates from omega_fixed:\n");
    for i in 0..3 {
        out.push_str(&format!(
            "d{} = {}\n",
            names.text[i],
            text::inverse_rate(&r.from_fixed, i, &r.lock_factor, names)
        ));
    }
    out
}
