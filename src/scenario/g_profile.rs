//! Head-to-foot load factor profiles +Gz(t) (g) (physiological convention, eyeballs down
//! positive; the FMU's `load_factor.z` input is −Gz, see docs/hosts.md §1).

use std::path::Path;

use thiserror::Error;

/// A +Gz profile, piecewise linear between knots and held constant outside them.
#[derive(Debug, Clone, PartialEq)]
pub struct GProfile {
    /// Name shown in plots and CSV headers.
    pub name: String,
    /// Knots (time (s), +Gz (g)), time strictly increasing.
    knots: Vec<(f64, f64)>,
}

/// Errors reading or building a profile.
#[derive(Debug, Error)]
pub enum GProfileError {
    /// The file could not be read.
    #[error("{path}: {source}")]
    Io {
        /// File.
        path: String,
        /// Cause.
        source: std::io::Error,
    },
    /// A row could not be used.
    #[error("{path}, row {row}: {message}")]
    Row {
        /// File.
        path: String,
        /// 1-based data row (after the header).
        row: usize,
        /// What is wrong, with the allowed range.
        message: String,
    },
    /// Fewer than one knot, or times not increasing.
    #[error("profile {0}: needs at least one knot and strictly increasing times")]
    Shape(String),
    /// A profile cannot be scaled to the asked peak.
    #[error("profile {name}: {message}")]
    Scale {
        /// Profile name.
        name: String,
        /// What is wrong, with the allowed range.
        message: String,
    },
}

/// Allowed +Gz in a profile (g) (the FMU's load-factor inputs accept ±15 g).
pub const GZ_RANGE: [f64; 2] = [-15.0, 15.0];

impl GProfile {
    /// A profile through the given knots (time (s), +Gz (g)).
    pub fn from_knots(name: &str, knots: Vec<(f64, f64)>) -> Result<Self, GProfileError> {
        let ok = !knots.is_empty()
            && knots.iter().all(|(t, g)| t.is_finite() && g.is_finite())
            && knots.windows(2).all(|w| w[1].0 > w[0].0);
        if !ok {
            return Err(GProfileError::Shape(name.to_string()));
        }
        Ok(GProfile {
            name: name.to_string(),
            knots,
        })
    }

    /// A constant +Gz level (g) from t = 0.
    pub fn constant(gz: f64) -> Self {
        GProfile {
            name: format!("constant {gz} G"),
            knots: vec![(0.0, gz)],
        }
    }

    /// From 1 G, a linear onset at `onset_rate` (g/s) to `peak` (g), held for the rest of the run.
    pub fn plateau(peak: f64, onset_rate: f64) -> Self {
        let t_up = ((peak - 1.0) / onset_rate).abs().max(1e-3);
        GProfile {
            name: format!("{peak} G plateau"),
            knots: vec![(0.0, 1.0), (t_up, peak)],
        }
    }

    /// The idealized 300 s aerial-combat-manoeuvring profile used by the main study.
    ///
    /// Zhou et al. describe theirs (Fig. 6, after Cammarota 1990) only as 300 s long, peaking
    /// around 7.5 G and truncated to 1 G as a minimum; the original time series was not obtained
    /// (docs/models.md §7). This is a reconstruction with that envelope: twelve engagements with
    /// plateaus of 4–7.5 G lasting 8–15 s, onsets of at most 2.75 G/s, and 1–4.5 G between them.
    pub fn acm_idealized() -> Self {
        let knots = vec![
            (0.0, 1.0),
            (5.0, 1.0),
            (7.0, 5.5),
            (15.0, 5.5),
            (17.0, 3.0),
            (22.0, 3.0),
            (25.0, 7.5),
            (35.0, 7.5),
            (38.0, 2.0),
            (45.0, 2.0),
            (48.0, 6.5),
            (60.0, 6.5),
            (62.0, 4.0),
            (70.0, 4.0),
            (73.0, 7.5),
            (83.0, 7.5),
            (86.0, 1.5),
            (95.0, 1.5),
            (98.0, 5.0),
            (110.0, 5.0),
            (112.0, 7.0),
            (120.0, 7.0),
            (123.0, 2.5),
            (130.0, 2.5),
            (133.0, 7.5),
            (141.0, 7.5),
            (144.0, 3.5),
            (152.0, 3.5),
            (155.0, 6.0),
            (170.0, 6.0),
            (173.0, 1.0),
            (180.0, 1.0),
            (183.0, 7.5),
            (193.0, 7.5),
            (196.0, 4.5),
            (205.0, 4.5),
            (208.0, 7.0),
            (218.0, 7.0),
            (221.0, 2.0),
            (230.0, 2.0),
            (233.0, 6.5),
            (245.0, 6.5),
            (247.0, 3.0),
            (255.0, 3.0),
            (258.0, 7.5),
            (268.0, 7.5),
            (271.0, 4.0),
            (280.0, 4.0),
            (283.0, 6.0),
            (292.0, 6.0),
            (295.0, 1.0),
            (300.0, 1.0),
        ];
        GProfile {
            name: "idealized ACM (300 s)".into(),
            knots,
        }
    }

    /// Burton 1980's simulated aerial combat manoeuvre (one 122 s cycle): 10 s peaks of 10, 8
    /// and 6 G with 4 G for 15 s between them (Aviat Space Environ Med 51:1185, abstract).
    /// The onset and offset rates are not in the abstract; 1 G/s is assumed, which makes this
    /// cycle 90 s long against Burton's 122 s, so the ramps here are faster than the original.
    pub fn sacm_burton() -> Self {
        let mut knots = vec![(0.0, 1.0)];
        let mut t = 0.0;
        let mut level = 1.0;
        for (i, peak) in [10.0_f64, 8.0, 6.0].into_iter().enumerate() {
            t += peak - level; // 1 G/s onset
            knots.push((t, peak));
            t += 10.0;
            knots.push((t, peak));
            let next = if i < 2 { 4.0 } else { 1.0 };
            t += peak - next;
            knots.push((t, next));
            if i < 2 {
                t += 15.0;
                knots.push((t, 4.0));
            }
            level = next;
        }
        GProfile {
            name: "SACM (Burton 1980)".into(),
            knots,
        }
    }

    /// Reads a CSV with a header and columns `time_s,gz` (+Gz in g).
    pub fn from_csv(path: &Path) -> Result<Self, GProfileError> {
        let p = path.display().to_string();
        let mut reader = csv::Reader::from_path(path).map_err(|e| GProfileError::Io {
            path: p.clone(),
            source: std::io::Error::other(e.to_string()),
        })?;
        let mut knots = Vec::new();
        for (i, rec) in reader.records().enumerate() {
            let row = i + 1;
            let rec = rec.map_err(|e| GProfileError::Row {
                path: p.clone(),
                row,
                message: e.to_string(),
            })?;
            let field = |k: usize, what: &str| -> Result<f64, GProfileError> {
                rec.get(k)
                    .ok_or_else(|| GProfileError::Row {
                        path: p.clone(),
                        row,
                        message: format!("missing column {what}"),
                    })?
                    .trim()
                    .parse::<f64>()
                    .map_err(|e| GProfileError::Row {
                        path: p.clone(),
                        row,
                        message: format!("{what}: {e}"),
                    })
            };
            let t = field(0, "time_s")?;
            let g = field(1, "gz")?;
            if !(GZ_RANGE[0]..=GZ_RANGE[1]).contains(&g) {
                return Err(GProfileError::Row {
                    path: p.clone(),
                    row,
                    message: format!("gz = {g} is outside [{}, {}] g", GZ_RANGE[0], GZ_RANGE[1]),
                });
            }
            if let Some(&(t_prev, _)) = knots.last()
                && t <= t_prev
            {
                return Err(GProfileError::Row {
                    path: p.clone(),
                    row,
                    message: format!(
                        "time_s = {t} must be greater than the previous row's {t_prev}"
                    ),
                });
            }
            knots.push((t, g));
        }
        GProfile::from_knots(&p, knots)
    }

    /// The same profile with its excursions above 1 G stretched so that its highest knot is
    /// `peak` (g): every knot's +Gz g becomes 1 + (g − 1)·(peak − 1)/(g_max − 1). Times stay, so
    /// onset rates scale by the same factor, and 1 G stays 1 G: a sweep over peak G keeps the
    /// profile's shape and its 1 G rests (the idealized ACM profile, 1 to 7.5 G, scaled to 9 G
    /// rises at up to 3.4 G/s instead of 2.75).
    ///
    /// `peak` must be within [1, 15] g, the profile's highest knot above 1 G, and every scaled
    /// knot within [`GZ_RANGE`].
    pub fn scaled_to_peak(&self, peak: f64) -> Result<Self, GProfileError> {
        let fail = |message: String| GProfileError::Scale {
            name: self.name.clone(),
            message,
        };
        if !(peak.is_finite() && (1.0..=GZ_RANGE[1]).contains(&peak)) {
            return Err(fail(format!(
                "peak = {peak} g is outside the allowed range [1, {}] g",
                GZ_RANGE[1]
            )));
        }
        let g_max = self.knots.iter().map(|k| k.1).fold(f64::MIN, f64::max);
        if g_max <= 1.0 {
            return Err(fail(format!(
                "its highest +Gz is {g_max} g, not above 1 G, so it has no peak to scale"
            )));
        }
        let s = (peak - 1.0) / (g_max - 1.0);
        let knots: Vec<(f64, f64)> = self
            .knots
            .iter()
            .map(|&(t, g)| (t, 1.0 + (g - 1.0) * s))
            .collect();
        if let Some(&(t, g)) = knots
            .iter()
            .find(|k| !(GZ_RANGE[0]..=GZ_RANGE[1]).contains(&k.1))
        {
            return Err(fail(format!(
                "scaled to a peak of {peak} g, the knot at {t} s becomes {g} g, outside [{}, {}] g",
                GZ_RANGE[0], GZ_RANGE[1]
            )));
        }
        Ok(GProfile {
            name: format!("{} scaled to {peak} G", self.name),
            knots,
        })
    }

    /// +Gz at time t (g).
    pub fn gz(&self, t: f64) -> f64 {
        let k = &self.knots;
        if t <= k[0].0 {
            return k[0].1;
        }
        if t >= k[k.len() - 1].0 {
            return k[k.len() - 1].1;
        }
        let i = k.partition_point(|&(ti, _)| ti <= t) - 1;
        let (t0, g0) = k[i];
        let (t1, g1) = k[i + 1];
        g0 + (g1 - g0) * (t - t0) / (t1 - t0)
    }

    /// Time of the last knot (s).
    pub fn duration(&self) -> f64 {
        self.knots[self.knots.len() - 1].0
    }

    /// The knots (time (s), +Gz (g)).
    pub fn knots(&self) -> &[(f64, f64)] {
        &self.knots
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn acm_envelope_matches_the_paper_description() {
        let p = GProfile::acm_idealized();
        assert_eq!(p.duration(), 300.0);
        let (lo, hi) = p
            .knots()
            .iter()
            .fold((f64::MAX, f64::MIN), |(lo, hi), &(_, g)| {
                (lo.min(g), hi.max(g))
            });
        assert_eq!((lo, hi), (1.0, 7.5));
        let max_onset = p
            .knots()
            .windows(2)
            .map(|w| (w[1].1 - w[0].1) / (w[1].0 - w[0].0))
            .fold(0.0, f64::max);
        assert!(max_onset <= 2.75 + 1e-12, "onset {max_onset}");
    }

    #[test]
    fn interpolates_and_holds() {
        let p = GProfile::from_knots("t", vec![(0.0, 1.0), (2.0, 5.0)]).unwrap();
        assert_eq!(p.gz(-1.0), 1.0);
        assert_eq!(p.gz(1.0), 3.0);
        assert_eq!(p.gz(9.0), 5.0);
        assert!(GProfile::from_knots("bad", vec![(1.0, 1.0), (1.0, 2.0)]).is_err());
    }

    #[test]
    fn scaling_to_a_peak_keeps_one_g_and_the_times() {
        let acm = GProfile::acm_idealized();
        let nine = acm.scaled_to_peak(9.0).unwrap();
        assert_eq!(nine.knots().len(), acm.knots().len());
        for (a, b) in acm.knots().iter().zip(nine.knots()) {
            assert_eq!(a.0, b.0);
            let expected = 1.0 + (a.1 - 1.0) * 8.0 / 6.5;
            assert!((b.1 - expected).abs() < 1e-12, "{b:?} against {expected}");
        }
        let hi = nine.knots().iter().map(|k| k.1).fold(f64::MIN, f64::max);
        assert!((hi - 9.0).abs() < 1e-12 && nine.gz(0.0) == 1.0);
        assert_eq!(acm.scaled_to_peak(7.5).unwrap().knots(), acm.knots());
        let e = acm.scaled_to_peak(16.0).unwrap_err().to_string();
        assert!(e.contains("peak = 16") && e.contains("[1, 15]"), "{e}");
        assert!(GProfile::constant(1.0).scaled_to_peak(5.0).is_err());
        let low = GProfile::from_knots("low", vec![(0.0, -15.0), (1.0, 2.0)]).unwrap();
        let e = low.scaled_to_peak(3.0).unwrap_err().to_string();
        assert!(e.contains("knot at 0 s"), "{e}");
    }

    #[test]
    fn burton_sacm_has_its_peaks() {
        let p = GProfile::sacm_burton();
        let peaks: Vec<f64> = p.knots().iter().map(|k| k.1).filter(|g| *g > 5.0).collect();
        assert_eq!(peaks, vec![10.0, 10.0, 8.0, 8.0, 6.0, 6.0]);
        assert!((p.duration() - 90.0).abs() < 1e-9, "{}", p.duration());
    }

    #[test]
    fn csv_errors_name_the_row_and_range() {
        let dir = tempfile::tempdir().unwrap();
        let f = dir.path().join("g.csv");
        std::fs::write(&f, "time_s,gz\n0,1\n1,99\n").unwrap();
        let e = GProfile::from_csv(&f).unwrap_err().to_string();
        assert!(
            e.contains("row 2") && e.contains("gz = 99") && e.contains("[-15, 15]"),
            "{e}"
        );
        std::fs::write(&f, "time_s,gz\n0,1\n1,4\n").unwrap();
        assert_eq!(GProfile::from_csv(&f).unwrap().gz(0.5), 2.5);
    }
}
