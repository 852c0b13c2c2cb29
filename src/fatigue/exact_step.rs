//! The frozen-regime exact step (docs/fatigue-equations.md §5), with regime changes inside a step
//! handled.
//!
//! With the target held over the step, each branch of the controller has constant-coefficient
//! linear dynamics, integrated in closed form ([`RegimeDynamics::flow`]). When the trajectory
//! leaves its regime inside the step (a crossing of MA = TL or MA + MR = TL), the step is split
//! at the crossing, found by safeguarded Newton iteration on the closed-form solution, and
//! continued in the next regime. The result is exact to round-off for any step length: no
//! stability limit, no overshoot, and MA + MR + MF = 1 by construction.

use super::compartmental::apply;
use super::compartments::Compartments;
use super::three_cc::{Regime, RegimeDynamics, RegimePropagator, Xia};

/// Most regime pieces in one step; a trajectory crosses at most a few boundaries per step
/// with a frozen target, so this bound is only a guard against tangential grazing.
const MAX_PIECES: usize = 8;

type State = [f64; 3];

/// Round-off of a boundary function g = w·(MA, MF) + c with |w|, |c| ≤ 1 and fractions in [0, 1].
const G_ROUND_OFF: f64 = 8.0 * f64::EPSILON;

/// A boundary g = w·(MA, MF) + c of a regime; the trajectory is inside while g ≥ 0.
#[derive(Clone, Copy)]
struct Boundary {
    w: [f64; 2],
    c: f64,
    /// Regime entered when g becomes negative (`None`: decide from the capacity).
    next: Option<Regime>,
}

impl Boundary {
    #[inline]
    fn g(&self, y: State) -> f64 {
        self.w[0] * y[0] + self.w[1] * y[2] + self.c
    }
    #[inline]
    fn dg(&self, sys: &RegimeDynamics, y: State) -> f64 {
        let d = sys.rate(y);
        self.w[0] * d[0] + self.w[1] * d[1]
    }
}

/// The (at most two) boundaries of `regime` under target `tl`.
fn boundaries(regime: Regime, tl: f64) -> ([Boundary; 2], usize) {
    // TL − MA ≥ 0 while MA < TL; (1 − MF) − TL ≥ 0 while MA + MR > TL.
    let below_target = Boundary {
        w: [-1.0, 0.0],
        c: tl,
        next: Some(Regime::Relaxing),
    };
    match regime {
        Regime::Tracking => {
            let spare = Boundary {
                w: [0.0, -1.0],
                c: 1.0 - tl,
                next: Some(Regime::Exhausted),
            };
            ([below_target, spare], 2)
        }
        Regime::Exhausted => {
            let short = Boundary {
                w: [0.0, 1.0],
                c: tl - 1.0,
                next: Some(Regime::Tracking),
            };
            ([short, below_target], 2)
        }
        Regime::Relaxing => {
            let above = Boundary {
                w: [1.0, 0.0],
                c: -tl,
                next: None,
            };
            ([above, above], 1)
        }
    }
}

/// Advances `x` by `dt` (s) under `law` with target `tl` (1) held, exactly.
pub(crate) fn step_xia(law: &Xia, x: Compartments, tl: f64, dt: f64) -> Compartments {
    step_pieces(law, None, x, tl, dt)
}

/// [`step_xia`] over the step length of `fixed`: the same numbers, with the propagators of the
/// regime the step starts in taken from the table.
#[inline]
pub(crate) fn step_xia_fixed(fixed: &XiaFixedStep, x: Compartments, tl: f64) -> Compartments {
    let y = x.values();
    let fast = match Xia::regime(y[0], y[2], tl) {
        Regime::Exhausted => whole_exhausted_step(fixed, y, tl),
        regime => match whole_affine_step(fixed, regime, y, tl) {
            AffineStep::Stays(end) => Some(end),
            AffineStep::SlidesToExhausted(at_switch) => whole_exhausted_step(fixed, at_switch, tl),
            AffineStep::Leaves => None,
        },
    };
    match fast {
        Some(end) => Compartments::raw3(end),
        None => step_pieces_fixed(fixed, x, tl),
    }
}

/// The steps that leave their regime inside the step, through the generic piece loop.
#[cold]
#[inline(never)]
fn step_pieces_fixed(fixed: &XiaFixedStep, x: Compartments, tl: f64) -> Compartments {
    step_pieces(&fixed.law, Some(fixed), x, tl, fixed.h)
}

/// What a step that starts tracking or relaxing does, as far as [`whole_affine_step`] decides.
enum AffineStep {
    /// It stays in its regime: the state at the end of the step.
    Stays(State),
    /// It starts tracking on MA + MR = TL, moving out: [`step_pieces`] switches to the exhausted
    /// regime at t = 0, from this state (the flow over no time, which re-derives MR).
    SlidesToExhausted(State),
    /// Anything else, for [`step_pieces`].
    Leaves,
}

/// One boundary g of a regime along a whole-step piece: g and its slope dg/dt at the start and
/// at the end. Here g and the slope are [`Boundary::g`] and its slope with the terms of zero
/// weight left out: they differ at most in the sign of a zero, which no test below tells apart.
#[derive(Clone, Copy)]
struct Ends {
    g0: f64,
    g1: f64,
    s0: f64,
    s1: f64,
}

impl Ends {
    /// [`first_exit`]'s no-exit test: inside at both ends and g's slope not turning from falling
    /// to rising in between.
    #[inline]
    fn clear(self) -> bool {
        self.g0 >= 0.0 && self.g1 >= 0.0 && !(self.s0 < 0.0 && self.s1 > 0.0)
    }

    /// [`first_exit`]'s switch at t = 0: on the boundary to round-off or just outside, and
    /// moving out.
    #[inline]
    fn exits_now(self) -> bool {
        (self.g0 < 0.0 && self.s0 <= 0.0) || (self.g0 < G_ROUND_OFF && self.s0 < 0.0)
    }

    /// [`first_exit`] finds no crossing of this boundary, without a search: no switch at
    /// t = 0, not outside at the end, no dip.
    #[inline]
    fn not_crossed(self) -> bool {
        !self.exits_now() && self.g1 >= 0.0 && !(self.s0 < 0.0 && self.s1 > 0.0)
    }
}

/// [`first_exit`] returns `None` for a regime with these two boundaries, decided without a
/// search: both clear (its first test), or neither crossed (its loop).
#[inline]
fn stays_inside(b0: Ends, b1: Ends) -> bool {
    (b0.clear() && b1.clear()) || (b0.not_crossed() && b1.not_crossed())
}

/// The step of nearly every muscle at 1 kHz: it starts tracking or relaxing and provably stays
/// there, so it is the table's affine flow. The same decisions as [`first_exit`]'s, written out
/// for these regimes' boundaries (the generic one builds them, and costs about three times as
/// much): no exit, and for a tracking muscle that slides along MA + MR = TL the switch at
/// t = 0, after which the step is [`whole_exhausted_step`]'s.
#[inline]
fn whole_affine_step(fixed: &XiaFixedStep, regime: Regime, y: State, tl: f64) -> AffineStep {
    let law = &fixed.law;
    let resting = law.resting(regime, tl);
    let (RegimeDynamics::Triangular(sys), RegimePropagator::Triangular(p)) = (
        law.dynamics_at(regime, tl, resting),
        &fixed.propagators[regime_index(regime)][usize::from(resting)],
    ) else {
        return AffineStep::Leaves;
    };
    let (x0, x1) = ([y[0], y[2]], p.apply([y[0], y[2]], sys.b));
    let (r0, r1) = (sys.rhs(x0), sys.rhs(x1));
    let end = [x1[0], 1.0 - x1[0] - x1[1], x1[1]];
    if regime == Regime::Relaxing {
        // g = MA − TL (MA ≥ TL), the only boundary.
        let above = Ends {
            g0: x0[0] - tl,
            g1: x1[0] - tl,
            s0: r0[0],
            s1: r1[0],
        };
        return if above.clear() || above.not_crossed() {
            AffineStep::Stays(end)
        } else {
            AffineStep::Leaves
        };
    }
    // g = TL − MA (MA < TL), then g = (1 − TL) − MF (MA + MR > TL).
    let below_target = Ends {
        g0: tl - x0[0],
        g1: tl - x1[0],
        s0: -r0[0],
        s1: -r1[0],
    };
    let spare = Ends {
        g0: (1.0 - tl) - x0[1],
        g1: (1.0 - tl) - x1[1],
        s0: -r0[1],
        s1: -r1[1],
    };
    if stays_inside(below_target, spare) {
        AffineStep::Stays(end)
    } else if !(below_target.clear() && spare.clear())
        && below_target.not_crossed()
        && spare.exits_now()
    {
        // First_exit takes the earliest crossing, the first boundary on a tie: with MA = TL not
        // crossed, the switch at t = 0 is to the exhausted regime.
        AffineStep::SlidesToExhausted([y[0], 1.0 - y[0] - y[2], y[2]])
    } else {
        AffineStep::Leaves
    }
}

/// A whole step in the exhausted regime from `y`, when the trajectory provably stays there:
/// the table's e^(hK)·y, under [`first_exit`]'s decisions written out for the exhausted
/// boundaries (as in [`whole_affine_step`]). `None` sends the step through [`step_pieces`].
#[inline]
fn whole_exhausted_step(fixed: &XiaFixedStep, y: State, tl: f64) -> Option<State> {
    let law = &fixed.law;
    let resting = law.resting(Regime::Exhausted, tl);
    let (RegimeDynamics::Cycle(sys), RegimePropagator::Cycle(p)) = (
        law.dynamics_at(Regime::Exhausted, tl, resting),
        &fixed.propagators[regime_index(Regime::Exhausted)][usize::from(resting)],
    ) else {
        return None;
    };
    let end = match p {
        Some(e) => apply(e, y),
        None => y,
    };
    let (r0, r1) = (sys.rhs(y), sys.rhs(end));
    // g = MF + (TL − 1) (MA + MR ≤ TL), then g = TL − MA (MA < TL).
    let short = tl - 1.0;
    let exhausted = Ends {
        g0: y[2] + short,
        g1: end[2] + short,
        s0: r0[2],
        s1: r1[2],
    };
    let below_target = Ends {
        g0: tl - y[0],
        g1: tl - end[0],
        s0: -r0[0],
        s1: -r1[0],
    };
    stays_inside(exhausted, below_target).then_some(end)
}

/// A law's regime propagators over one step length, computed once. At 1 kHz nearly every step
/// stays in the regime it starts in, and such a step then costs a few multiplications instead
/// of the exponentials and their divided differences.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct XiaFixedStep {
    law: Xia,
    h: f64,
    /// Indexed by [`regime_index`], then by whether the rest multiplier applies.
    propagators: [[RegimePropagator; 2]; 3],
}

impl XiaFixedStep {
    /// The table of `law` for steps of `h` > 0 (s).
    pub fn new(law: Xia, h: f64) -> Self {
        debug_assert!(h > 0.0 && h.is_finite());
        let at = |regime, resting| law.dynamics_at(regime, 0.0, resting).propagator(h);
        let row = |regime| [at(regime, false), at(regime, true)];
        XiaFixedStep {
            law,
            h,
            propagators: [
                row(Regime::Tracking),
                row(Regime::Exhausted),
                row(Regime::Relaxing),
            ],
        }
    }
}

#[inline]
fn regime_index(regime: Regime) -> usize {
    match regime {
        Regime::Tracking => 0,
        Regime::Exhausted => 1,
        Regime::Relaxing => 2,
    }
}

/// The exact step, regime piece by regime piece; with `fixed`, the flow of a piece that spans
/// the whole step comes from the table.
fn step_pieces(
    law: &Xia,
    fixed: Option<&XiaFixedStep>,
    x: Compartments,
    tl: f64,
    dt: f64,
) -> Compartments {
    let mut y = x.values();
    let mut regime = Xia::regime(y[0], y[2], tl);
    let mut left = dt;
    for _ in 0..MAX_PIECES {
        let resting = law.resting(regime, tl);
        let sys = law.dynamics_at(regime, tl, resting);
        // A piece that spans the whole step (the first, or one after a switch at t = 0).
        let end = match fixed {
            Some(f) if left == f.h => {
                let p = &f.propagators[regime_index(regime)][usize::from(resting)];
                sys.flow_with(p, y, left)
            }
            _ => sys.flow(y, left),
        };
        match first_exit(&sys, regime, tl, y, end, left) {
            None => return Compartments::raw3(end),
            Some((t_cross, next)) => {
                y = sys.flow(y, t_cross);
                left -= t_cross;
                regime = next.unwrap_or(if 1.0 - y[2] <= tl {
                    Regime::Exhausted
                } else {
                    Regime::Tracking
                });
                if left <= 0.0 {
                    return Compartments::raw3(y);
                }
            }
        }
    }
    Compartments::raw3(law.dynamics(regime, tl).flow(y, left))
}

/// Earliest time in [0, h] at which the trajectory from `y0` leaves `regime`, and where it goes.
fn first_exit(
    sys: &RegimeDynamics,
    regime: Regime,
    tl: f64,
    y0: State,
    end: State,
    h: f64,
) -> Option<(f64, Option<Regime>)> {
    let (bounds, n) = boundaries(regime, tl);
    // The rates at both ends serve every boundary's slope test.
    let (rate_0, rate_h) = (sys.rate(y0), sys.rate(end));
    let slope = |b: &Boundary, d: [f64; 2]| b.w[0] * d[0] + b.w[1] * d[1];
    // Nearly every step: inside at both ends and no boundary approached then left (no exit).
    let clear = |b: &Boundary| {
        b.g(y0) >= 0.0 && b.g(end) >= 0.0 && !(slope(b, rate_0) < 0.0 && slope(b, rate_h) > 0.0)
    };
    if clear(&bounds[0]) && (n < 2 || clear(&bounds[1])) {
        return None;
    }
    let mut best: Option<(f64, Option<Regime>)> = None;
    for b in bounds.iter().take(n) {
        let g0 = b.g(y0);
        let s0 = slope(b, rate_0);
        let hit = if (g0 < 0.0 && s0 <= 0.0) || (g0 < G_ROUND_OFF && s0 < 0.0) {
            // On the boundary to round-off, or just outside, and moving out: switch now. (A
            // muscle that slides along MA + MR = TL starts nearly every step there; a search
            // for the crossing would bisect down to t = 0.)
            Some(0.0)
        } else if b.g(end) < 0.0 {
            // Inside at 0, outside at h: g has at most one extremum, so one crossing.
            Some(root(sys, b, y0, 0.0, h))
        } else if slope(b, rate_0) < 0.0 && slope(b, rate_h) > 0.0 {
            // Inside at both ends but dipping in between: look at the minimum.
            let t_min = root_of_derivative(sys, b, y0, h);
            if b.g(sys.flow(y0, t_min)) < 0.0 {
                Some(root(sys, b, y0, 0.0, t_min))
            } else {
                None
            }
        } else {
            None
        };
        if let Some(t) = hit
            && best.is_none_or(|(tb, _)| t < tb)
        {
            best = Some((t, b.next));
        }
    }
    best
}

/// Root of g(y(t)) in [lo, hi] with g(lo) ≥ 0 > g(hi): in closed form where g depends on MA
/// alone under triangular dynamics, else Newton's method kept inside the bracket (bisection
/// when a Newton step would leave it).
fn root(sys: &RegimeDynamics, b: &Boundary, y0: State, lo: f64, hi: f64) -> f64 {
    if let (RegimeDynamics::Triangular(aff), 0.0) = (sys, b.w[1])
        && let Some(t) = ma_crossing(aff, b, y0[0])
    {
        return t.clamp(lo, hi);
    }
    root_newton(sys, b, y0, lo, hi)
}

/// When MA obeys dMA/dt = a·MA + b₁ (a < 0), it relaxes monotonically towards MA* = −b₁/a:
/// MA(t) − MA* = (MA₀ − MA*)·eᵃᵗ, so MA(t) = c₀ (the boundary w₀·MA + c = 0) at
/// t = ln((c₀ − MA*)/(MA₀ − MA*))/a. This is the crossing of nearly every step in which the
/// excitation falls a little (MA ≥ u relaxes through u), so it is worth its own path.
fn ma_crossing(aff: &super::affine::Affine2, b: &Boundary, ma0: f64) -> Option<f64> {
    let a = aff.a[0][0];
    if a >= 0.0 || aff.a[0][1] != 0.0 || b.w[0] == 0.0 {
        return None;
    }
    let ma_star = -aff.b[0] / a;
    let ma_cross = -b.c / b.w[0];
    let ratio = (ma_cross - ma_star) / (ma0 - ma_star);
    (ratio > 0.0 && ratio <= 1.0).then(|| ratio.ln() / a)
}

/// [`root`] by safeguarded Newton iteration on the closed-form flow.
fn root_newton(sys: &RegimeDynamics, b: &Boundary, y0: State, mut lo: f64, mut hi: f64) -> f64 {
    let mut t = hi;
    let mut y = sys.flow(y0, t);
    let mut g = b.g(y);
    for _ in 0..100 {
        let dg = b.dg(sys, y);
        let newton = t - g / dg;
        let next = if dg != 0.0 && newton > lo && newton < hi {
            newton
        } else {
            0.5 * (lo + hi)
        };
        if (next - t).abs() <= 4.0 * f64::EPSILON * hi.max(1e-300) {
            return next;
        }
        t = next;
        y = sys.flow(y0, t);
        g = b.g(y);
        if g < 0.0 {
            hi = t;
        } else {
            lo = t;
        }
        // g sums fractions and a constant of at most 1, so |g| ≤ 8ε is its round-off: closer
        // Newton steps only chase noise (they did, for up to 100 iterations, where g is flat).
        if g.abs() <= G_ROUND_OFF || hi - lo <= 4.0 * f64::EPSILON * hi {
            break;
        }
    }
    t
}

/// Zero of dg/dt in (0, h) given dg(0) < 0 < dg(h): Newton's method on dg/dt with the
/// curvature of the linear dynamics, from the chord's root and kept inside the bracket (bisection
/// when a step would leave it). Bisection alone took ~50 flows per dip test.
fn root_of_derivative(sys: &RegimeDynamics, b: &Boundary, y0: State, h: f64) -> f64 {
    let (mut lo, mut hi) = (0.0, h);
    let (s_lo, s_hi) = (b.dg(sys, y0), b.dg(sys, sys.flow(y0, h)));
    // t_min only bounds the dip; a tighter one moves g(t_min) by far less than round-off.
    let tol = 64.0 * f64::EPSILON * h;
    let mut t = (h * s_lo / (s_lo - s_hi)).clamp(0.0, h);
    for _ in 0..100 {
        let y = sys.flow(y0, t);
        let slope = b.dg(sys, y);
        if slope < 0.0 {
            lo = t;
        } else if slope > 0.0 {
            hi = t;
        } else {
            return t;
        }
        let c = sys.curvature(y);
        let curvature = b.w[0] * c[0] + b.w[1] * c[1];
        let newton = t - slope / curvature;
        let next = if curvature > 0.0 && newton > lo && newton < hi {
            newton
        } else {
            0.5 * (lo + hi)
        };
        if (next - t).abs() <= tol || hi - lo <= tol {
            return next;
        }
        t = next;
    }
    t
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fatigue::rhs;
    use crate::fatigue::rk4::rk4_step;
    use crate::fatigue::three_cc::RestRule;

    /// Slow controller (LD of the order of F): MA decays towards LD·TL/(LD+F) while MF first
    /// rises above 1 − TL and then falls back below it, all inside one long step.
    fn dipping() -> (Xia, Compartments, f64) {
        let law = Xia {
            fatigue: 0.1,
            recovery_load: 0.5,
            recovery_rest: 0.5,
            develop: 0.05,
            relax: 0.05,
            rest_rule: RestRule::default(),
        };
        (law, Compartments::raw(0.85, 0.095), 0.9)
    }

    #[test]
    fn excursion_inside_one_step_is_found() {
        let (law, x0, tl) = dipping();
        // The trajectory does leave the tracking regime in between: MF exceeds 1 − TL.
        let mut x = x0;
        let mut peak: f64 = 0.0;
        for _ in 0..30_000 {
            x = step_xia(&law, x, tl, 1e-3);
            peak = peak.max(x.fatigued());
        }
        assert!(peak > 1.0 - tl + 1e-3, "no excursion: peak MF {peak}");
        assert!(x.fatigued() < 1.0 - tl, "ends back inside: {x:?}");
        // One 30 s step agrees with 30 000 steps of 1 ms and with fine RK4.
        let one = step_xia(&law, x0, tl, 30.0);
        let mut y = [x0.active(), x0.fatigued()];
        for _ in 0..300_000 {
            y = rk4_step(|v| rhs::xia(&law, v[0], v[1], tl), y, 1e-4);
        }
        for (a, b) in [(one.active(), x.active()), (one.fatigued(), x.fatigued())] {
            assert!((a - b).abs() < 1e-12, "{one:?} vs {x:?}");
        }
        assert!((one.active() - y[0]).abs() < 1e-9 && (one.fatigued() - y[1]).abs() < 1e-9);
        assert!(one.resting() >= 0.0);
    }

    /// States on a boundary of their regime to within a few ulps (either side), under laws
    /// from very slow to fast: the fast paths of [`step_xia_fixed`] must decide every switch
    /// at t = 0 and every no-exit exactly as [`step_pieces`] does.
    #[test]
    fn fast_paths_agree_with_the_piece_loop_on_the_boundaries() {
        let laws = [
            (0.05, 0.01, 100.0, 25.0, RestRule::default()),
            (1e-12, 1e-12, 10.0, 10.0, RestRule::default()),
            (0.2, 0.0, 1e-3, 1e-3, RestRule::MaGeTl),
            (0.0, 0.05, 10.0, 10.0, RestRule::TlZero { threshold: 0.01 }),
        ];
        let offsets: [f64; 11] = [
            -1e-6, -1e-15, -2e-16, -1e-17, -1e-300, 0.0, 1e-300, 1e-17, 2e-16, 1e-15, 1e-6,
        ];
        let (mut cases, mut fast) = (0, 0);
        for (fatigue, recovery, develop, relax, rest_rule) in laws {
            let law = Xia {
                fatigue,
                recovery_load: recovery,
                recovery_rest: 4.0 * recovery,
                develop,
                relax,
                rest_rule,
            };
            for h in [1e-4, 1e-3, 0.1] {
                let fixed = XiaFixedStep::new(law, h);
                for tl in [0.0f64, 0.005, 0.3, 0.9, 1.0] {
                    for &d_ma in &offsets {
                        for &d_mf in &offsets {
                            // MA = TL − d_ma, MF = 1 − TL + d_mf, or MA a share of what is left.
                            let mf = ((1.0 - tl) + d_mf).clamp(0.0, 1.0);
                            for ma in [(tl - d_ma).clamp(0.0, 1.0 - mf), 0.5 * (1.0 - mf), 0.0] {
                                let x = Compartments::raw3([ma, ((1.0 - mf) - ma).max(0.0), mf]);
                                let want = step_xia(&law, x, tl, h).values().map(f64::to_bits);
                                let got = step_xia_fixed(&fixed, x, tl).values().map(f64::to_bits);
                                assert_eq!(got, want, "{law:?} h {h} tl {tl} {x:?}");
                                cases += 1;
                                let y = x.values();
                                fast += usize::from(match Xia::regime(y[0], y[2], tl) {
                                    Regime::Exhausted => {
                                        whole_exhausted_step(&fixed, y, tl).is_some()
                                    }
                                    regime => !matches!(
                                        whole_affine_step(&fixed, regime, y, tl),
                                        AffineStep::Leaves
                                    ),
                                });
                            }
                        }
                    }
                }
            }
        }
        // The grid must reach the fast paths, not only the piece loop.
        assert!(fast > cases / 2, "{fast} of {cases} on the fast paths");
    }
}
