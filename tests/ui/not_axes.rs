rotseq::sequence! {
    /// A sequence with a mistake.
    pub struct Joint = 123;
}

fn main() {}
