rotseq::sequence! {
    /// A sequence with a mistake.
    pub struct Joint = XYW;
}

fn main() {}
