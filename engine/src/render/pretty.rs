//! The aligned, readable layout of a derivation, as in the snapshots.
//!
//! The display notation (`cθ·cψ`, `θ = atan2(...)`; see [`Names`]): the
//! matrix with its columns aligned, then the inverse and singular formulas.
//! Snapshots, the Markdown pages and the rustdoc use it; it reads without
//! any script. Nothing is wider than [`WIDTH`] columns where it can be
//! helped: a matrix too wide to align (long angle names) is listed entry by
//! entry, and a long line is broken before a `+` or `-` or after a comma or colon.

use super::{Names, Notation, arg_text, axis_letter, frame_word, poly_with, product_parts};
use crate::derive::{Derivation, LockAt, MiddleTrig};
use crate::symbolic::{Arg, Factor, Mat3, Poly, Symbol};

/// The widest a line of the layout should be, in characters: a terminal's
/// 80 columns, and well inside a rustdoc or GitHub code block.
pub const WIDTH: usize = 80;

/// The display spelling.
struct Display<'a>(&'a Names);

impl Notation for Display<'_> {
    fn names(&self) -> [&str; 3] {
        self.0.display_refs()
    }
    fn poly(&self, p: &Poly) -> String {
        poly(p, self.0)
    }
    fn symbol(&self, s: Symbol) -> String {
        symbol(s, self.0)
    }
    fn alpha(&self, i: u8) -> String {
        format!("α_m{}", axis_letter(i))
    }
    fn value(&self, v: LockAt) -> String {
        v.text().replace("pi", "π")
    }
}

fn trig(f: &str, a: &Arg, names: &Names) -> String {
    let refs = names.display_refs();
    match a.single() {
        Some(x) if refs[x.index()].chars().count() == 1 => format!("{f}{}", refs[x.index()]),
        _ => format!("{f}({})", arg_text(a, &refs).replace(' ', "")),
    }
}

/// A rate symbol: `dφ`, `ddφ`, `ω_mx`, `ω_fz`.
pub fn symbol(s: Symbol, names: &Names) -> String {
    match s {
        Symbol::Rate(a) => format!("d{}", names.display[a.index()]),
        Symbol::Accel(a) => format!("dd{}", names.display[a.index()]),
        Symbol::Omega(frame, i) => format!("ω_{}{}", &frame_word(frame)[..1], axis_letter(i)),
    }
}

/// A polynomial: `-sφ·sθ·sψ + cφ·cψ`.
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

/// `line`, broken into lines of at most `width` characters where it can
/// be: before ` + ` and ` - ` and after `, ` and `: `, the continuation lines
/// indented to just after the first ` = ` (or by four spaces when that is
/// more than half the width). A part longer than the width on its own
/// stays whole. Every line ends in a newline.
pub fn wrap(line: &str, width: usize) -> String {
    let len = |s: &str| s.chars().count();
    if len(line) <= width {
        return format!("{line}\n");
    }
    let indent = match line.find(" = ") {
        Some(i) if len(&line[..i]) + 3 <= width / 2 => len(&line[..i]) + 3,
        _ => 4,
    };
    // Pieces: a break may come before each ` + `/` - `, after each `, `/`: `.
    let mut pieces: Vec<String> = Vec::new();
    let mut cur = String::new();
    let mut rest = line;
    while !rest.is_empty() {
        if rest.starts_with(" + ") || rest.starts_with(" - ") {
            pieces.push(std::mem::take(&mut cur));
            cur.push_str(&rest[..3]);
            rest = &rest[3..];
        } else if let Some(r) = rest.strip_prefix(", ").or_else(|| rest.strip_prefix(": ")) {
            cur.push_str(&rest[..2]);
            pieces.push(std::mem::take(&mut cur));
            rest = r;
        } else {
            let c = rest.chars().next().expect("rest is not empty");
            cur.push(c);
            rest = &rest[c.len_utf8()..];
        }
    }
    pieces.push(cur);
    let mut out = String::new();
    let mut now = String::new();
    for p in pieces.into_iter().filter(|p| !p.is_empty()) {
        if !now.trim().is_empty() && len(&now) + len(p.trim_end()) > width {
            out.push_str(now.trim_end());
            out.push('\n');
            now = " ".repeat(indent);
            now.push_str(p.trim_start());
        } else {
            now.push_str(&p);
        }
    }
    out.push_str(now.trim_end());
    out.push('\n');
    out
}

/// Whether `text` (lines of this layout) had to be laid out for the width:
/// a line continued on the next, or a matrix listed entry by entry.
pub fn laid_out_for_width(text: &str) -> bool {
    text.lines().any(|l| {
        l.starts_with(' ')
            || l.split_once(" = ")
                .is_some_and(|(lhs, _)| lhs.ends_with("11") && !lhs.contains(' '))
    })
}

/// The matrix, one row a line between bars, columns aligned; when that
/// would be wider than [`WIDTH`], its entries one a line instead,
/// `{label}IJ = ...` (row I, column J), each wrapped.
pub fn matrix(m: &Mat3, names: &Names, label: &str) -> String {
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
    if 1 + widths.iter().map(|w| w + 2).sum::<usize>() + 3 > WIDTH {
        for (i, r) in cells.iter().enumerate() {
            for (j, c) in r.iter().enumerate() {
                out.push_str(&wrap(&format!("{label}{}{} = {c}", i + 1, j + 1), WIDTH));
            }
        }
        return out;
    }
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
        .map(|(axis, a)| format!("{r}{axis}({})", names.display[a.index()]))
        .collect();
    format!("{lhs} = {}", fs.join(" "))
}

/// The range line: `θ in [-π/2, π/2]; φ, ψ in (-π, π]`.
pub fn ranges(d: &Derivation, names: &Names) -> String {
    let [n1, n2, n3] = names.display_refs();
    let r2 = match d.middle_trig {
        MiddleTrig::SineLike => "[-π/2, π/2]",
        MiddleTrig::CosineLike => "[0, π]",
    };
    format!("{n2} in {r2}; {n1}, {n3} in (-π, π]")
}

/// The three angle lines in evaluation order (a2, a3, a1), each wrapped:
/// `θ = atan2(t31, hypot(t21, t11))`.
pub fn inverse_lines(d: &Derivation, names: &Names) -> String {
    super::inverse_lines(d, &Display(names))
        .iter()
        .map(|l| wrap(l, WIDTH))
        .collect()
}

/// The two lock lines: `lock θ = π/2: φ + ψ = atan2(t12, t22)`.
pub fn lock_lines(d: &Derivation, names: &Names) -> [String; 2] {
    super::lock_lines(d, &Display(names))
}

/// The whole derivation in the aligned layout.
pub fn derivation(d: &Derivation, names: &Names) -> String {
    let refs = names.display_refs();
    let mut out = format!(
        "{} ({})\n{}\n\n",
        d.sequence,
        d.form.label(),
        product(d, names)
    );
    out.push_str(&matrix(&d.matrix, names, "t"));
    out.push('\n');
    out.push_str(&wrap(
        &format!("inverse, in evaluation order ({}):", ranges(d, names)),
        WIDTH,
    ));
    out.push_str(&inverse_lines(d, names));
    let singular = match d.middle_trig {
        MiddleTrig::SineLike => "cos",
        MiddleTrig::CosineLike => "sin",
    };
    for (l, line) in d.locks.iter().zip(lock_lines(d, names)) {
        out.push('\n');
        out.push_str(&wrap(
            &format!(
                "gimbal lock at {} = {} ({singular} {} = 0): the matrix depends on {} alone",
                refs[1],
                Display(names).value(l.at),
                refs[1],
                arg_text(&l.combination, &refs)
            ),
            WIDTH,
        ));
        out.push_str(&matrix(&l.reduced, names, "t"));
        out.push_str(&wrap(&line, WIDTH));
        out.push_str(&wrap(
            &format!(
                "decomposition there: {} = 0, {} = {}",
                refs[2],
                refs[0],
                arg_text(&l.combination, &refs)
            ),
            WIDTH,
        ));
    }
    out
}

/// The rate lines in the display notation, each wrapped: `ω_mx = ...`,
/// the angle rates `dφ = ...` from ω_m, `α_mx = ...`, and where they are
/// singular.
pub fn rate_lines(d: &Derivation, names: &Names) -> String {
    super::rate_lines(d, &Display(names))
        .lines()
        .map(|l| wrap(l, WIDTH))
        .collect()
}

/// The rates of a derivation in the aligned layout: E_m and E_f with their
/// determinants (the lock factor), dE_m, the rate lines, and the angle
/// rates from ω_f.
pub fn rates(d: &Derivation, names: &Names) -> String {
    let r = &d.rates;
    let [n1, n2, n3] = names.display_refs();
    let lock = poly(&Poly::factor(r.lock_factor.clone()), names);
    let det = |sign: i64| {
        if sign < 0 {
            format!("-{lock}")
        } else {
            lock.clone()
        }
    };
    let mut out = wrap(
        &format!(
            "ω_m = E_m (d{n1}, d{n2}, d{n3}), det E_m = {}",
            det(r.det_moving_sign)
        ),
        WIDTH,
    );
    out.push_str(&matrix(&r.e_moving, names, "E_m"));
    out.push_str(&wrap(
        &format!(
            "ω_f = E_f (d{n1}, d{n2}, d{n3}), det E_f = {}",
            det(r.det_fixed_sign)
        ),
        WIDTH,
    ));
    out.push_str(&matrix(&r.e_fixed, names, "E_f"));
    out.push_str(&format!("dE_m/dt\n{}", matrix(&r.de_moving, names, "dE_m")));
    out.push('\n');
    out.push_str(&rate_lines(d, names));
    out.push_str("\nthe angle rates from ω_f:\n");
    for (i, s) in crate::rates::RATES.iter().enumerate() {
        out.push_str(&wrap(
            &format!(
                "{} = {}",
                symbol(*s, names),
                super::inverse_rate(&r.from_fixed, i, &r.lock_factor, &Display(names))
            ),
            WIDTH,
        ));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sequence::{Form, Sequence};

    #[test]
    fn short_lines_are_left_alone() {
        assert_eq!(wrap("a = b + c", 80), "a = b + c\n");
    }

    #[test]
    fn long_lines_break_before_signs_and_after_commas() {
        // At 38 columns the first two terms fit (35 characters), the third
        // does not; the continuation starts under the first term (column
        // 12) and holds the last two (37 characters).
        let line = "left_side = aaaaaaaaaa + bbbbbbbbbb - cccccccccc + dddddddddd";
        assert_eq!(
            wrap(line, 38),
            "left_side = aaaaaaaaaa + bbbbbbbbbb\n            - cccccccccc + dddddddddd\n"
        );
        assert_eq!(
            wrap("f = atan2(xxxxxxxxxxxxxxxx, yyyyyyyyyyyyyyyy)", 30),
            "f = atan2(xxxxxxxxxxxxxxxx,\n    yyyyyyyyyyyyyyyy)\n"
        );
        // A part that does not fit on its own stays whole.
        assert_eq!(
            wrap("x = zzzzzzzzzzzzzzzzzzzzzzzz", 10),
            "x = zzzzzzzzzzzzzzzzzzzzzzzz\n"
        );
    }

    fn long_names() -> Names {
        Names::custom(["plane_of_elevation", "elevation", "axial_rotation"].map(String::from))
    }

    #[test]
    fn long_names_list_the_matrix_and_stay_within_the_width() {
        let d = Derivation::new(Sequence::parse("YXY").unwrap(), Form::FrameIntrinsic).unwrap();
        let n = long_names();
        let m = matrix(&d.matrix, &n, "t");
        // Row-major entries, one each, none the aligned matrix's bars.
        let heads: Vec<&str> = m
            .lines()
            .filter(|l| !l.starts_with(' '))
            .map(|l| l.split(" = ").next().unwrap())
            .collect();
        assert_eq!(
            heads,
            [
                "t11", "t12", "t13", "t21", "t22", "t23", "t31", "t32", "t33"
            ]
        );
        assert!(laid_out_for_width(&m));
        // YXY frame intrinsic: t22 = cos(elevation), from Rx alone.
        assert!(m.contains("t22 = c(elevation)\n"), "{m}");
        for text in [derivation(&d, &n), rates(&d, &n)] {
            for l in text.lines() {
                assert!(
                    l.chars().count() <= WIDTH,
                    "{} chars: {l}",
                    l.chars().count()
                );
            }
        }
    }

    #[test]
    fn standard_names_keep_the_aligned_matrix_and_the_display_notation() {
        let d = Derivation::new(Sequence::parse("XYZ").unwrap(), Form::FrameIntrinsic).unwrap();
        let n = Names::standard();
        let text = derivation(&d, &n);
        // Eq. 1.9: t31 = sin(theta), in the display notation.
        assert!(
            text.contains("|  sθ      -sφ·cθ             cφ·cθ              |"),
            "{text}"
        );
        assert!(text.contains("θ = atan2(t31, hypot(t21, t11))\n"), "{text}");
        assert!(
            text.contains("lock θ = π/2: φ + ψ = atan2(t12, t22)\n"),
            "{text}"
        );
        assert!(!laid_out_for_width(&text), "{text}");
        let all = text + &rates(&d, &n);
        for ascii in ["phi", "theta", "psi", "omega", "alpha", "sin(", "cos(", "*"] {
            assert!(!all.contains(ascii), "machine spelling {ascii:?} in\n{all}");
        }
    }
}
