rotseq::sequence! {
    /// A sequence with a mistake.
    pub struct Joint = XXY;
}

fn main() {}
