//! Number formatting shared by every layer: error messages of the input readers, tables and
//! CSV cells of the report. It sits at the bottom of the crate so that `craft` and `mission`
//! can name a value in a message without importing the report.

/// Four significant digits, for printed tables.
pub fn fmt_sig(v: f64) -> String {
    if v == 0.0 {
        // Not "-0": a zero by symmetry (I_xy of a symmetric craft) may come out as −0.0.
        return "0".into();
    }
    if !v.is_finite() {
        return format!("{v}");
    }
    let a = v.abs();
    if (1e-3..1e6).contains(&a) {
        let digits = (3 - a.log10().floor() as i32).max(0) as usize;
        format!("{v:.digits$}")
    } else {
        format!("{v:.3e}")
    }
}

/// A number for a CSV cell: 10 significant digits, exponent form when very large or small.
pub fn num(v: f64) -> String {
    if v == 0.0 {
        return "0".into();
    }
    if !v.is_finite() {
        return format!("{v}");
    }
    let a = v.abs();
    if (1e-4..1e10).contains(&a) {
        let digits = (9 - a.log10().floor() as i32).max(0) as usize;
        let s = format!("{v:.digits$}");
        if s.contains('.') {
            s.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            s
        }
    } else {
        format!("{v:.9e}")
    }
}
