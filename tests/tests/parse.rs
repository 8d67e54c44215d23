//! Parsing of sequences and forms: the spellings the documentation and the
//! Display and Debug output use parse back, and an error says what was
//! wrong with the given string.

use rotseq::{Form, SequenceKind};

#[test]
fn sequences_parse_in_every_spelling_the_docs_use() {
    for k in SequenceKind::ALL {
        let n = k.name();
        let a: Vec<String> = n.chars().map(String::from).collect();
        let hyphenated = a.join("-");
        for s in [
            n.to_string(),
            n.to_ascii_lowercase(),
            hyphenated.clone(),
            hyphenated.to_ascii_lowercase(),
            format!("  {n} \t"),
            format!(" {} ", hyphenated.to_ascii_lowercase()),
            k.to_string(),
            format!("{k:?}"),
        ] {
            assert_eq!(s.parse::<SequenceKind>(), Ok(k), "`{s}`");
        }
    }
}

fn err(s: &str) -> String {
    s.parse::<SequenceKind>().unwrap_err().to_string()
}

#[test]
fn sequence_errors_say_what_was_wrong() {
    let cases = [
        ("", "it is empty"),
        ("   ", "it is empty"),
        ("XY", "it has 2 axes, a sequence has 3"),
        ("x", "it has 1 axis, a sequence has 3"),
        ("XYZX", "it has 4 axes, a sequence has 3"),
        ("XYW", "`W` (character 3) is not an axis"),
        ("1XY", "`1` (character 1) is not an axis"),
        ("XXY", "axis X follows itself (axes 1 and 2)"),
        ("z-y-y", "axis Y follows itself (axes 2 and 3)"),
        ("Z--X-Y", "two hyphens or a hyphen at an end"),
        ("ZX-Y", "`ZX` between hyphens is not one axis letter"),
    ];
    for (s, want) in cases {
        let e = err(s);
        assert!(
            e.starts_with(&format!("`{s}` is not a sequence: {want}")),
            "`{s}`: {e}"
        );
    }
}

#[test]
fn forms_parse_from_display_debug_and_snake_case() {
    for f in Form::ALL {
        for s in [
            f.to_string(),
            format!("{f:?}"),
            f.to_string().replace('-', "_"),
            format!(" {} ", f.to_string().to_ascii_uppercase()),
        ] {
            assert_eq!(s.parse::<Form>(), Ok(f), "`{s}`");
        }
    }
}

#[test]
fn form_errors_say_what_was_wrong() {
    let cases = [
        ("", "it is empty"),
        ("frame", "it does not say intrinsic or extrinsic"),
        ("intrinsic", "it does not say frame or vector"),
        ("passive", "no form has that name"),
    ];
    for (s, want) in cases {
        let e = s.parse::<Form>().unwrap_err().to_string();
        assert!(
            e.starts_with(&format!("unknown form `{s}`: {want};")),
            "`{s}`: {e}"
        );
    }
}

#[test]
fn transposed_forms_have_transposed_matrices() {
    let a = rotseq::Angles::new(0.3, -0.2, 1.1);
    for k in SequenceKind::ALL {
        for f in Form::ALL {
            let m = k.compose(f, a);
            let t = k.compose(f.transposed(), a);
            assert!((m.transpose() - t).abs().max() < 1e-15, "{k} {f}");
            assert_eq!(f.transposed().transposed(), f);
        }
    }
}
