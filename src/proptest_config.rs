//! The settings of every property test in the crate (unit tests here, integration tests in
//! `tests/` include this file through `tests/common`).
//!
//! The random seed is fixed, so whether CI passes depends on the commit alone, not on the
//! luck of a run. To look for new failing cases, run the tests with other seeds and more
//! cases, e.g. `PROPTEST_RNG_SEED=$RANDOM PROPTEST_CASES=500 cargo test --release`; a
//! failure is saved beside its test file (`<file>.proptest-regressions`, committed) and
//! replayed first on every later run.

use proptest::test_runner::{Config, FileFailurePersistence, RngSeed};

/// The seed used unless `PROPTEST_RNG_SEED` is set.
const SEED: u64 = 0x0ac7_10ad;

/// `cases` cases (or `PROPTEST_CASES` when set), the fixed seed (or `PROPTEST_RNG_SEED`).
pub fn config(cases: u32) -> Config {
    // `Config::default()` reads the PROPTEST_* variables.
    let env = Config::default();
    Config {
        cases: if std::env::var_os("PROPTEST_CASES").is_some() {
            env.cases
        } else {
            cases
        },
        rng_seed: match env.rng_seed {
            RngSeed::Random => RngSeed::Fixed(SEED),
            fixed => fixed,
        },
        failure_persistence: Some(Box::new(FileFailurePersistence::WithSource(
            "proptest-regressions",
        ))),
        ..env
    }
}
