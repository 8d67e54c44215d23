rotseq::sequence! {
    pub struct Joint = ZXZX(a, b, c);
}

// The bad definition still leaves a type behind, so its uses add no errors.
fn main() {
    let _joint = Joint;
}
