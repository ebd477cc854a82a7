use dffp::{scenario, Params, Protocol, World};
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let n: usize = args[1].parse().unwrap();
    let seed: u64 = args[2].parse().unwrap();
    let proto = Protocol::parse(&args[3]).unwrap();
    let s = if n == 0 { scenario::builtin(&args[4]).unwrap() } else { scenario::random::generate(n, seed).unwrap() };
    let p = Params::default();
    let mut w = World::new(&s, proto, &p, seed).unwrap();
    w.run_to_end();
    let r = w.report(None);
    println!("completed {} los {} minsep {:?} t={}", r.completed, r.los_events, r.min_separation_m, w.time_s());
    for (i, d) in w.drones().iter().enumerate() {
        if d.finished_tick.is_none() {
            let spec = &s.drones[i];
            let tgt = spec.route[d.waypoint];
            println!("unfinished {} at {:?} status {:?} target {:?} dist {:.1} vel {:.2}", spec.id, d.craft.pos, d.status, tgt, d.craft.pos.distance(glam::DVec3::from_array(tgt)), d.craft.vel.length());
            for (j, e) in w.drones().iter().enumerate() {
                let dd = e.craft.pos.distance(d.craft.pos);
                if j != i && dd < 100.0 && e.status.airborne() {
                    println!("   near {} at {:.1} m status {:?} pos {:?}", s.drones[j].id, dd, e.status, e.craft.pos);
                }
            }
        }
    }
    // LoS pairs
    for (a, b) in w.separation().collision_pairs() { println!("LoS pair {} {}", s.drones[a].id, s.drones[b].id); }
}
