//! The mission summary text `acv-loads mission` prints (`summary.json` is in
//! [`super::json`]).
//!
//! Formatting only, one function per section: the values come from the mission, its
//! seaway statistics ([`crate::mission::run::MissionResult`]) and its design loads
//! ([`crate::mission::design::DesignLoads`]).

use super::mission::{station_value, MissionReport};
use super::{num, out, side_names};
use crate::fmt::fmt_sig;
use crate::loads::LoadKind;
use crate::mission::design::extreme;
use crate::mission::limit::SdStatus;
use crate::mission::run::SeawayLevels;
use crate::mission::Regime;
use crate::units::Dim;
use std::fmt::Write;

impl MissionReport<'_> {
    /// The results `acv-loads mission` prints on standard output: headline, notes, slam,
    /// then one paragraph per load. The warnings are apart, in [`MissionReport::warnings`].
    pub fn summary_text(&self) -> String {
        self.summary_and_warnings().0
    }

    /// The warnings on the results, one line each: a seaway level of 0, an unconverged
    /// grid, unsolved frequencies, the linear model doubtful at a hard point. `acv-loads
    /// mission` prints them on standard error, summary.json holds the counts behind them.
    /// (The inputs' warnings are the mission's own, `Mission::warnings`, in summary.json
    /// as `input_warnings`.)
    pub fn warnings(&self) -> Vec<String> {
        self.summary_and_warnings().1
    }

    /// The summary text and, apart, the warnings on the results.
    fn summary_and_warnings(&self) -> (String, Vec<String>) {
        let (m, r) = (self.mission, self.result);
        let mut s = String::new();
        let mut w = Vec::new();
        let _ = writeln!(
            s,
            "mission `{}`: craft `{}`, {} conditions, design level once per {} h, rule `{}`",
            m.name,
            m.craft.name,
            r.conditions.len(),
            num(m.return_period_h),
            m.combination.name()
        );
        self.seaway_notes(&mut s, &mut w);
        self.slam_text(&mut s, &mut w);
        for kind in LoadKind::ALL {
            self.load_text(kind, &mut s);
        }
        (s, w)
    }

    /// Notes (`s`) and warnings (`w`) on the seaway statistics and the structural-dynamic
    /// slam.
    fn seaway_notes(&self, s: &mut String, w: &mut Vec<String>) {
        let (r, lim) = (self.result, self.limits);
        for kind in LoadKind::ALL {
            let n = r
                .stations_below_return_rate(kind, self.mission.return_period_h)
                .len();
            if n > 0 {
                w.push(format!("the 1/{}-hr seaway {} is 0 at {n} stations because the return period is shorter than the mean period of the response there (its zero crossings come less than once per {} h); a return period of hours is meant",
                    num(self.mission.return_period_h),
                    kind.name(),
                    num(self.mission.return_period_h)
                ));
            }
        }
        let limited = r
            .conditions
            .iter()
            .filter(|c| c.condition.speed_limited)
            .count();
        for (g, spectrum) in crate::mission::short_term::regime_spectra(self.mission) {
            let _ = writeln!(s, "  sea spectrum: {}: {spectrum}", g.name());
        }
        self.linearity_note(s);
        // Which hull-borne model ran (the box, the default, is named in docs/hull-borne.md).
        for g in &self.mission.regimes {
            if g.regime == Regime::OffCushionWater
                && g.hull_borne != crate::mission::HullBorneModel::Box
            {
                let which = match &g.hull_borne {
                    crate::mission::HullBorneModel::Database { .. } => {
                        "motions from the database (strip theory's outside its frequencies), sectional loads from strip theory's forces driven by them, with the difference laid on the waterplane"
                    }
                    _ => "motions and loads",
                };
                let _ = writeln!(
                    s,
                    "  note: {}: hull-borne {which} by `{}` (docs/hull-borne.md)",
                    g.regime.name(),
                    g.hull_borne.name()
                );
            }
        }
        // Which regimes ran short-crested (`spreading:`), and how many conditions that is.
        for (i, g) in self.mission.regimes.iter().enumerate() {
            if let Some(sp) = &g.spreading {
                let n = r
                    .conditions
                    .iter()
                    .filter(|c| c.condition.regime_index == i)
                    .count();
                let _ = writeln!(
                    s,
                    "  note: {}: short-crested seas, cos^2s spreading with s = {} on {} directions about each heading ({n} condition{}); the other regimes are long-crested",
                    g.regime.name(),
                    num(sp.s()),
                    sp.directions(),
                    if n == 1 { "" } else { "s" }
                );
            }
        }
        for w in crate::mission::run::strip_theory_validity_warnings(self.mission, r)
            .into_iter()
            .chain(crate::mission::run::database_warnings(self.mission, r))
        {
            let _ = writeln!(s, "  warning: {w}");
        }
        if r.seaway_levels != SeawayLevels::Full {
            let _ = writeln!(
                s,
                "  note: seaway levels by the Kσ shortcut `{}` (Kσ at mid-section × that condition's σ along the hull); loads where Kσ is undefined keep the full sum",
                r.seaway_levels.name()
            );
        }
        if limited > 0 {
            let _ = writeln!(s, "  note: {limited} conditions had their cell speed above the craft's speed-in-waves limit and were evaluated at the limit");
        }
        match &r.grid_check {
            Some((d, Ok(change))) => {
                let _ = writeln!(s, "  frequency-grid check on condition {d} (dominant at mid-section bending): the rms of a response or of its rate changes by {change:.1e} when the step is halved");
            }
            Some((d, Err(e))) => {
                w.push(format!("the frequency-grid check on condition {d} (dominant at mid-section bending) did not converge: {e}; the spectral sums may be under-resolved"));
            }
            None => {
                let _ = writeln!(s, "  note: no frequency-grid check (no condition reaches the design level of mid-section bending)");
            }
        }
        let failed: Vec<usize> = r
            .conditions
            .iter()
            .map(|c| c.moments.failed_abs_freq.len())
            .filter(|n| *n > 0)
            .collect();
        if !failed.is_empty() {
            let n: usize = failed.iter().sum();
            w.push(format!("the model could not be solved at {n} frequenc{} in {} condition{}; they are left out of the spectral sums, so those conditions' loads are underestimated (conditions.csv `failed_frequencies`)",
                if n == 1 { "y" } else { "ies" },
                failed.len(),
                if failed.len() == 1 { "" } else { "s" }
            ));
        }
        if lim.sd_status == SdStatus::NoHullBeam {
            let _ = writeln!(s, "  note: the craft has a slam force law but no `hull_beam`: the structural-dynamic slam part is omitted (its modes need EI and GJ), so the envelopes hold static, quasi-static slam and seaway only and the dynamic_slam columns are 0");
        }
    }

    /// The on-cushion water conditions per range of Hs / skirt depth (Ochi & Moran 1979).
    fn linearity_note(&self, s: &mut String) {
        let (counts, largest) =
            crate::mission::short_term::linearity_counts(self.mission, self.result);
        let Some((i, ratio)) = largest else { return };
        let parts: Vec<String> = counts
            .iter()
            .filter(|c| c.conditions > 0)
            .map(|c| {
                format!(
                    "{} {} conditions ({:.1} % of the time)",
                    c.range.bounds(),
                    c.conditions,
                    100.0 * c.probability
                )
            })
            .collect();
        let range = crate::stats::linearity::LinearityRange::of(ratio);
        let _ = writeln!(
            s,
            "  linearity (Hs / skirt depth, on-cushion water): {}; the largest, {ratio:.2} (condition {i}), is {}",
            parts.join(", "),
            range.meaning()
        );
        if let Some(t) = &self.mission.linearity {
            let (mut n, mut p, mut beyond) = (0usize, 0.0, 0usize);
            for c in &self.result.conditions {
                let k = &c.condition;
                let Some((r, _)) = crate::mission::short_term::hs_over_depth(self.mission, k)
                    .filter(|_| k.probability > 0.0)
                else {
                    continue;
                };
                if t.exceeds(r) {
                    n += 1;
                    p += k.probability;
                    beyond += usize::from(t.departure(r).is_none());
                }
            }
            let _ = writeln!(
                s,
                "  simulated linearity ({}, tolerance {} % on |nonlinear rms / linear rms - 1|): {n} on-cushion water conditions ({:.1} % of the time) beyond it, {beyond} of them above the map's largest Hs / skirt depth {}",
                t.file,
                num(100.0 * t.tolerance),
                100.0 * p,
                num(t.largest_ratio())
            );
        }
    }

    /// Per hard point: the design slam force (or that it is not reached) and the
    /// validity warnings of the linear model there (`w`).
    fn slam_text(&self, s: &mut String, w: &mut Vec<String>) {
        let (m, r, u) = (self.mission, self.result, self.units);
        for p in &self.limits.points {
            if p.design_force_n > 0.0 {
                let _ = writeln!(
                    s,
                    "  1/{}-hr slam force at {}: {} {} (footprint halved: {}, doubled: {})",
                    num(m.return_period_h),
                    p.name,
                    fmt_sig(out(p.design_force_n, Dim::Force, u)),
                    Dim::Force.label(u),
                    fmt_sig(out(p.design_force_half_footprint_n, Dim::Force, u)),
                    fmt_sig(out(p.design_force_double_footprint_n, Dim::Force, u)),
                );
            } else {
                let _ = writeln!(
                    s,
                    "  slam at {}: does not reach the 1/{}-hr level (no slam loads from it)",
                    p.name,
                    num(m.return_period_h)
                );
            }
            if !p.hull_borne_doubtful_conditions.is_empty() {
                let hull_borne = r
                    .conditions
                    .iter()
                    .filter(|c| c.condition.regime == Regime::OffCushionWater)
                    .count();
                let model = if self
                    .mission
                    .regimes
                    .iter()
                    .any(|g| g.hull_borne.uses_strips())
                {
                    "strip-theory"
                } else {
                    "floating-box"
                };
                w.push(format!("hull-borne, at {} the rms relative motion exceeds a quarter of the mean draft in {} of {hull_borne} off-cushion conditions: the hull emerges there and the linear {model} model is doubtful; it matters where an off-cushion condition dominates a seaway level (listed below)", p.name, p.hull_borne_doubtful_conditions.len()));
            }
            if !p.doubtful_conditions.is_empty() {
                match &self.mission.linearity {
                    None => w.push(format!("at {} the rms relative motion exceeds a quarter of the skirt depth in {} conditions: the linear model is doubtful there (Ochi & Moran 1979)", p.name, p.doubtful_conditions.len())),
                    Some(t) => w.push(format!("at {} the linear model is doubtful in {} on-cushion conditions: on water where the nonlinear simulation's rms departs from the linear by more than {} % ({}, docs/nonlinear.md) or Hs / skirt depth is beyond its {}; on terrain where the rms relative motion exceeds a quarter of the skirt depth", p.name, p.doubtful_conditions.len(), num(100.0 * t.tolerance), t.file, num(t.largest_ratio()))),
                }
            }
        }
    }

    /// A value of `kind` with its unit, 4 significant digits.
    fn quantity(&self, kind: LoadKind, v: f64) -> String {
        let (d, u) = (kind.dim(), self.units);
        format!("{} {}", fmt_sig(out(v, d, u)), d.label(u))
    }

    /// Station `j` of `kind` as `x = … ft` (`y` across).
    fn station_text(&self, kind: LoadKind, j: usize) -> String {
        let axis = if kind.is_transverse() { "y" } else { "x" };
        format!(
            "{axis} = {} {}",
            fmt_sig(station_value(self.result, kind, j, self.units)),
            Dim::Length.label(self.units)
        )
    }

    /// One load's paragraph: mid-section (centreline) components and envelope, peaks, the
    /// dominant condition, and where landing exceeds the envelope.
    fn load_text(&self, kind: LoadKind, s: &mut String) {
        let (m, r, u, lim) = (self.mission, self.result, self.units, self.limits);
        let e = &lim.envelopes[kind];
        let (at, along) = if kind.is_transverse() {
            ("centreline", "across")
        } else {
            ("mid-section", "along")
        };
        let i = r.reference_index(kind);
        let (a, b) = side_names(kind);
        let q = |v: f64| self.quantity(kind, v);
        let round_off = 1e-9 * lim.static_scale(kind);
        let q_static = |v: f64| q(if v.abs() <= round_off { 0.0 } else { v });
        let _ = writeln!(
            s,
            "  {} at {at} {}: seaway 1/{}-hr {}; static {} ({}) on the {a} side, {} ({}) on the {b} side; {a} {} / {b} {}",
            kind.name(),
            self.station_text(kind, i),
            num(m.return_period_h),
            q(r.level(kind)[i]),
            q_static(lim.static_upper[kind][i]),
            self.static_side_weight(kind, i, 1.0),
            q_static(lim.static_lower[kind][i]),
            self.static_side_weight(kind, i, -1.0),
            q(e.upper[i]),
            q(e.lower[i]),
        );
        let (iu, pu) = extreme(&e.upper, 1.0);
        let (il, pl) = extreme(&e.lower, -1.0);
        let _ = writeln!(
            s,
            "      peaks {along} the hull: {a} {} at {}, {b} {} at {}",
            q(pu),
            self.station_text(kind, iu),
            q(pl),
            self.station_text(kind, il),
        );
        if let Some(d) = r.dominant_condition[kind] {
            let c = &r.conditions[d].condition;
            let _ = writeln!(
                s,
                "      seaway level at {at} dominated by condition {d}: {} at {} kn, Hs {} {}, heading {}°, weight `{}`",
                c.regime.name(),
                fmt_sig(c.speed_mps / crate::units::KNOT_MPS),
                fmt_sig(out(c.hs_m, Dim::Length, u)),
                Dim::Length.label(u),
                c.heading_deg,
                m.craft.conditions[c.weight],
            );
        }
        if let Some(x) = crate::mission::short_term::dominant_short_term(r, kind) {
            use crate::mission::short_term::{SHORT_TERM_EXPOSURE_H, SHORT_TERM_RISK};
            let _ = writeln!(
                s,
                "      short-term in that condition (Ochi 1973, {} h, {} up-crossings): rms {}, probable extreme {}, exceeded with risk {}: {}",
                num(SHORT_TERM_EXPOSURE_H),
                fmt_sig(x.cycles),
                q(x.rms),
                q(x.probable),
                num(SHORT_TERM_RISK),
                q(x.with_risk),
            );
        }
        // Landing is a separate load case; say where it exceeds the envelope.
        let de = &lim.design[kind];
        let (nu, nl) = lim.landing_governs(kind);
        if nu + nl > 0 {
            let (du, dpu) = extreme(&de.upper, 1.0);
            let (dl, dpl) = extreme(&de.lower, -1.0);
            let _ = writeln!(
                s,
                "      landing exceeds the envelope at {nu} stations ({a}) and {nl} ({b}); design envelope (design_* columns): {a} {} at {} ({}), {b} {} at {} ({})",
                q(dpu),
                self.station_text(kind, du),
                de.upper_case[du].name(),
                q(dpl),
                self.station_text(kind, dl),
                de.lower_case[dl].name(),
            );
        }
    }
}
