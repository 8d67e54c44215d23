rotseq::sequence! {
    pub struct Joint = YXY(1, 2, 3);
}

fn main() {}
