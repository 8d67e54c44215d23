rotseq::sequence! {
    /// A sequence with a mistake.
    pub struct Joint = XY;
}

fn main() {}
