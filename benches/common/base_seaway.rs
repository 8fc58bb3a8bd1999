// The seaway part as today's main (8cad07c) runs it, through its public API: per condition,
// the configuration, model, stations, components and `stats::condition_moments` (what its
// private `Mission::run_condition` does for a model regime). `benches/compare-main.sh`
// substitutes this for `seaway_part` in a copy of the benches built against main.
pub fn seaway_part(m: &Mission) -> usize {
    use acv_loads::dynamics::Model;
    use acv_loads::environment::{Environment, GridSpec};
    use acv_loads::loads::{StationSpec, Stations};
    use acv_loads::mission::Surface;
    use rayon::prelude::*;
    let (xs, ys) = m.station_lists();
    let spec = StationSpec::List {
        x_from_aft_m: xs,
        y_m: ys,
    };
    let out: Vec<_> = m
        .conditions()
        .par_iter()
        .map(|c| {
            let cfg = m.configuration(c);
            let model = Model::new(&cfg);
            let st = Stations::new(&cfg, &spec).expect("stations");
            let Surface::Sea { rule, .. } = &m.regimes[c.regime_index].surface else {
                panic!("sea regimes only");
            };
            let env = Environment::Sea(rule.spectrum(c.hs_m).expect("spectrum"));
            let comps = env
                .components(c.speed_mps, c.heading_deg.to_radians(), &GridSpec::default())
                .expect("components");
            let ch = acv_loads::mission::run::hard_point_channels(m, &cfg);
            acv_loads::stats::condition_moments(&model, &comps, &ch, Some(&st))
        })
        .collect();
    out.len()
}
