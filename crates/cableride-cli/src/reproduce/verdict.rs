//! Verdicts computed from numbers: each figure's claims from the thesis, our numbers from this
//! run, a stated tolerance, and the rule that turns them into one of four words.
//!
//! The rule, for one [`Check`]:
//! - a claim with a number ([`Check::value`], [`Check::at_most`]): within the tolerance →
//!   *agrees*; outside it but the check's qualitative [`Finding`] holds → *same finding,
//!   numbers differ*; otherwise → *does not reproduce*;
//! - a claim stated only in words ([`Check::words`]): its finding, computed from our numbers,
//!   holds → *agrees*; otherwise → *does not reproduce*.
//!
//! A figure's verdict is the weakest of its checks' ([`Assessment::verdict`]); a figure with no
//! thesis claim (our additions) is *beyond the thesis*. A number that is NaN never agrees and
//! never satisfies a finding.

use std::fmt::Write as _;

/// How our result relates to the thesis's.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Verdict {
    /// Every number agrees with the thesis's within the stated tolerance.
    Agrees,
    /// A number lies outside the tolerance but the qualitative finding it supports holds.
    SameFinding,
    /// Neither the number nor the finding reproduces.
    DoesNotReproduce,
    /// Beyond the thesis: our addition, nothing to compare.
    BeyondThesis,
}

impl Verdict {
    /// The word printed on the console and in the report.
    #[must_use]
    pub fn label(self) -> &'static str {
        match self {
            Self::Agrees => "agrees",
            Self::SameFinding => "same finding, numbers differ",
            Self::DoesNotReproduce => "does not reproduce",
            Self::BeyondThesis => "beyond the thesis",
        }
    }

    /// Order of strength among the three comparing verdicts (higher is stronger).
    fn strength(self) -> u8 {
        match self {
            Self::Agrees => 2,
            Self::SameFinding => 1,
            Self::DoesNotReproduce | Self::BeyondThesis => 0,
        }
    }
}

/// Tolerance of a thesis number.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Tolerance {
    /// |ours − thesis| ≤ this, in the check's unit.
    Absolute(f64),
    /// |ours − thesis| ≤ this × |thesis| (a fraction: 0.05 is 5 %).
    Relative(f64),
}

impl Tolerance {
    /// The largest allowed |ours − thesis| for a thesis value, in the check's unit.
    fn allowed(self, thesis: f64) -> f64 {
        match self {
            Self::Absolute(a) => a,
            Self::Relative(r) => r * thesis.abs(),
        }
    }
}

/// A qualitative finding, evaluated on our numbers.
#[derive(Debug, Clone, PartialEq)]
pub struct Finding {
    /// The finding with our numbers in it, e.g. "%RMSE below 0.5 % (ours 23.1 %)".
    pub statement: String,
    /// Whether it holds for our numbers.
    pub holds: bool,
}

impl Finding {
    /// A finding whose truth the caller computed (for predicates over whole curves).
    pub fn new(statement: impl Into<String>, holds: bool) -> Self {
        Self {
            statement: statement.into(),
            holds,
        }
    }

    /// "value < limit" (strict; false for NaN).
    pub fn below(statement: impl Into<String>, value: f64, limit: f64) -> Self {
        Self::new(statement, value < limit)
    }

    /// "value > limit" (strict; false for NaN).
    pub fn above(statement: impl Into<String>, value: f64, limit: f64) -> Self {
        Self::new(statement, value > limit)
    }
}

/// What the thesis claims about one quantity.
#[derive(Debug, Clone, PartialEq)]
pub enum Claim {
    /// A number with its tolerance.
    Value {
        /// The thesis's number, in the check's unit.
        value: f64,
        /// How far ours may be from it.
        tolerance: Tolerance,
    },
    /// An upper bound ("below 0.1 mm"): ours ≤ bound agrees.
    AtMost(f64),
    /// A statement without a number: checked by the finding alone.
    Words,
}

/// One claim of the thesis checked against our number.
#[derive(Debug, Clone, PartialEq)]
pub struct Check {
    /// The quantity, e.g. "RMSE two spring-mass vs beam".
    pub quantity: String,
    /// Where the thesis says it (figure, table, section of the thesis).
    pub source: String,
    /// Unit of the thesis's and our number ("" for ratios).
    pub unit: &'static str,
    /// The thesis's claim.
    pub claim: Claim,
    /// Our number, computed in this run (NaN for a claim in words).
    pub ours: f64,
    /// The qualitative finding the number supports (required for a claim in words).
    pub finding: Option<Finding>,
}

impl Check {
    /// A thesis number `thesis` (unit `unit`) against `ours` with `tolerance`.
    pub fn value(
        quantity: impl Into<String>,
        source: impl Into<String>,
        unit: &'static str,
        thesis: f64,
        tolerance: Tolerance,
        ours: f64,
    ) -> Self {
        Self {
            quantity: quantity.into(),
            source: source.into(),
            unit,
            claim: Claim::Value {
                value: thesis,
                tolerance,
            },
            ours,
            finding: None,
        }
    }

    /// A thesis bound "at most `bound`" against `ours`.
    pub fn at_most(
        quantity: impl Into<String>,
        source: impl Into<String>,
        unit: &'static str,
        bound: f64,
        ours: f64,
    ) -> Self {
        Self {
            quantity: quantity.into(),
            source: source.into(),
            unit,
            claim: Claim::AtMost(bound),
            ours,
            finding: None,
        }
    }

    /// A thesis statement without a number, checked by `finding`.
    pub fn words(quantity: impl Into<String>, source: impl Into<String>, finding: Finding) -> Self {
        Self {
            quantity: quantity.into(),
            source: source.into(),
            unit: "",
            claim: Claim::Words,
            ours: f64::NAN,
            finding: Some(finding),
        }
    }

    /// The qualitative finding that still holds when the number is outside the tolerance.
    #[must_use]
    pub fn or_finding(mut self, finding: Finding) -> Self {
        self.finding = Some(finding);
        self
    }

    /// Whether our number meets the thesis's (None for a claim in words).
    #[must_use]
    pub fn within_tolerance(&self) -> Option<bool> {
        match self.claim {
            Claim::Value { value, tolerance } => {
                Some((self.ours - value).abs() <= tolerance.allowed(value))
            }
            Claim::AtMost(bound) => Some(self.ours <= bound),
            Claim::Words => None,
        }
    }

    /// The rule of this module for one check.
    #[must_use]
    pub fn verdict(&self) -> Verdict {
        let finding_holds = self.finding.as_ref().is_some_and(|f| f.holds);
        match self.within_tolerance() {
            Some(true) => Verdict::Agrees,
            Some(false) if finding_holds => Verdict::SameFinding,
            None if finding_holds => Verdict::Agrees,
            _ => Verdict::DoesNotReproduce,
        }
    }

    /// One line for the report: claim, ours, tolerance, finding, verdict.
    #[must_use]
    pub fn describe(&self) -> String {
        let unit = |x: f64| {
            if self.unit.is_empty() {
                fmt_num(x)
            } else {
                format!("{} {}", fmt_num(x), self.unit)
            }
        };
        let mut s = format!("{} [{}]: ", self.quantity, self.source);
        match self.claim {
            Claim::Value { value, tolerance } => {
                let tol = match tolerance {
                    Tolerance::Absolute(a) => format!("±{}", unit(a)),
                    Tolerance::Relative(r) => format!("±{} %", fmt_num(100.0 * r)),
                };
                let _ = write!(
                    s,
                    "thesis {}, ours {}, tolerance {tol}",
                    unit(value),
                    unit(self.ours)
                );
            }
            Claim::AtMost(bound) => {
                let _ = write!(
                    s,
                    "thesis at most {}, ours {}",
                    unit(bound),
                    unit(self.ours)
                );
            }
            Claim::Words => s.push_str("stated in words"),
        }
        match self.within_tolerance() {
            Some(true) => s.push_str(" (within)"),
            Some(false) => s.push_str(" (outside)"),
            None => {}
        }
        if let Some(f) = &self.finding {
            let _ = write!(
                s,
                "; finding: {} — {}",
                f.statement,
                if f.holds { "holds" } else { "fails" }
            );
        }
        let _ = write!(s, " → {}", self.verdict().label());
        s
    }
}

/// A number with four significant digits, without trailing zeros.
fn fmt_num(x: f64) -> String {
    if !x.is_finite() {
        return format!("{x}");
    }
    if x == 0.0 {
        return "0".into();
    }
    let digits = 3 - x.abs().log10().floor() as i32;
    let text = format!("{:.*}", digits.max(0) as usize, x);
    if text.contains('.') {
        text.trim_end_matches('0').trim_end_matches('.').into()
    } else {
        text
    }
}

/// How a figure is compared with the thesis.
#[derive(Debug, Clone, PartialEq)]
pub enum Assessment {
    /// The thesis's claims about the figure, each checked.
    Checked(Vec<Check>),
    /// Our addition: the thesis makes no claim to compare with.
    Beyond,
}

impl Assessment {
    /// The figure's verdict: the weakest of its checks' (no check at all does not reproduce:
    /// nothing was shown to agree).
    #[must_use]
    pub fn verdict(&self) -> Verdict {
        match self {
            Self::Beyond => Verdict::BeyondThesis,
            Self::Checked(checks) => checks
                .iter()
                .map(Check::verdict)
                .min_by_key(|v| v.strength())
                .unwrap_or(Verdict::DoesNotReproduce),
        }
    }

    /// The checks (none for a figure beyond the thesis).
    #[must_use]
    pub fn checks(&self) -> &[Check] {
        match self {
            Self::Checked(c) => c,
            Self::Beyond => &[],
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    // Reference numbers below are the thesis's (cited) or chosen to sit on the rule's edges;
    // the expected verdicts follow from the rule in the module documentation.

    /// Thesis Table 5 (§2.3.1): RMSE 0.005 m at 0.38 m/s, printed to 0.001 m.
    fn table5(ours: f64) -> Check {
        Check::value(
            "RMSE",
            "Table 5",
            "m",
            0.005,
            Tolerance::Absolute(0.0005),
            ours,
        )
    }

    #[test]
    fn a_number_inside_the_tolerance_agrees_and_the_edge_is_inside() {
        assert_eq!(table5(0.005).verdict(), Verdict::Agrees);
        assert_eq!(table5(0.0054).verdict(), Verdict::Agrees);
        // Exactly on the edge: 0.25 is a power of two, so 0.25 − 0.5 × 0.5 is exact.
        let edge = Check::value("x", "s", "", 0.5, Tolerance::Absolute(0.25), 0.75);
        assert_eq!(edge.within_tolerance(), Some(true));
        assert_eq!(edge.verdict(), Verdict::Agrees);
    }

    #[test]
    fn a_number_outside_the_tolerance_falls_back_on_the_finding() {
        let holds = Finding::below("below 0.01 m", 0.0056, 0.01);
        let fails = Finding::below("below 0.01 m", 30.2, 0.01);
        assert_eq!(table5(0.0056).verdict(), Verdict::DoesNotReproduce);
        assert_eq!(
            table5(0.0056).or_finding(holds).verdict(),
            Verdict::SameFinding
        );
        assert_eq!(
            table5(30.2).or_finding(fails).verdict(),
            Verdict::DoesNotReproduce
        );
        // Just beyond the edge is outside.
        let beyond = Check::value("x", "s", "", 0.5, Tolerance::Absolute(0.25), 0.75 + 1e-12);
        assert_eq!(beyond.verdict(), Verdict::DoesNotReproduce);
    }

    #[test]
    fn relative_tolerance_scales_with_the_thesis_value() {
        // 5 % of 2.0 is 0.1.
        let c = |ours| Check::value("f", "s", "Hz", 2.0, Tolerance::Relative(0.05), ours);
        assert_eq!(c(2.09).verdict(), Verdict::Agrees);
        assert_eq!(c(1.91).verdict(), Verdict::Agrees);
        assert_eq!(c(2.11).verdict(), Verdict::DoesNotReproduce);
        // Negative thesis values use |value|.
        let n = Check::value("f", "s", "", -2.0, Tolerance::Relative(0.05), -2.09);
        assert_eq!(n.verdict(), Verdict::Agrees);
    }

    #[test]
    fn a_bound_agrees_up_to_and_including_the_bound() {
        // Thesis §2.4: vibration amplitude below 0.1 mm.
        let c = |ours| Check::at_most("vibration", "§2.4", "mm", 0.1, ours);
        assert_eq!(c(0.00065).verdict(), Verdict::Agrees);
        assert_eq!(c(0.1).verdict(), Verdict::Agrees);
        assert_eq!(c(0.11).verdict(), Verdict::DoesNotReproduce);
        let relaxed = c(0.97).or_finding(Finding::below("below 1 mm", 0.97, 1.0));
        assert_eq!(relaxed.verdict(), Verdict::SameFinding);
    }

    #[test]
    fn a_claim_in_words_is_its_finding() {
        let c = |holds| Check::words("ordering", "Fig. 49", Finding::new("Ẍ > Ÿ", holds));
        assert_eq!(c(true).verdict(), Verdict::Agrees);
        assert_eq!(c(false).verdict(), Verdict::DoesNotReproduce);
    }

    #[test]
    fn nan_never_agrees_nor_satisfies_a_finding() {
        assert_eq!(table5(f64::NAN).verdict(), Verdict::DoesNotReproduce);
        assert!(!Finding::below("", f64::NAN, 1.0).holds);
        assert!(!Finding::above("", f64::NAN, 1.0).holds);
        let bound = Check::at_most("v", "s", "", 1.0, f64::NAN);
        assert_eq!(bound.verdict(), Verdict::DoesNotReproduce);
    }

    #[test]
    fn strict_findings_exclude_their_limit() {
        assert!(!Finding::below("", 1.0, 1.0).holds);
        assert!(!Finding::above("", 1.0, 1.0).holds);
        assert!(Finding::below("", 0.999, 1.0).holds);
        assert!(Finding::above("", 1.001, 1.0).holds);
    }

    #[test]
    fn a_figure_takes_its_weakest_check() {
        let agrees = table5(0.005);
        let same = table5(0.0056).or_finding(Finding::new("f", true));
        let fails = table5(1.0);
        let v = |checks: Vec<Check>| Assessment::Checked(checks).verdict();
        assert_eq!(v(vec![agrees.clone()]), Verdict::Agrees);
        assert_eq!(v(vec![agrees.clone(), same.clone()]), Verdict::SameFinding);
        assert_eq!(v(vec![same, agrees, fails]), Verdict::DoesNotReproduce);
        assert_eq!(v(vec![]), Verdict::DoesNotReproduce);
        assert_eq!(Assessment::Beyond.verdict(), Verdict::BeyondThesis);
    }

    #[test]
    fn the_four_words_are_the_issues() {
        let words: Vec<&str> = [
            Verdict::Agrees,
            Verdict::SameFinding,
            Verdict::DoesNotReproduce,
            Verdict::BeyondThesis,
        ]
        .iter()
        .map(|v| v.label())
        .collect();
        assert_eq!(
            words,
            [
                "agrees",
                "same finding, numbers differ",
                "does not reproduce",
                "beyond the thesis"
            ]
        );
    }

    #[test]
    fn description_names_claim_ours_tolerance_and_verdict() {
        let d = table5(30.2)
            .or_finding(Finding::below("%RMSE below 0.5 %", 23.1, 0.5))
            .describe();
        for part in [
            "Table 5",
            "thesis 0.005 m",
            "ours 30.2 m",
            "±0.0005 m",
            "outside",
            "fails",
            "does not reproduce",
        ] {
            assert!(d.contains(part), "{part:?} missing in {d}");
        }
        assert_eq!(fmt_num(0.00076), "0.00076");
        assert_eq!(fmt_num(1.0533), "1.053");
        assert_eq!(fmt_num(419.4), "419.4");
        assert_eq!(fmt_num(1234.6), "1235");
    }
}
