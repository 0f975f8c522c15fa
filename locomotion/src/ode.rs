//! Adaptive explicit Runge-Kutta integration with error control and event location:
//! Dormand-Prince 5(4) (Hairer, Nørsett, Wanner, *Solving ODEs I*, II.5, the `dopri5` method)
//! with its 4th-order dense output, and zero crossings of event functions located on the dense
//! output by the Illinois (modified regula falsi) method.
//!
//! It is generic: a system implements [`OdeSystem`] (right-hand side and, optionally, event
//! functions) on a state vector of any length. The rolling model of chapter 4 uses it with the
//! stage hand-overs (eq. 4.30-4.39) and contact changes as events, so that the right-hand side
//! is smooth inside every integrated segment and the error control stays meaningful.
//!
//! Units are whatever the system uses; `t` is the independent variable (time [s] here).

/// Which sign change of an event function counts.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Direction {
    /// g goes from negative to positive.
    Rising,
    /// g goes from positive to negative.
    Falling,
    /// Either way.
    Either,
}

/// A system of first-order ODEs y' = f(t, y), with optional event functions g_i(t, y).
pub trait OdeSystem {
    /// Length of the state vector.
    fn dim(&self) -> usize;
    /// Write f(t, y) into `dydt` (same length as `y`).
    fn rhs(&self, t: f64, y: &[f64], dydt: &mut [f64]);
    /// Number of event functions.
    fn n_events(&self) -> usize {
        0
    }
    /// Write g_i(t, y) for every event i into `g`.
    fn events(&self, _t: f64, _y: &[f64], _g: &mut [f64]) {}
    /// Which crossings of event `i` stop the integration.
    fn event_direction(&self, _i: usize) -> Direction {
        Direction::Either
    }
}

/// Tolerances and limits of [`integrate`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Options {
    /// Relative tolerance of the local error per step [-].
    pub rtol: f64,
    /// Absolute tolerance of the local error per step [units of y].
    pub atol: f64,
    /// Largest step [units of t]; also the resolution at which event crossings are looked for
    /// (two crossings inside one step are not seen).
    pub h_max: f64,
    /// First trial step; 0 picks one from the derivatives (Hairer's starting-step rule).
    pub h_init: f64,
    /// Give up after this many accepted + rejected steps.
    pub max_steps: usize,
}

impl Default for Options {
    fn default() -> Self {
        Options { rtol: 1e-6, atol: 1e-9, h_max: f64::INFINITY, h_init: 0.0, max_steps: 1_000_000 }
    }
}

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum OdeError {
    #[error("integrator: bad option {0}")]
    BadOptions(&'static str),
    #[error("integrator: state has length {got}, system wants {want}")]
    BadState { got: usize, want: usize },
    #[error("integrator: state not finite at t = {t}")]
    NotFinite { t: f64 },
    #[error("integrator: step size underflow at t = {t} (h = {h:e}); the system is too stiff or discontinuous here")]
    StepUnderflow { t: f64, h: f64 },
    #[error("integrator: more than {0} steps")]
    TooManySteps(usize),
}

/// Why [`integrate`] returned.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Stop {
    /// Reached `t_end`.
    End,
    /// Event function `i` crossed zero (in its direction) at the returned time.
    Event(usize),
}

/// Work done by one call of [`integrate`].
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Stats {
    pub accepted: usize,
    pub rejected: usize,
    pub rhs_evals: usize,
}

impl std::ops::AddAssign for Stats {
    fn add_assign(&mut self, o: Stats) {
        self.accepted += o.accepted;
        self.rejected += o.rejected;
        self.rhs_evals += o.rhs_evals;
    }
}

/// End of an integration: time, state, the reason, and the work done.
#[derive(Debug, Clone, PartialEq)]
pub struct Outcome {
    pub t: f64,
    pub y: Vec<f64>,
    pub stop: Stop,
    pub stats: Stats,
    /// Size of the last accepted step: a good first step for a continuation.
    pub last_h: f64,
}

// Dormand-Prince 5(4) tableau.
const C2: f64 = 1.0 / 5.0;
const C3: f64 = 3.0 / 10.0;
const C4: f64 = 4.0 / 5.0;
const C5: f64 = 8.0 / 9.0;
const A21: f64 = 1.0 / 5.0;
const A31: f64 = 3.0 / 40.0;
const A32: f64 = 9.0 / 40.0;
const A41: f64 = 44.0 / 45.0;
const A42: f64 = -56.0 / 15.0;
const A43: f64 = 32.0 / 9.0;
const A51: f64 = 19372.0 / 6561.0;
const A52: f64 = -25360.0 / 2187.0;
const A53: f64 = 64448.0 / 6561.0;
const A54: f64 = -212.0 / 729.0;
const A61: f64 = 9017.0 / 3168.0;
const A62: f64 = -355.0 / 33.0;
const A63: f64 = 46732.0 / 5247.0;
const A64: f64 = 49.0 / 176.0;
const A65: f64 = -5103.0 / 18656.0;
const A71: f64 = 35.0 / 384.0;
const A73: f64 = 500.0 / 1113.0;
const A74: f64 = 125.0 / 192.0;
const A75: f64 = -2187.0 / 6784.0;
const A76: f64 = 11.0 / 84.0;
// Error coefficients b - b̂.
const E1: f64 = 71.0 / 57600.0;
const E3: f64 = -71.0 / 16695.0;
const E4: f64 = 71.0 / 1920.0;
const E5: f64 = -17253.0 / 339200.0;
const E6: f64 = 22.0 / 525.0;
const E7: f64 = -1.0 / 40.0;
// Dense output (Hairer's contd5).
const D1: f64 = -12715105075.0 / 11282082432.0;
const D3: f64 = 87487479700.0 / 32700410799.0;
const D4: f64 = -10690763975.0 / 1880347072.0;
const D5: f64 = 701980252875.0 / 199316789632.0;
const D6: f64 = -1453857185.0 / 822651844.0;
const D7: f64 = 69997945.0 / 29380423.0;

/// The 4th-order continuous extension of one accepted step from `t0` over `h`.
struct Dense {
    t0: f64,
    h: f64,
    r: [Vec<f64>; 5],
}

impl Dense {
    fn eval(&self, t: f64, out: &mut [f64]) {
        let s = (t - self.t0) / self.h;
        let s1 = 1.0 - s;
        for (i, o) in out.iter_mut().enumerate() {
            *o = self.r[0][i] + s * (self.r[1][i] + s1 * (self.r[2][i] + s * (self.r[3][i] + s1 * self.r[4][i])));
        }
    }
}

/// Integrate `sys` from (`t0`, `y0`) to `t_end` (> t0), or until an event function crosses zero
/// in its direction. `observe(t, y)` is called at the start and after every accepted step (and
/// at the event), e.g. to record a trajectory. An event whose function is exactly zero at `t0`
/// does not fire at `t0` (so a caller can restart right on the event it stopped at).
// Negated comparisons are on purpose: they reject NaN options too.
#[allow(clippy::neg_cmp_op_on_partial_ord)]
pub fn integrate<S: OdeSystem + ?Sized>(
    sys: &S,
    t0: f64,
    y0: &[f64],
    t_end: f64,
    opts: &Options,
    mut observe: impl FnMut(f64, &[f64]),
) -> Result<Outcome, OdeError> {
    let n = sys.dim();
    if y0.len() != n {
        return Err(OdeError::BadState { got: y0.len(), want: n });
    }
    if !(opts.rtol > 0.0 && opts.atol > 0.0) {
        return Err(OdeError::BadOptions("rtol and atol must be > 0"));
    }
    if !(opts.h_max > 0.0) || !(t_end > t0) || !t0.is_finite() || !t_end.is_finite() {
        return Err(OdeError::BadOptions("need h_max > 0 and finite t_end > t0"));
    }
    if y0.iter().any(|v| !v.is_finite()) {
        return Err(OdeError::NotFinite { t: t0 });
    }
    let ne = sys.n_events();
    let mut stats = Stats::default();
    let mut y = y0.to_vec();
    let mut t = t0;
    let mut k: [Vec<f64>; 7] = std::array::from_fn(|_| vec![0.0; n]);
    let mut ytmp = vec![0.0; n];
    let mut ynew = vec![0.0; n];
    let mut err = vec![0.0; n];
    let mut g_old = vec![0.0; ne];
    let mut g_new = vec![0.0; ne];
    sys.events(t, &y, &mut g_old);
    sys.rhs(t, &y, &mut k[0]);
    stats.rhs_evals += 1;
    observe(t, &y);

    let span = t_end - t0;
    let mut h = if opts.h_init > 0.0 { opts.h_init } else { initial_step(sys, t, &y, &k[0], opts, &mut stats) };
    h = h.min(opts.h_max).min(span);
    let h_min_rel = 1e-14;
    let mut dense = Dense { t0: 0.0, h: 1.0, r: std::array::from_fn(|_| vec![0.0; n]) };

    loop {
        if stats.accepted + stats.rejected >= opts.max_steps {
            return Err(OdeError::TooManySteps(opts.max_steps));
        }
        let last = t + h >= t_end;
        if last {
            h = t_end - t;
        }
        if h <= h_min_rel * t.abs().max(span) {
            return Err(OdeError::StepUnderflow { t, h });
        }
        // Stages.
        let stage = |ytmp: &mut [f64], k: &[Vec<f64>; 7], coeffs: &[(usize, f64)]| {
            for i in 0..n {
                let mut s = 0.0;
                for &(j, a) in coeffs {
                    s += a * k[j][i];
                }
                ytmp[i] = y[i] + h * s;
            }
        };
        stage(&mut ytmp, &k, &[(0, A21)]);
        sys.rhs(t + C2 * h, &ytmp, &mut k[1]);
        stage(&mut ytmp, &k, &[(0, A31), (1, A32)]);
        sys.rhs(t + C3 * h, &ytmp, &mut k[2]);
        stage(&mut ytmp, &k, &[(0, A41), (1, A42), (2, A43)]);
        sys.rhs(t + C4 * h, &ytmp, &mut k[3]);
        stage(&mut ytmp, &k, &[(0, A51), (1, A52), (2, A53), (3, A54)]);
        sys.rhs(t + C5 * h, &ytmp, &mut k[4]);
        stage(&mut ytmp, &k, &[(0, A61), (1, A62), (2, A63), (3, A64), (4, A65)]);
        sys.rhs(t + h, &ytmp, &mut k[5]);
        stage(&mut ynew, &k, &[(0, A71), (2, A73), (3, A74), (4, A75), (5, A76)]);
        sys.rhs(t + h, &ynew, &mut k[6]);
        stats.rhs_evals += 6;
        // Error estimate.
        let mut sum = 0.0;
        for i in 0..n {
            err[i] = h * (E1 * k[0][i] + E3 * k[2][i] + E4 * k[3][i] + E5 * k[4][i] + E6 * k[5][i] + E7 * k[6][i]);
            let sc = opts.atol + opts.rtol * y[i].abs().max(ynew[i].abs());
            sum += (err[i] / sc).powi(2);
        }
        let e = (sum / n as f64).sqrt();
        if !e.is_finite() {
            stats.rejected += 1;
            h *= 0.2;
            continue;
        }
        if e > 1.0 {
            stats.rejected += 1;
            h *= (0.9 * e.powf(-0.2)).max(0.2);
            continue;
        }
        // Accepted.
        stats.accepted += 1;
        if ne > 0 {
            for i in 0..n {
                let ydiff = ynew[i] - y[i];
                let bspl = h * k[0][i] - ydiff;
                dense.r[0][i] = y[i];
                dense.r[1][i] = ydiff;
                dense.r[2][i] = bspl;
                dense.r[3][i] = ydiff - h * k[6][i] - bspl;
                dense.r[4][i] = h * (D1 * k[0][i] + D3 * k[2][i] + D4 * k[3][i] + D5 * k[4][i] + D6 * k[5][i] + D7 * k[6][i]);
            }
            dense.t0 = t;
            dense.h = h;
            sys.events(t + h, &ynew, &mut g_new);
            // Earliest crossing among the events that changed sign in their direction.
            let mut first: Option<(f64, usize)> = None;
            for i in 0..ne {
                let (a, b) = (g_old[i], g_new[i]);
                let crossed = match sys.event_direction(i) {
                    Direction::Rising => a < 0.0 && b >= 0.0,
                    Direction::Falling => a > 0.0 && b <= 0.0,
                    Direction::Either => (a < 0.0 && b >= 0.0) || (a > 0.0 && b <= 0.0),
                };
                if crossed {
                    let te = locate(sys, &dense, i, t, a, t + h, b, &mut ytmp);
                    if first.is_none_or(|(tf, _)| te < tf) {
                        first = Some((te, i));
                    }
                }
            }
            if let Some((te, i)) = first {
                dense.eval(te, &mut ytmp);
                observe(te, &ytmp);
                return Ok(Outcome { t: te, y: ytmp, stop: Stop::Event(i), stats, last_h: h });
            }
            std::mem::swap(&mut g_old, &mut g_new);
        }
        t += h;
        std::mem::swap(&mut y, &mut ynew);
        if y.iter().any(|v| !v.is_finite()) {
            return Err(OdeError::NotFinite { t });
        }
        k.swap(0, 6); // first same as last
        observe(t, &y);
        if last {
            return Ok(Outcome { t, y, stop: Stop::End, stats, last_h: h });
        }
        let fac = (0.9 * e.max(1e-10).powf(-0.2)).clamp(0.2, 5.0);
        h = (h * fac).min(opts.h_max);
    }
}

/// Zero of event `i` between (ta, ga) and (tb, gb) on the dense output, by the Illinois method,
/// to a time tolerance of 1e-13 of the step (well below the dense output's own accuracy).
#[allow(clippy::too_many_arguments)]
fn locate<S: OdeSystem + ?Sized>(
    sys: &S,
    dense: &Dense,
    i: usize,
    mut ta: f64,
    mut ga: f64,
    mut tb: f64,
    mut gb: f64,
    buf: &mut [f64],
) -> f64 {
    let mut g = vec![0.0; sys.n_events()];
    let tol = 1e-13 * (tb - ta).abs().max(1e-300);
    let mut side = 0i8;
    for _ in 0..200 {
        if (tb - ta).abs() <= tol {
            break;
        }
        let tc = (ta * gb - tb * ga) / (gb - ga);
        let tc = if tc.is_finite() && tc > ta && tc < tb { tc } else { 0.5 * (ta + tb) };
        dense.eval(tc, buf);
        sys.events(tc, buf, &mut g);
        let gc = g[i];
        if gc == 0.0 {
            return tc;
        }
        if (gc > 0.0) == (gb > 0.0) {
            tb = tc;
            gb = gc;
            if side == 1 {
                ga *= 0.5;
            }
            side = 1;
        } else {
            ta = tc;
            ga = gc;
            if side == -1 {
                gb *= 0.5;
            }
            side = -1;
        }
    }
    // The right end, so that the event function has certainly crossed at the returned time.
    tb
}

/// Hairer's starting step: h such that an Euler step changes y by about 1 % of its scale.
fn initial_step<S: OdeSystem + ?Sized>(sys: &S, t: f64, y: &[f64], f0: &[f64], opts: &Options, stats: &mut Stats) -> f64 {
    let n = y.len();
    let sc: Vec<f64> = y.iter().map(|v| opts.atol + opts.rtol * v.abs()).collect();
    let norm = |v: &[f64]| (v.iter().zip(&sc).map(|(a, s)| (a / s).powi(2)).sum::<f64>() / n as f64).sqrt();
    let d0 = norm(y);
    let d1 = norm(f0);
    let h0 = if d0 < 1e-5 || d1 < 1e-5 { 1e-6 } else { 0.01 * d0 / d1 };
    let y1: Vec<f64> = y.iter().zip(f0).map(|(a, f)| a + h0 * f).collect();
    let mut f1 = vec![0.0; n];
    sys.rhs(t + h0, &y1, &mut f1);
    stats.rhs_evals += 1;
    let df: Vec<f64> = f1.iter().zip(f0).map(|(a, b)| a - b).collect();
    let d2 = norm(&df) / h0;
    let h1 = if d1.max(d2) <= 1e-15 { (h0 * 1e-3).max(1e-6) } else { (0.01 / d1.max(d2)).powf(0.2) };
    (100.0 * h0).min(h1)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Harmonic oscillator y'' = -ω² y, with an event when y crosses zero going down.
    struct Osc {
        w: f64,
    }
    impl OdeSystem for Osc {
        fn dim(&self) -> usize {
            2
        }
        fn rhs(&self, _t: f64, y: &[f64], d: &mut [f64]) {
            d[0] = y[1];
            d[1] = -self.w * self.w * y[0];
        }
        fn n_events(&self) -> usize {
            1
        }
        fn events(&self, _t: f64, y: &[f64], g: &mut [f64]) {
            g[0] = y[0];
        }
        fn event_direction(&self, _i: usize) -> Direction {
            Direction::Falling
        }
    }

    /// Same without events, to test the error control alone.
    struct OscNoEv(Osc);
    impl OdeSystem for OscNoEv {
        fn dim(&self) -> usize {
            2
        }
        fn rhs(&self, t: f64, y: &[f64], d: &mut [f64]) {
            self.0.rhs(t, y, d)
        }
    }

    #[test]
    fn global_error_follows_the_tolerance_on_a_closed_form() {
        let w = 3.0;
        let sys = OscNoEv(Osc { w });
        let mut errs = vec![];
        for rtol in [1e-5, 1e-8] {
            let o = Options { rtol, atol: rtol * 1e-3, ..Default::default() };
            let out = integrate(&sys, 0.0, &[1.0, 0.0], 10.0, &o, |_, _| {}).unwrap();
            assert_eq!(out.stop, Stop::End);
            assert_eq!(out.t, 10.0);
            let e = (out.y[0] - (w * 10.0).cos()).abs() + (out.y[1] + w * (w * 10.0).sin()).abs();
            errs.push((e, out.stats.accepted));
        }
        // Error small and shrinking with the tolerance, at a 5th-order cost.
        assert!(errs[0].0 < 1e-3, "{errs:?}");
        assert!(errs[1].0 < errs[0].0 / 100.0, "{errs:?}");
        let ratio = errs[1].1 as f64 / errs[0].1 as f64;
        assert!(ratio > 2.0 && ratio < 6.0, "steps grew by {ratio} for 1000x tolerance");
    }

    #[test]
    fn event_is_located_on_the_dense_output() {
        // y = cos(ωt) falls through 0 first at t = π/(2ω).
        let w = 2.0;
        let o = Options { rtol: 1e-9, atol: 1e-12, ..Default::default() };
        let out = integrate(&Osc { w }, 0.0, &[1.0, 0.0], 10.0, &o, |_, _| {}).unwrap();
        assert_eq!(out.stop, Stop::Event(0));
        let te = std::f64::consts::PI / (2.0 * w);
        assert!((out.t - te).abs() < 1e-8, "{} vs {te}", out.t);
        assert!(out.y[0].abs() < 1e-8);
        assert!((out.y[1] + w).abs() < 1e-7);
        // Restarting on the event does not fire it again; the next falling crossing is 2π/ω on.
        let again = integrate(&Osc { w }, out.t, &out.y, 10.0, &o, |_, _| {}).unwrap();
        assert!((again.t - (te + std::f64::consts::PI / w * 2.0)).abs() < 1e-7, "{}", again.t);
    }

    #[test]
    fn dense_output_is_fourth_order_accurate_inside_big_steps() {
        // Event at a level the steps jump over: y = 0.3 on the way down.
        struct Level(Osc);
        impl OdeSystem for Level {
            fn dim(&self) -> usize {
                2
            }
            fn rhs(&self, t: f64, y: &[f64], d: &mut [f64]) {
                self.0.rhs(t, y, d)
            }
            fn n_events(&self) -> usize {
                1
            }
            fn events(&self, _t: f64, y: &[f64], g: &mut [f64]) {
                g[0] = y[0] - 0.3;
            }
        }
        let o = Options { rtol: 1e-4, atol: 1e-7, ..Default::default() };
        let out = integrate(&Level(Osc { w: 1.0 }), 0.0, &[1.0, 0.0], 10.0, &o, |_, _| {}).unwrap();
        assert!((out.t - 0.3f64.acos()).abs() < 1e-4, "{}", out.t);
    }

    #[test]
    fn bad_input_is_an_error_not_a_panic() {
        let o = Options::default();
        assert!(matches!(integrate(&Osc { w: 1.0 }, 0.0, &[1.0], 1.0, &o, |_, _| {}), Err(OdeError::BadState { .. })));
        assert!(matches!(integrate(&Osc { w: 1.0 }, 0.0, &[f64::NAN, 0.0], 1.0, &o, |_, _| {}), Err(OdeError::NotFinite { .. })));
        assert!(matches!(integrate(&Osc { w: 1.0 }, 1.0, &[1.0, 0.0], 0.0, &o, |_, _| {}), Err(OdeError::BadOptions(_))));
    }
}
