rotseq::sequence! {
    /// A sequence with a mistake.
    pub struct Joint = YXY(plane, elevation, plane);
}

fn main() {}
