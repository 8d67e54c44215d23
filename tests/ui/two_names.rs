rotseq::sequence! {
    /// A sequence with a mistake.
    pub struct Joint = ZXY(flexion, adduction);
}

fn main() {}
