fn main() {
    let args: Vec<String> = std::env::args().collect();
    let a = rotorproof_airframe::builtin(&args[1], &args[2]).unwrap();
    let k = rotorproof_failures::default_max_failures(&a);
    let t = std::time::Instant::now();
    let an = rotorproof_failures::analyze(&a, k).unwrap();
    eprintln!("{:?}", t.elapsed());
    println!("{:?}", an.counts());
    for v in an.compensable() { print!("{} ", v.pattern); }
    println!();
}
