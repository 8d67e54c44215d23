rotseq::sequence! {
    /// A sequence with a mistake.
    pub struct Joint = XYZX;
}

fn main() {}
