//! Fixed-step classical fourth-order Runge–Kutta (model.md §7), the paper's
//! method. The step works in a workspace allocated once, so advancing the
//! state allocates nothing.

/// A first-order ODE system `ẏ = f(y)` (time enters through the state).
pub trait OdeSystem {
    /// Scratch memory the right-hand side may use.
    type Workspace;
    /// Writes `f(y)` into `dy`.
    fn rhs(&self, y: &[f64], dy: &mut [f64], ws: &mut Self::Workspace);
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
        }
    }

    /// Advances `y` by one step `h`. `at_start` sees the workspace right
    /// after the first stage, i.e. the right-hand side evaluated at the
    /// accepted state `y_n`.
    pub fn step<S: OdeSystem>(
        &mut self,
        system: &S,
        y: &mut [f64],
        h: f64,
        ws: &mut S::Workspace,
        mut at_start: impl FnMut(&S::Workspace),
    ) {
        system.rhs(y, &mut self.k1, ws);
        at_start(ws);
        Self::stage_state(&mut self.stage, y, &self.k1, 0.5 * h);
        system.rhs(&self.stage, &mut self.k2, ws);
        Self::stage_state(&mut self.stage, y, &self.k2, 0.5 * h);
        system.rhs(&self.stage, &mut self.k3, ws);
        Self::stage_state(&mut self.stage, y, &self.k3, h);
        system.rhs(&self.stage, &mut self.k4, ws);
        let w = h / 6.0;
        for (i, yi) in y.iter_mut().enumerate() {
            *yi += w * (self.k1[i] + 2.0 * (self.k2[i] + self.k3[i]) + self.k4[i]);
        }
        self.evaluations += 4;
    }

    fn stage_state(stage: &mut [f64], y: &[f64], k: &[f64], a: f64) {
        for ((s, &yi), &ki) in stage.iter_mut().zip(y).zip(k) {
            *s = yi + a * ki;
        }
    }
}
