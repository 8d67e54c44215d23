rotseq::sequence! {
    pub struct Hip = ZXY;
    pub struct Knee = ZXY;
}

fn main() {}
