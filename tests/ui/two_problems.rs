rotseq::sequence! {
    /// A sequence with a mistake.
    pub struct Joint = XXW(a, a, b);
}

fn main() {}
