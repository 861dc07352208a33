fn main() {
    for t in [agaa_bench::Target::Vulkan, agaa_bench::Target::Gl] {
        match agaa_bench::Harness::open(t) {
            Ok(h) => {
                println!("{}", h.gpu().describe());
                let lib = agaa_wgsl::library();
                let rows = vec![vec![0.25, 1.0], vec![1.0, 0.3]];
                println!("{:?}", h.run(&lib, "d_ggx", &rows));
            }
            Err(e) => println!("{t}: {e}"),
        }
    }
}
