rotseq::sequence! {}

fn main() {}
