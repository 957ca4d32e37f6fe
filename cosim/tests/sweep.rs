//! The sweep's designs and draws: factorial nesting and counts, Latin-hypercube stratification,
//! the truncated normal's bounds and moments, reproducible case seeds, the damper scatter's
//! spread, the reconstructed payload inertia, and the percentiles of the summary.
//!
//! The exact comparisons of the inertia plane and the percentiles are of additions,
//! multiplications and divisions of constants, which IEEE 754 rounds the same on every CPU.

use cosim::sweep::{FactorName, Plan, Value, configuration_facts, quantile};

fn plan(text: &str) -> Plan {
    Plan::parse(text, &configuration_facts).unwrap_or_else(|e| panic!("{e}"))
}

fn number(v: &Value) -> f64 {
    match v {
        Value::Number(x) => *x,
        other => panic!("not a number: {other:?}"),
    }
}

#[test]
fn a_factorial_plan_runs_every_combination_with_the_first_factor_slowest() {
    let p = plan(
        "[factors]\ncontrol = [\"skyhook\", \"smc\"]\nmass_kg = { min = 400.0, max = 600.0, levels = 3 }\nfloor_seed = [1, 2]\n",
    );
    let cases = p.cases();
    assert_eq!(cases.len(), 2 * 3 * 2);
    let key = |i: usize| {
        let c = &cases[i];
        (
            c.value(FactorName::Control).clone(),
            number(c.value(FactorName::MassKg)),
            c.value(FactorName::FloorSeed).clone(),
        )
    };
    assert_eq!(key(0), (Value::Text("skyhook".into()), 400.0, Value::Seed(1)));
    assert_eq!(key(1), (Value::Text("skyhook".into()), 400.0, Value::Seed(2)));
    assert_eq!(key(2), (Value::Text("skyhook".into()), 500.0, Value::Seed(1)));
    assert_eq!(key(6), (Value::Text("smc".into()), 400.0, Value::Seed(1)));
    assert_eq!(key(11), (Value::Text("smc".into()), 600.0, Value::Seed(2)));
    // Factors the plan does not name keep mrsim run's defaults.
    assert_eq!(*cases[0].value(FactorName::Engine), Value::Text("scene".into()));
    assert_eq!(number(cases[0].value(FactorName::DtS)), 1e-3);
}

#[test]
fn a_latin_hypercube_puts_one_sample_in_each_stratum_of_every_factor() {
    let n = 20;
    let p = plan(&format!(
        "design = \"latin-hypercube\"\nsamples = {n}\nseed = 9\n[factors]\nmass_kg = {{ min = 400.0, max = 600.0 }}\ntemperature_c = {{ min = 10.0, max = 50.0 }}\n"
    ));
    let cases = p.cases();
    for (name, lo, hi) in
        [(FactorName::MassKg, 400.0, 600.0), (FactorName::TemperatureC, 10.0, 50.0)]
    {
        let mut strata: Vec<usize> = cases
            .iter()
            .map(|c| ((number(c.value(name)) - lo) / (hi - lo) * n as f64).floor() as usize)
            .collect();
        strata.sort();
        assert_eq!(strata, (0..n).collect::<Vec<_>>(), "{name:?}");
    }
}

#[test]
fn a_truncated_normal_stays_in_its_bounds_with_the_moments_of_its_distribution() {
    // Truncation at ±5 sd barely changes the moments: mean 25, sd 5 (to 1e-5).
    let p = plan(
        "design = \"latin-hypercube\"\nsamples = 2000\n[factors]\ntemperature_c = { distribution = \"normal\", mean = 25.0, sd = 5.0, min = 0.0, max = 50.0 }\n",
    );
    let t: Vec<f64> = p.cases().iter().map(|c| number(c.value(FactorName::TemperatureC))).collect();
    assert!(t.iter().all(|v| (0.0..=50.0).contains(v)));
    let mean = t.iter().sum::<f64>() / t.len() as f64;
    let sd = (t.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (t.len() - 1) as f64).sqrt();
    // Stratified sampling of 2000 strata: the moments are within a few per mille.
    assert!((mean - 25.0).abs() < 0.02, "mean {mean}");
    assert!((sd - 5.0).abs() < 0.05, "sd {sd}");
}

#[test]
fn case_seeds_derive_from_the_plan_seed_and_the_index_only() {
    let text = "design = \"random\"\nsamples = 500\nseed = 4\n[factors]\nmass_kg = { min = 400.0, max = 600.0 }\n";
    let (a, b) = (plan(text), plan(text));
    let seeds: Vec<u64> = (0..500).map(|i| a.case_seed(i)).collect();
    assert_eq!(seeds, (0..500).map(|i| b.case_seed(i)).collect::<Vec<_>>());
    let mut unique = seeds.clone();
    unique.sort();
    unique.dedup();
    assert_eq!(unique.len(), seeds.len(), "distinct seeds");
    assert_eq!(a.cases(), b.cases(), "the same plan gives the same cases");
    let other = plan(&text.replace("seed = 4", "seed = 5"));
    assert_ne!(other.case_seed(0), a.case_seed(0));
}

#[test]
fn damper_scatter_has_the_plans_relative_spread_and_stays_within_its_truncation() {
    let p = plan("[scatter]\nf_y = 0.1\nc_po = 0.02\n");
    let draws: Vec<_> = (0..500).flat_map(|i| p.damper_scatter(i, 4)).collect();
    for (k, rsd) in [(4usize, 0.1), (2, 0.02)] {
        let f: Vec<f64> = draws.iter().map(|s| s.factors[k]).collect();
        assert!(f.iter().all(|v| (v - 1.0).abs() <= 3.0 * rsd + 1e-12));
        let mean = f.iter().sum::<f64>() / f.len() as f64;
        let sd = (f.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (f.len() - 1) as f64).sqrt();
        assert!((mean - 1.0).abs() < 0.1 * rsd, "parameter {k}: mean {mean}");
        assert!((sd / rsd - 1.0).abs() < 0.05, "parameter {k}: sd {sd} against {rsd}");
    }
    assert!(
        draws.iter().all(|s| s.factors[0] == 1.0 && s.factors[1] == 1.0),
        "no scatter where none is asked"
    );
    assert_eq!(p.damper_scatter(7, 4), p.damper_scatter(7, 4));
}

#[test]
fn the_reconstructed_payload_inertia_passes_through_the_dissertations_variants() {
    use cosim::configurations::payload_inertia;
    assert_eq!(payload_inertia(544.0, 1.0 / 3.0), [200.0, 214.0, 68.0]);
    assert_eq!(payload_inertia(544.0, 0.5), [311.0, 325.0, 68.0]);
    assert_eq!(payload_inertia(272.0, 1.0 / 3.0), [162.0, 176.0, 51.0]);
    // Between the variants the plane interpolates linearly: 408 kg is halfway to 272 kg.
    let half = payload_inertia(408.0, 0.4);
    let ends = [payload_inertia(544.0, 0.4), payload_inertia(272.0, 0.4)];
    for k in 0..3 {
        assert!((half[k] - 0.5 * (ends[0][k] + ends[1][k])).abs() < 1e-9);
    }
}

#[test]
fn percentiles_follow_linear_interpolation_between_order_statistics() {
    // NumPy: np.percentile([1, 2, 3, 4], [5, 50, 95]) = 1.15, 2.5, 3.85.
    let x = [1.0, 2.0, 3.0, 4.0];
    assert!((quantile(&x, 0.05) - 1.15).abs() < 1e-12);
    assert_eq!(quantile(&x, 0.5), 2.5);
    assert!((quantile(&x, 0.95) - 3.85).abs() < 1e-12);
    assert_eq!(quantile(&[7.0], 0.95), 7.0);
}

/// `Plan::case(k)` (`sweep --case K`, which must not build the whole list) and `Plan::cases()`
/// are two paths to one case: they agree for every case of each design, and there is no case
/// beyond the plan.
#[test]
fn one_case_drawn_alone_is_the_same_case_as_in_the_whole_list() {
    let factors = "[factors]\nmass_kg = { min = 400.0, max = 600.0, levels = 3 }\ntemperature_c = [10.0, 25.0, 40.0]\ncontrol = [\"off\", \"skyhook\"]\n";
    for design in ["factorial", "latin-hypercube", "random"] {
        let samples = if design == "factorial" { "" } else { "samples = 37\n" };
        let p = plan(&format!("design = \"{design}\"\n{samples}seed = 11\n{factors}"));
        let all = p.cases();
        assert!(all.len() > 1, "{design}");
        for case in &all {
            assert_eq!(p.case(case.index).as_ref(), Some(case), "{design} case {}", case.index);
        }
        assert_eq!(p.case(all.len()), None, "{design}");
    }
}
