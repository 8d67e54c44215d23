rotseq::sequence! {
    pub struct Joint YXY;
}

fn main() {}
