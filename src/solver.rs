//! Fixed-step time integration (model.md §7).
//!
//! - [`Rk4`]: classical fourth-order Runge–Kutta, the paper's method and the
//!   reference.
//! - [`ExponentialRk4`]: exponential time differencing RK4 (ETDRK4, Cox and
//!   Matthews 2002) for a system split as `ẏ = L y + N(y)`, where `L` is a
//!   set of independent linear damped oscillators `ẍ + c ẋ + ω² x = …` (the
//!   unsupported rail modes). The oscillators, and their response to a
//!   forcing polynomial in time, are integrated exactly through `φ`
//!   functions of `L h`, so the step is no longer bounded by the highest
//!   rail mode but by the coupling left in `N` (rail pads, contact). An
//!   equilibrium stays exactly at rest, and the scheme is classical RK4 on
//!   every component outside the oscillators.
//!
//! Both steps work in workspaces allocated once, so advancing the state
//! allocates nothing.

/// A first-order ODE system `ẏ = f(y)` (time enters through the state).
pub trait OdeSystem {
    /// Scratch memory the right-hand side may use.
    type Workspace;
    /// Writes `f(y)` into `dy`.
    fn rhs(&self, y: &[f64], dy: &mut [f64], ws: &mut Self::Workspace);

    /// A component whose rate is constant over a step (a clock, such as the
    /// distance travelled at the step's speed). The integrators give it the
    /// last stage's value, which is exact, so that the last stage and the new
    /// state stand at bitwise the same place and what depends only on it is
    /// computed once.
    fn clock(&self) -> Option<usize> {
        None
    }
}

/// Independent linear oscillators inside a state vector: oscillator `k` has
/// its position at `positions + k` and its velocity at `velocities + k`, and
/// obeys `ẍ = −ω_k² x − c_k ẋ + (the rest of the right-hand side)`.
#[derive(Debug, Clone, PartialEq)]
pub struct Oscillators {
    /// Index of the first oscillator's position.
    pub positions: usize,
    /// Index of the first oscillator's velocity.
    pub velocities: usize,
    /// `ω_k²`, 1/s².
    pub stiffness: Vec<f64>,
    /// `c_k = 2 ζ_k ω_k`, 1/s (any `ζ_k ≥ 0`).
    pub damping: Vec<f64>,
}

impl Oscillators {
    /// Number of oscillators.
    pub fn len(&self) -> usize {
        self.stiffness.len()
    }

    /// Whether there are none.
    pub fn is_empty(&self) -> bool {
        self.stiffness.is_empty()
    }
}

/// A system split as `f(y) = L y + N(y)` with `L` the [`Oscillators`].
pub trait SplitOdeSystem: OdeSystem {
    /// The linear oscillators `L`.
    fn oscillators(&self) -> &Oscillators;
    /// Writes `N(y) = f(y) − L y` into `dy`: zero at the oscillators'
    /// positions, and their accelerations without `−ω² x − c ẋ`.
    fn nonlinear_rhs(&self, y: &[f64], dy: &mut [f64], ws: &mut Self::Workspace);
}

/// The four stage derivatives and a stage state, sized once.
#[derive(Debug, Clone)]
pub struct Rk4 {
    k1: Vec<f64>,
    k2: Vec<f64>,
    k3: Vec<f64>,
    k4: Vec<f64>,
    stage: Vec<f64>,
    /// Right-hand-side evaluations so far.
    pub evaluations: u64,
    /// The first stage already holds `f(y)` of the state the next step starts from.
    primed: bool,
}

impl Rk4 {
    /// An integrator for states of length `len`.
    pub fn new(len: usize) -> Self {
        Rk4 {
            k1: vec![0.0; len],
            k2: vec![0.0; len],
            k3: vec![0.0; len],
            k4: vec![0.0; len],
            stage: vec![0.0; len],
            evaluations: 0,
            primed: false,
        }
    }

    /// Advances `y` by one step `h`. `at_start` sees the workspace right
    /// after the first stage, i.e. the right-hand side evaluated at the
    /// accepted state `y_n` (or, when primed, the workspace as the caller
    /// left it after evaluating `f(y_n)` itself).
    pub fn step<S: OdeSystem>(
        &mut self,
        system: &S,
        y: &mut [f64],
        h: f64,
        ws: &mut S::Workspace,
        mut at_start: impl FnMut(&S::Workspace),
    ) {
        self.begin(system, y, ws);
        at_start(ws);
        self.finish(system, y, h, ws);
    }

    /// The first stage `f(y_n)`, unless primed; it does not depend on the
    /// step, so a step rejected by the caller can be retried shorter
    /// after [`Self::finish`] without evaluating it again.
    pub fn begin<S: OdeSystem>(&mut self, system: &S, y: &[f64], ws: &mut S::Workspace) {
        if !std::mem::take(&mut self.primed) {
            system.rhs(y, &mut self.k1, ws);
            self.evaluations += 1;
        }
    }

    /// The other three stages and the update of `y` by `h`; `stage` keeps
    /// the last stage's state `y_n + h·k3`.
    pub fn finish<S: OdeSystem>(&mut self, system: &S, y: &mut [f64], h: f64, ws: &mut S::Workspace) {
        axpy_into(&mut self.stage, y, &self.k1, 0.5 * h);
        system.rhs(&self.stage, &mut self.k2, ws);
        axpy_into(&mut self.stage, y, &self.k2, 0.5 * h);
        system.rhs(&self.stage, &mut self.k3, ws);
        axpy_into(&mut self.stage, y, &self.k3, h);
        system.rhs(&self.stage, &mut self.k4, ws);
        let w = h / 6.0;
        let n = y.len();
        let (k1, k2, k3, k4) = (&self.k1[..n], &self.k2[..n], &self.k3[..n], &self.k4[..n]);
        for i in 0..n {
            y[i] += w * (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i]);
        }
        if let Some(i) = system.clock() {
            y[i] = self.stage[i];
        }
        self.evaluations += 3;
    }
}

/// `out = y + a·k`.
#[inline]
fn axpy_into(out: &mut [f64], y: &[f64], k: &[f64], a: f64) {
    let n = out.len();
    let (y, k) = (&y[..n], &k[..n]);
    for i in 0..n {
        out[i] = y[i] + a * k[i];
    }
}

/// The matrix functions of every oscillator's `L = [0 1; −ω² −c]` that one
/// step `h` needs, for `[x; v]` pairs:
///
/// - `exp(L h/2)` and `exp(L h)` in full (`[a11 a12; a21 a22]`),
/// - `(h/2)·φ1(L h/2)·e_v` and `h·f_i(L h)·e_v` for the combinations
///   `f_1 = φ1 − 3φ2 + 4φ3`, `f_2 = 2φ2 − 4φ3`, `f_3 = −φ2 + 4φ3` of
///   ETDRK4, applied to a forcing in the velocity slot only (`e_v`), as
///   `(into x, into v)` pairs.
#[derive(Debug, Clone)]
struct Propagators {
    step: f64,
    half: [Vec<f64>; 4],
    half_forcing: [Vec<f64>; 2],
    full: [Vec<f64>; 4],
    forcing: [[Vec<f64>; 2]; 3],
}

impl Propagators {
    fn new(count: usize) -> Self {
        let v = || vec![0.0; count];
        Propagators {
            step: f64::NAN,
            half: [v(), v(), v(), v()],
            half_forcing: [v(), v()],
            full: [v(), v(), v(), v()],
            forcing: [[v(), v()], [v(), v()], [v(), v()]],
        }
    }

    /// Sets the coefficients for step `h` (in place; nothing allocated).
    fn set(&mut self, osc: &Oscillators, h: f64) {
        self.fill(h, |k| {
            let (omega2, c) = (osc.stiffness[k], osc.damping[k]);
            (OscillatorFunctions::new(omega2, c, 0.5 * h), OscillatorFunctions::new(omega2, c, h))
        }, osc.len());
    }

    /// Sets the coefficients for step `h` from each oscillator's functions
    /// at `h/2` and `h` (`functions(k)`).
    fn fill(&mut self, h: f64, functions: impl Fn(usize) -> (OscillatorFunctions, OscillatorFunctions), count: usize) {
        self.step = h;
        for k in 0..count {
            let (half, full) = functions(k);
            for i in 0..4 {
                self.half[i][k] = half.exponential[i];
                self.full[i][k] = full.exponential[i];
            }
            for i in 0..2 {
                self.half_forcing[i][k] = 0.5 * h * half.phi[0][i];
                let [p1, p2, p3] = [full.phi[0][i], full.phi[1][i], full.phi[2][i]];
                self.forcing[0][i][k] = h * (p1 - 3.0 * p2 + 4.0 * p3);
                self.forcing[1][i][k] = h * (2.0 * p2 - 4.0 * p3);
                self.forcing[2][i][k] = h * (-p2 + 4.0 * p3);
            }
        }
    }
}

/// The coefficients of the steps `H, H/2, …, H/2^DYADIC_LEVELS` from one
/// exponential per oscillator at the finest time and squarings
/// ([`OscillatorFunctions::doubling`]): the halved steps of the accuracy
/// control and its peak search cost about as much as one set.
#[derive(Debug, Clone)]
struct DyadicPropagators {
    /// `levels[j]` holds the step `H/2^j`.
    levels: Vec<Propagators>,
    /// Scratch: each oscillator's functions at `H/2^j`, `j = 0..=DYADIC_LEVELS + 1`.
    chain: Vec<OscillatorFunctions>,
}

/// Finest level of [`DyadicPropagators`]: the accuracy control halves a
/// step [`crate::step_control::MAX_LEVEL`] times and its peak search
/// divides the finest pieces by 16.
pub const DYADIC_LEVELS: usize = 10;

impl DyadicPropagators {
    fn new(count: usize) -> Self {
        let zero = OscillatorFunctions { exponential: [0.0; 4], phi: [[0.0; 2]; 3] };
        DyadicPropagators {
            levels: (0..=DYADIC_LEVELS).map(|_| Propagators::new(count)).collect(),
            chain: vec![zero; (DYADIC_LEVELS + 2) * count],
        }
    }

    /// The base step `H` (NaN before the first [`Self::set`]).
    fn step(&self) -> f64 {
        self.levels[0].step
    }

    fn set(&mut self, osc: &Oscillators, step: f64) {
        let (n, depth) = (osc.len(), DYADIC_LEVELS + 2);
        let finest = step / (1u64 << (depth - 1)) as f64;
        for k in 0..n {
            OscillatorFunctions::doubling(osc.stiffness[k], osc.damping[k], finest, &mut self.chain[k * depth..(k + 1) * depth]);
        }
        // chain[k·depth + i] is at finest·2^i, i.e. at H/2^(depth − 1 − i).
        let chain = &self.chain;
        for (j, level) in self.levels.iter_mut().enumerate() {
            let full = depth - 1 - j;
            level.fill(step / (1u64 << j) as f64, |k| (chain[k * depth + full - 1], chain[k * depth + full]), n);
        }
    }

    /// The level holding step `h`, if `h = H/2^j` exactly.
    fn level_of(&self, h: f64) -> Option<usize> {
        let step = self.step();
        (0..=DYADIC_LEVELS).find(|&j| step / (1u64 << j) as f64 == h)
    }
}

/// `exp(τL)` and `φ_j(τL)·e_v` (`j = 1, 2, 3`) of one oscillator
/// `L = [0 1; −ω² −c]`, with `φ_1(z) = (e^z − 1)/z`, `φ_{j+1}(z) = (φ_j(z) − 1/j!)/z`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OscillatorFunctions {
    /// `exp(τL)`, row-major.
    pub exponential: [f64; 4],
    /// `φ_j(τL)·e_v` as `(x, v)` for `j = 1, 2, 3`.
    pub phi: [[f64; 2]; 3],
}

impl OscillatorFunctions {
    /// The functions for `ω² = omega2`, `c = damping` and time `tau`.
    ///
    /// Computed as one exponential of the augmented matrix
    /// `[A e_v 0 0; 0 0 1 0; 0 0 0 1; 0 0 0 0]` (Al-Mohy and Higham), whose
    /// first row block holds `[exp(A) φ1(A)e_v φ2(A)e_v φ3(A)e_v]`, with
    /// `A = τ·D⁻¹LD` balanced by `D = diag(1/ω, 1)` so that its entries are
    /// `τω` and `τc` instead of `τ` and `τω²`; no cancellation for any `τω`.
    pub fn new(omega2: f64, damping: f64, tau: f64) -> Self {
        Self::from_augmented(&small_expm(Self::augmented(omega2, damping, tau)), omega2.sqrt())
    }

    /// The functions at `τ, 2τ, 4τ, …` (as many as `out` holds) from one
    /// exponential at `τ`: with `M_τ` the augmented matrix of [`Self::new`],
    /// `exp(M_{2τ}) = D⁻¹ exp(M_τ)² D`, `D = diag(1, 1, 1/2, 1/4, 1/8)`
    /// (`M_{2τ} = D⁻¹ (2 M_τ) D`), which is the squaring phase of the
    /// exponential itself.
    pub fn doubling(omega2: f64, damping: f64, tau: f64, out: &mut [OscillatorFunctions]) {
        let omega = omega2.sqrt();
        let mut e = small_expm(Self::augmented(omega2, damping, tau));
        let d = [1.0, 1.0, 0.5, 0.25, 0.125];
        for (i, slot) in out.iter_mut().enumerate() {
            if i > 0 {
                let mut squared = [[0.0; 5]; 5];
                for (r, row) in squared.iter_mut().enumerate() {
                    for (c, x) in row.iter_mut().enumerate() {
                        *x = (0..5).map(|k| e[r][k] * e[k][c]).sum::<f64>() * d[c] / d[r];
                    }
                }
                e = squared;
            }
            *slot = Self::from_augmented(&e, omega);
        }
    }

    /// `M_τ`: `[A e_v 0 0; 0 0 1 0; 0 0 0 1; 0 0 0 0]` with `A` balanced.
    fn augmented(omega2: f64, damping: f64, tau: f64) -> [[f64; 5]; 5] {
        let omega = omega2.sqrt();
        let mut m = [[0.0; 5]; 5];
        m[0][1] = tau * omega;
        m[1][0] = -tau * omega;
        m[1][1] = -tau * damping;
        m[1][2] = 1.0;
        m[2][3] = 1.0;
        m[3][4] = 1.0;
        m
    }

    /// The functions from `exp(M_τ)`, undoing the balancing: `x = x̂/ω`.
    fn from_augmented(e: &[[f64; 5]; 5], omega: f64) -> Self {
        let exponential = [e[0][0], e[0][1] / omega, e[1][0] * omega, e[1][1]];
        let phi = [[e[0][2] / omega, e[1][2]], [e[0][3] / omega, e[1][3]], [e[0][4] / omega, e[1][4]]];
        OscillatorFunctions { exponential, phi }
    }
}

/// Exponential of a small dense matrix by scaling and squaring with a
/// Taylor polynomial (degree 13 on a norm ≤ 1/4: truncation below
/// `(1/4)^14/14!·e^{1/4}` = 5e-20 relative, far below rounding).
fn small_expm<const N: usize>(m: [[f64; N]; N]) -> [[f64; N]; N] {
    let norm = (0..N).map(|j| (0..N).map(|i| m[i][j].abs()).sum::<f64>()).fold(0.0, f64::max);
    if !norm.is_finite() {
        // No exponential to take (an overflowing rate): NaN, which the
        // callers' finiteness checks report, instead of 2^31 squarings.
        return [[f64::NAN; N]; N];
    }
    let squarings = if norm > 0.25 { (norm / 0.25).log2().ceil() as i32 } else { 0 };
    let scale = 0.5f64.powi(squarings);
    let mut a = m;
    for row in a.iter_mut() {
        for x in row.iter_mut() {
            *x *= scale;
        }
    }
    let multiply = |x: &[[f64; N]; N], y: &[[f64; N]; N]| {
        let mut z = [[0.0; N]; N];
        for i in 0..N {
            for k in 0..N {
                for j in 0..N {
                    z[i][j] += x[i][k] * y[k][j];
                }
            }
        }
        z
    };
    // Horner: I + a(I + a/2(I + a/3(…)))
    let mut r = [[0.0; N]; N];
    for (i, row) in r.iter_mut().enumerate() {
        row[i] = 1.0;
    }
    for degree in (1..=13).rev() {
        let mut t = multiply(&a, &r);
        for (i, row) in t.iter_mut().enumerate() {
            for x in row.iter_mut() {
                *x /= degree as f64;
            }
            row[i] += 1.0;
        }
        r = t;
    }
    for _ in 0..squarings {
        r = multiply(&r, &r);
    }
    r
}

/// Exponential time differencing RK4 (Cox and Matthews, 2002) for
/// `ẏ = L y + N(y)` with `L` the system's [`Oscillators`]:
///
/// ```text
/// a = e^{Lh/2} y + (h/2) φ1(Lh/2) N(y)
/// b = e^{Lh/2} y + (h/2) φ1(Lh/2) N(a)
/// c = e^{Lh/2} a + (h/2) φ1(Lh/2) (2N(b) − N(y))
/// y ← e^{Lh} y + h [f1 N(y) + f2 (N(a) + N(b)) + f3 N(c)]
/// f1 = φ1 − 3φ2 + 4φ3,  f2 = 2φ2 − 4φ3,  f3 = −φ2 + 4φ3   (at Lh)
/// ```
///
/// Exact for the free oscillators and for any constant forcing, so a static
/// equilibrium stays exactly at rest (V5) however large `h·ω` is; where
/// `L = 0` it is classical RK4 term for term.
#[derive(Debug, Clone)]
pub struct ExponentialRk4 {
    k1: Vec<f64>,
    ka: Vec<f64>,
    kb: Vec<f64>,
    kc: Vec<f64>,
    a: Vec<f64>,
    stage: Vec<f64>,
    /// The regular step and its halvings ([`Self::prepare_halvings`]).
    dyadic: DyadicPropagators,
    /// Other steps: the two most recent distinct ones (say, a shorter last
    /// step), so neither is recomputed.
    functions: [Propagators; 2],
    /// Which of `functions` was set most recently.
    latest: usize,
    /// Right-hand-side evaluations so far.
    pub evaluations: u64,
    /// The first stage already holds `N(y)` of the state the next step starts from.
    primed: bool,
    /// The oscillators every coefficient above was computed for: where the
    /// system's change (a moving window over a varying track, model.md
    /// §2.4), all are computed again ([`Self::follow`]).
    computed_for: Oscillators,
}

/// The index ranges of a state outside the oscillators.
fn outside(osc: &Oscillators, len: usize) -> [std::ops::Range<usize>; 3] {
    let n = osc.len();
    let (p, v) = (osc.positions, osc.velocities);
    debug_assert!(p + n <= v && v + n <= len);
    [0..p, p + n..v, v + n..len]
}

impl ExponentialRk4 {
    /// An integrator for states of length `len` holding `oscillators`.
    pub fn new(len: usize, oscillators: &Oscillators) -> Self {
        ExponentialRk4 {
            k1: vec![0.0; len],
            ka: vec![0.0; len],
            kb: vec![0.0; len],
            kc: vec![0.0; len],
            a: vec![0.0; len],
            stage: vec![0.0; len],
            dyadic: DyadicPropagators::new(oscillators.len()),
            functions: [Propagators::new(oscillators.len()), Propagators::new(oscillators.len())],
            latest: 0,
            evaluations: 0,
            primed: false,
            computed_for: oscillators.clone(),
        }
    }

    /// Drops every coefficient computed for other oscillators than `osc`
    /// (comparing `2n` values: cheap beside a step), without allocating.
    fn follow(&mut self, osc: &Oscillators) {
        if self.computed_for.stiffness != osc.stiffness || self.computed_for.damping != osc.damping {
            self.computed_for.stiffness.clone_from(&osc.stiffness);
            self.computed_for.damping.clone_from(&osc.damping);
            for level in &mut self.dyadic.levels {
                level.step = f64::NAN;
            }
            for f in &mut self.functions {
                f.step = f64::NAN;
            }
        }
    }

    /// Prepares the coefficients of `step` and of its halvings down to
    /// `step/2^DYADIC_LEVELS` at once (unless they are ready).
    pub fn prepare_halvings(&mut self, oscillators: &Oscillators, step: f64) {
        self.follow(oscillators);
        if self.dyadic.step() != step {
            self.dyadic.set(oscillators, step);
        }
    }

    /// The coefficients for step `h`: a prepared halving, or one of the two
    /// most recent other steps (set now if neither holds `h`).
    fn propagators_for<'a>(
        dyadic: &'a DyadicPropagators,
        functions: &'a mut [Propagators; 2],
        latest: &mut usize,
        osc: &Oscillators,
        h: f64,
    ) -> &'a Propagators {
        if let Some(j) = dyadic.level_of(h) {
            return &dyadic.levels[j];
        }
        if functions[*latest].step != h {
            if functions[1 - *latest].step != h {
                functions[1 - *latest].set(osc, h);
            }
            *latest = 1 - *latest;
        }
        &functions[*latest]
    }

    /// A half-step stage: `out = e^{Lh/2} base + (h/2) φ1(Lh/2) g` with
    /// `g = w·k + w2·k2` if `PAIR`, else `g = k` (`w = 1`, `w2 = 0`, the
    /// same values without the arithmetic); RK4's `base + h/2·g` outside
    /// the oscillators.
    #[allow(clippy::too_many_arguments)]
    #[inline]
    fn half_stage<const PAIR: bool>(
        f: &Propagators,
        osc: &Oscillators,
        h: f64,
        out: &mut [f64],
        base: &[f64],
        k: &[f64],
        w: f64,
        k2: &[f64],
        w2: f64,
    ) {
        let len = out.len();
        for r in outside(osc, len) {
            let (o, b, k, k2) = (&mut out[r.clone()], &base[r.clone()], &k[r.clone()], &k2[r]);
            for i in 0..o.len() {
                let g = if PAIR { w * k[i] + w2 * k2[i] } else { k[i] };
                o[i] = b[i] + 0.5 * h * g;
            }
        }
        let n = osc.len();
        let (p, v) = (osc.positions, osc.velocities);
        let [e11, e12, e21, e22] = &f.half;
        let [fx, fv] = &f.half_forcing;
        let (bx, bv, gv, g2) = (&base[p..p + n], &base[v..v + n], &k[v..v + n], &k2[v..v + n]);
        let (e11, e12, e21, e22, fx, fv) = (&e11[..n], &e12[..n], &e21[..n], &e22[..n], &fx[..n], &fv[..n]);
        let (ox, ov) = out.split_at_mut(v);
        let (ox, ov) = (&mut ox[p..p + n], &mut ov[..n]);
        for i in 0..n {
            let g = if PAIR { w * gv[i] + w2 * g2[i] } else { gv[i] };
            ox[i] = e11[i] * bx[i] + e12[i] * bv[i] + fx[i] * g;
            ov[i] = e21[i] * bx[i] + e22[i] * bv[i] + fv[i] * g;
        }
    }

    /// Advances `y` by one step `h`; `at_start` as in [`Rk4::step`].
    pub fn step<S: SplitOdeSystem>(
        &mut self,
        system: &S,
        y: &mut [f64],
        h: f64,
        ws: &mut S::Workspace,
        mut at_start: impl FnMut(&S::Workspace),
    ) {
        self.begin(system, y, ws);
        at_start(ws);
        self.finish(system, y, h, ws);
    }

    /// The first stage `N(y_n)`, unless primed (as [`Rk4::begin`]).
    pub fn begin<S: SplitOdeSystem>(&mut self, system: &S, y: &[f64], ws: &mut S::Workspace) {
        if !std::mem::take(&mut self.primed) {
            system.nonlinear_rhs(y, &mut self.k1, ws);
            self.evaluations += 1;
        }
    }

    /// The other three stages and the update of `y` by `h`; `stage` keeps
    /// the last stage's state `c`.
    pub fn finish<S: SplitOdeSystem>(&mut self, system: &S, y: &mut [f64], h: f64, ws: &mut S::Workspace) {
        let osc = system.oscillators();
        self.follow(osc);
        let f = Self::propagators_for(&self.dyadic, &mut self.functions, &mut self.latest, osc, h);
        Self::half_stage::<false>(f, osc, h, &mut self.a, y, &self.k1, 1.0, &self.k1, 0.0);
        system.nonlinear_rhs(&self.a, &mut self.ka, ws);
        Self::half_stage::<false>(f, osc, h, &mut self.stage, y, &self.ka, 1.0, &self.ka, 0.0);
        system.nonlinear_rhs(&self.stage, &mut self.kb, ws);
        // c = e^{Lh/2} a + (h/2) φ1(Lh/2) (2 N(b) − N(y))
        Self::half_stage::<true>(f, osc, h, &mut self.stage, &self.a, &self.kb, 2.0, &self.k1, -1.0);
        system.nonlinear_rhs(&self.stage, &mut self.kc, ws);
        let len = y.len();
        let (k1, ka, kb, kc) = (&self.k1[..len], &self.ka[..len], &self.kb[..len], &self.kc[..len]);
        for r in outside(osc, len) {
            let (y, k1, ka, kb, kc) = (&mut y[r.clone()], &k1[r.clone()], &ka[r.clone()], &kb[r.clone()], &kc[r]);
            for i in 0..y.len() {
                y[i] += h * ((k1[i] + kc[i]) / 6.0 + (ka[i] + kb[i]) / 3.0);
            }
        }
        if let Some(i) = system.clock() {
            y[i] = self.stage[i];
        }
        let n = osc.len();
        let (p, v) = (osc.positions, osc.velocities);
        let [e11, e12, e21, e22] = &f.full;
        let [[f1x, f1v], [f2x, f2v], [f3x, f3v]] = &f.forcing;
        let (e11, e12, e21, e22) = (&e11[..n], &e12[..n], &e21[..n], &e22[..n]);
        let (f1x, f1v, f2x, f2v, f3x, f3v) = (&f1x[..n], &f1v[..n], &f2x[..n], &f2v[..n], &f3x[..n], &f3v[..n]);
        let (g1, ga, gb, gc) = (&k1[v..v + n], &ka[v..v + n], &kb[v..v + n], &kc[v..v + n]);
        let (yx, yv) = y.split_at_mut(v);
        let (yx, yv) = (&mut yx[p..p + n], &mut yv[..n]);
        for i in 0..n {
            let (x, u) = (yx[i], yv[i]);
            let gab = ga[i] + gb[i];
            yx[i] = e11[i] * x + e12[i] * u + f1x[i] * g1[i] + f2x[i] * gab + f3x[i] * gc[i];
            yv[i] = e21[i] * x + e22[i] * u + f1v[i] * g1[i] + f2v[i] * gab + f3v[i] * gc[i];
        }
        self.evaluations += 3;
    }
}

/// Either integrator, chosen by `solver.method`.
#[derive(Debug, Clone)]
pub enum Integrator {
    /// Classical RK4.
    Rk4(Rk4),
    /// The exponential RK4 (ETDRK4 on the rail modes).
    ExponentialRk4(Box<ExponentialRk4>),
}

impl Integrator {
    /// The integrator for `method` and a system with state length `len`:
    /// classical RK4 for `rk4`, else the exponential RK4 (`exact_linear` is
    /// not a Runge–Kutta method and runs [`crate::track::exact`] instead;
    /// callers resolve `auto` first, [`crate::params::Params::integration_method`]).
    pub fn new(method: crate::params::IntegrationMethod, len: usize, oscillators: &Oscillators) -> Self {
        match method {
            crate::params::IntegrationMethod::Rk4 => Integrator::Rk4(Rk4::new(len)),
            _ => Integrator::ExponentialRk4(Box::new(ExponentialRk4::new(len, oscillators))),
        }
    }

    /// One step `h`; `at_start` as in [`Rk4::step`].
    #[inline]
    pub fn step<S: SplitOdeSystem>(
        &mut self,
        system: &S,
        y: &mut [f64],
        h: f64,
        ws: &mut S::Workspace,
        at_start: impl FnMut(&S::Workspace),
    ) {
        match self {
            Integrator::Rk4(i) => i.step(system, y, h, ws, at_start),
            Integrator::ExponentialRk4(i) => i.step(system, y, h, ws, at_start),
        }
    }

    /// The first stage at `y` (unless primed); see [`Rk4::begin`].
    #[inline]
    pub fn begin<S: SplitOdeSystem>(&mut self, system: &S, y: &[f64], ws: &mut S::Workspace) {
        match self {
            Integrator::Rk4(i) => i.begin(system, y, ws),
            Integrator::ExponentialRk4(i) => i.begin(system, y, ws),
        }
    }

    /// Prepares the coefficients of `step` and its halvings (the exponential
    /// RK4's; classical RK4 has none).
    pub fn prepare_halvings(&mut self, oscillators: &Oscillators, step: f64) {
        if let Integrator::ExponentialRk4(i) = self {
            i.prepare_halvings(oscillators, step);
        }
    }

    /// The rest of the step `h` after [`Self::begin`].
    #[inline]
    pub fn finish<S: SplitOdeSystem>(&mut self, system: &S, y: &mut [f64], h: f64, ws: &mut S::Workspace) {
        match self {
            Integrator::Rk4(i) => i.finish(system, y, h, ws),
            Integrator::ExponentialRk4(i) => i.finish(system, y, h, ws),
        }
    }

    /// The state of the last stage of the last step, a lower-order
    /// approximation of the new state: its velocities against the new
    /// state's give the embedded error estimate `h/6·(k4 − f(y_{n+1}))` of
    /// the positions ([`crate::step_control`]).
    pub fn last_stage(&self) -> &[f64] {
        match self {
            Integrator::Rk4(i) => &i.stage,
            Integrator::ExponentialRk4(i) => &i.stage,
        }
    }

    /// Whether the first stage is the full `f(y)` (RK4) or the exponential
    /// method's `N(y)`.
    pub fn first_stage_is_full(&self) -> bool {
        matches!(self, Integrator::Rk4(_))
    }

    /// The first-stage buffer, for a caller that evaluates the right-hand
    /// side at the current state anyway (outputs) and then calls
    /// [`Self::prime`]: the next step starts from it instead of evaluating
    /// it again.
    pub fn first_stage_mut(&mut self) -> &mut [f64] {
        match self {
            Integrator::Rk4(i) => &mut i.k1,
            Integrator::ExponentialRk4(i) => &mut i.k1,
        }
    }

    /// Declares the first-stage buffer valid (`true`) for the state the next
    /// step starts from, or stale (`false`).
    pub fn prime(&mut self, valid: bool) {
        match self {
            Integrator::Rk4(i) => i.primed = valid,
            Integrator::ExponentialRk4(i) => i.primed = valid,
        }
    }

    /// Right-hand-side evaluations so far.
    pub fn evaluations(&self) -> u64 {
        match self {
            Integrator::Rk4(i) => i.evaluations,
            Integrator::ExponentialRk4(i) => i.evaluations,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::OscillatorFunctions;

    /// The halvings' coefficients from one exponential and squarings equal
    /// the exponential taken at each step, for soft and stiff modes.
    #[test]
    fn doubling_equals_the_exponential_at_every_level() {
        for (omega2, damping) in [(1.0e6, 2.0), (3.4e6, 55.0), (6.6e9, 400.0)] {
            let mut chain = [OscillatorFunctions { exponential: [0.0; 4], phi: [[0.0; 2]; 3] }; 12];
            let finest = 1e-4 / 2048.0;
            OscillatorFunctions::doubling(omega2, damping, finest, &mut chain);
            for (i, got) in chain.iter().enumerate() {
                let tau = finest * (1u64 << i) as f64;
                let want = OscillatorFunctions::new(omega2, damping, tau);
                let scale = want.exponential.iter().chain(want.phi.iter().flatten()).fold(0.0f64, |m, v| m.max(v.abs()));
                let worst = got
                    .exponential
                    .iter()
                    .zip(&want.exponential)
                    .chain(got.phi.iter().flatten().zip(want.phi.iter().flatten()))
                    .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
                assert!(worst <= 1e-12 * scale, "ω² {omega2}, τ {tau}: {worst:e} of {scale:e}");
            }
        }
    }

    /// An overflowing rate gives NaN at once (it was 2^31 squarings).
    #[test]
    fn an_infinite_rate_gives_nan_instead_of_hanging() {
        let f = OscillatorFunctions::new(f64::INFINITY, 0.0, 1e-4);
        assert!(f.exponential.iter().all(|v| v.is_nan()));
    }
}
