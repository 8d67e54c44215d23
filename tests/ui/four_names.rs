rotseq::sequence! {
    pub struct Joint = ZXY(a, b, c, d);
}

fn main() {}
