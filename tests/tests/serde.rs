//! The `serde` feature: names for sequences and forms, plain data for the
//! results.

use rotseq::{Angles, Decomposition, Form, Sequence, SequenceKind, VectorExtrinsic, Yzy};

#[test]
fn names_round_trip_and_bad_names_are_errors() {
    let json = serde_json::to_string(&(SequenceKind::Zxy, Form::VectorIntrinsic)).unwrap();
    assert_eq!(json, r#"["ZXY","vector-intrinsic"]"#);
    let back: (SequenceKind, Form) = serde_json::from_str(r#"["zxy","VECTOR-INTRINSIC"]"#).unwrap();
    assert_eq!(back, (SequenceKind::Zxy, Form::VectorIntrinsic));
    let err = serde_json::from_str::<SequenceKind>(r#""XXY""#).unwrap_err();
    assert!(err.to_string().contains("expected three axes"), "{err}");
}

#[test]
fn decomposition_round_trips() {
    let m = Yzy::compose_rows(VectorExtrinsic, Angles::new(0.1, 0.0, 0.2));
    let d = Yzy::decompose(VectorExtrinsic, &m).unwrap();
    let json = serde_json::to_string(&d).unwrap();
    assert!(json.contains("Locked"), "{json}");
    let back: Decomposition<f64> = serde_json::from_str(&json).unwrap();
    assert_eq!(back, d);
}
