//! Enduring contacts in a network (docs/physics.md, "Step-averaged force",
//! "In a contact network"): a column of beads resting on a wall under
//! gravity, each bead touching its neighbours, integrated with the hosts'
//! leapfrog by `demcontact_analysis::scene::Column`.
//!
//! The step average predicts the step's rate from this contact's own force
//! (implicitly) and the rest of the relative acceleration, G, from the last
//! step. In a network G is the neighbours' forces, so it lags by a step. The
//! tests measure what that does to the column's slowest mode, whose
//! neighbours' forces move with its own:
//! - its decay rate against the continuous law's (the damped eigenvalue of
//!   the linearised column, M ẍ + C ẋ + K x = 0): point evaluation over-damps
//!   it at first order in dt, the step average under-damps it at second
//!   order (its error falls 4× per halving of dt, point's 2×);
//! - the largest stable step of the perturbed column is no smaller with the
//!   step average than with point evaluation.
//!
//! Material: glass-like beads, R = 2 mm, E = 5 MPa, ν = 0.45, ρ = 2500 kg/m³, on a
//! wall of the same material; Tsuji law, force criterion, e = 0.5.

use demcontact::{Body, DampingSpec, Integration, Law, LawConfig, NormalModel, Pair, Separation};
use demcontact_analysis::scene::{static_overlap, tangent_stiffness, Column, Load, Member, Rule};
use nalgebra::{DMatrix, DVector};
use std::f64::consts::PI;

const G: f64 = 9.81;
const RADIUS: f64 = 0.002;

fn bead() -> Body {
    Body::sphere(5e6, 0.45, RADIUS, 2500.0)
}

fn config(model: NormalModel) -> LawConfig {
    LawConfig::new(model, Separation::Force, DampingSpec::Restitution(0.5))
        .with_stiffness(1e4)
        .with_reference_speed(0.1)
}

/// `n` beads resting on a wall: their static heights, the contacts' pairs
/// and the linearised column (stiffness and damping matrices over the
/// beads' heights: K_c = F_s'(δ_c), C_c = ∂F/∂δ' at the static overlaps).
struct RestingColumn {
    heights: Vec<f64>,
    pairs: Vec<Pair>,
    stiffness: DMatrix<f64>,
    damping: DMatrix<f64>,
    mass: f64,
}

impl RestingColumn {
    fn new(law: &Law, n: usize) -> RestingColumn {
        let b = bead();
        let wall = Pair::from_bodies(&b, &Body::wall(5e6, 0.45), 0.0).unwrap();
        let beads = Pair::from_bodies(&b, &b, 0.0).unwrap();
        let (mut heights, mut pairs) = (Vec::new(), Vec::new());
        let mut stiffness = DMatrix::<f64>::zeros(n, n);
        let mut damping = DMatrix::<f64>::zeros(n, n);
        let mut z = 0.0;
        for c in 0..n {
            // contact c: between bead c − 1 (the wall for c = 0) and bead c,
            // carrying the weight of beads c..n
            let pair = if c == 0 { wall } else { beads };
            let overlap = static_overlap(law, &pair, (n - c) as f64 * b.mass * G).unwrap();
            let k = tangent_stiffness(law, &pair, overlap);
            // the force is linear in the rate at a fixed overlap (all laws)
            let rate = 1e-3;
            let viscosity =
                (law.normal_force(&pair, overlap, rate) - law.normal_force(&pair, overlap, -rate)) / (2.0 * rate);
            for (m, value) in [(&mut stiffness, k), (&mut damping, viscosity)] {
                m[(c, c)] += value;
                if c > 0 {
                    m[(c - 1, c - 1)] += value;
                    m[(c, c - 1)] -= value;
                    m[(c - 1, c)] -= value;
                }
            }
            z += if c == 0 { RADIUS } else { 2.0 * RADIUS } - overlap;
            heights.push(z);
            pairs.push(pair);
        }
        RestingColumn {
            heights,
            pairs,
            stiffness,
            damping,
            mass: b.mass,
        }
    }

    /// The overlap of the bottom contact (bead on the wall) at rest [m].
    fn bottom_overlap(&self) -> f64 {
        RADIUS - self.heights[0]
    }

    /// The undamped modes' circular frequencies, ascending, and the slowest
    /// mode's shape.
    fn modes(&self) -> (Vec<f64>, DVector<f64>) {
        let eig = (&self.stiffness / self.mass).symmetric_eigen();
        let mut order: Vec<usize> = (0..eig.eigenvalues.len()).collect();
        order.sort_by(|&i, &j| eig.eigenvalues[i].total_cmp(&eig.eigenvalues[j]));
        let omegas = order.iter().map(|&i| eig.eigenvalues[i].sqrt()).collect();
        (omegas, eig.eigenvectors.column(order[0]).into())
    }

    /// Decay rate σ [1/s] of the continuous linearised column's slowest
    /// mode: −Re λ of the damped eigenvalue nearest the undamped ω_1.
    fn continuous_decay_rate(&self) -> f64 {
        let n = self.heights.len();
        let mut a = DMatrix::<f64>::zeros(2 * n, 2 * n);
        for i in 0..n {
            a[(i, n + i)] = 1.0;
            for j in 0..n {
                a[(n + i, j)] = -self.stiffness[(i, j)] / self.mass;
                a[(n + i, n + j)] = -self.damping[(i, j)] / self.mass;
            }
        }
        let omega = self.modes().0[0];
        let lambda = a
            .complex_eigenvalues()
            .iter()
            .filter(|l| l.im > 0.0)
            .min_by(|x, y| (x.norm() - omega).abs().total_cmp(&(y.norm() - omega).abs()))
            .copied()
            .unwrap();
        -lambda.re
    }

    /// The column at rest plus `shape` (scaled to `amplitude` [m] at its
    /// largest entry), or plus velocities `kick` [m/s].
    fn column(&self, law: &Law, offsets: &[f64], kick: &[f64]) -> Column {
        let mut members = vec![Member::wall(0.0)];
        for (i, &z) in self.heights.iter().enumerate() {
            let mut s = Member::sphere(RADIUS, self.mass, z + offsets[i]);
            s.load = Load::Constant(-self.mass * G);
            s.v = kick[i];
            members.push(s);
        }
        let n = self.heights.len();
        Column::new(members, vec![*law; n], self.pairs.clone(), Rule::Law).unwrap()
    }
}

/// The slowest mode's decay rate σ [1/s] in the host scheme at dt = T_1 /
/// `steps_per_period`: the column starts in the mode's shape at 1e-4 of the
/// bottom overlap (linear to 1e-4), the mode's coordinate q = φ·(z − z_s) is
/// recorded each step, its extremes are located by parabolas through three
/// samples, and σ is the least-squares slope of ln |q| at the extremes over
/// a decay of e^{-12} (from the first quarter on, after the other modes,
/// which decay faster, have gone; above the round-off of z).
fn measured_decay_rate(model: NormalModel, integration: Integration, n: usize, steps_per_period: f64) -> f64 {
    let law = Law::new(&config(model).with_integration(integration)).unwrap();
    let column = RestingColumn::new(&law, n);
    let (omegas, phi) = column.modes();
    let zeta = column.continuous_decay_rate() / omegas[0];
    let dt = 2.0 * PI / omegas[0] / steps_per_period;
    let amplitude = 1e-4 * column.bottom_overlap();
    let offsets: Vec<f64> = phi.iter().map(|p| amplitude * p / phi.amax()).collect();
    let mut col = column.column(&law, &offsets, &vec![0.0; n]);
    let steps = (steps_per_period * 12.0 / (2.0 * PI * zeta)) as usize;
    let mut q = Vec::with_capacity(steps);
    for _ in 0..steps {
        col.step(dt).unwrap();
        q.push(
            (0..n)
                .map(|i| phi[i] * (col.members[i + 1].z - column.heights[i]))
                .sum::<f64>(),
        );
    }
    let mut extremes = Vec::new();
    for i in 1..steps - 1 {
        let (a, b, c) = (q[i - 1], q[i], q[i + 1]);
        if (b > a && b >= c) || (b < a && b <= c) {
            let shift = 0.5 * (a - c) / (a - 2.0 * b + c);
            extremes.push(((i as f64 + shift) * dt, (b - 0.25 * (a - c) * shift).abs().ln()));
        }
    }
    let first = extremes[0].1;
    let kept: Vec<(f64, f64)> = extremes.into_iter().filter(|e| e.1 > first - 12.0).collect();
    let fit = &kept[kept.len() / 4..];
    assert!(fit.len() >= 8, "{integration}: only {} extremes to fit", fit.len());
    let count = fit.len() as f64;
    let (mt, my) = (
        fit.iter().map(|e| e.0).sum::<f64>() / count,
        fit.iter().map(|e| e.1).sum::<f64>() / count,
    );
    let slope =
        fit.iter().map(|e| (e.0 - mt) * (e.1 - my)).sum::<f64>() / fit.iter().map(|e| (e.0 - mt).powi(2)).sum::<f64>();
    -slope
}

#[test]
fn the_slow_mode_of_a_column_decays_at_the_continuous_rate_to_the_schemes_order() {
    // Four beads: ω_max/ω_1 = 5.1, so at 40 steps per slow period the fastest
    // mode has ω_max dt = 0.80, at 160 0.20 (the usual DEM range). (At 320
    // the linear column's mode, 3e-11 m on overlaps of 3e-7 m, nears the
    // round-off of the heights late in the fit: both errors shift by 1.2e-3.)
    let n = 4;
    for model in [NormalModel::Tsuji, NormalModel::Hertz, NormalModel::Linear] {
        let law = Law::new(&config(model)).unwrap();
        let exact = RestingColumn::new(&law, n).continuous_decay_rate();
        let errors = |integration: Integration| -> Vec<f64> {
            [40.0, 80.0, 160.0]
                .iter()
                .map(|&s| measured_decay_rate(model, integration, n, s) / exact - 1.0)
                .collect()
        };
        let (point, average) = (errors(Integration::Point), errors(Integration::StepAverage));
        let show = |v: &[f64]| v.iter().map(|x| format!("{x:+.3e}")).collect::<Vec<_>>().join(", ");
        eprintln!(
            "{model}: σ = {exact:.6e}/s; relative error at 40, 80, 160 steps per slow period: point {}; step_average {}",
            show(&point),
            show(&average)
        );
        for pair in point.windows(2) {
            // first order, over-damping: the dashpot sees the rate half a step old
            assert!(pair[0] > 0.0 && pair[1] > 0.0, "{model}: point {point:?}");
            let ratio = pair[0] / pair[1];
            assert!(
                (1.8..=2.2).contains(&ratio),
                "{model}: point not first order: {point:?}"
            );
        }
        for pair in average.windows(2) {
            // second order, under-damping: G lags a step behind the
            // neighbours' forces, which move with this contact's own
            assert!(pair[0] < 0.0 && pair[1] < 0.0, "{model}: step_average {average:?}");
            let ratio = pair[0] / pair[1];
            assert!(
                (3.5..=4.5).contains(&ratio),
                "{model}: step_average not second order: {average:?}"
            );
        }
    }
}

/// Largest stable step of a column of `n` beads kicked at random, as
/// ω_max dt on a grid of 0.01 (ω_max the fastest undamped mode of the
/// linearised column): stable when the beads' largest displacement from
/// rest over the last 10 of 2,000 fastest periods is below that over the
/// first 10 (a stable column decays, an unstable one grows).
fn stability_limit(model: NormalModel, integration: Integration, n: usize) -> f64 {
    let law = Law::new(&config(model).with_integration(integration)).unwrap();
    let column = RestingColumn::new(&law, n);
    let omega_max = *column.modes().0.last().unwrap();
    // velocities up to 1e-4 ω_max δ_bottom: linear to about 1e-4
    let scale = 1e-4 * column.bottom_overlap();
    let mut seed: u64 = 15485863;
    let kick: Vec<f64> = (0..n)
        .map(|_| {
            seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            ((seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5) * 2.0 * scale * omega_max
        })
        .collect();
    let mut limit = 0.0;
    for i in 100..=300 {
        let omega_dt = i as f64 * 0.01;
        let dt = omega_dt / omega_max;
        let mut col = column.column(&law, &vec![0.0; n], &kick);
        let period = (2.0 * PI / omega_dt).ceil() as usize;
        let steps = 2000 * period;
        let (mut early, mut late) = (0.0f64, 0.0f64);
        let mut failed = false;
        for s in 0..steps {
            if col.step(dt).is_err() {
                failed = true;
                break;
            }
            let d = (0..n)
                .map(|b| (col.members[b + 1].z - column.heights[b]).abs())
                .fold(0.0, f64::max);
            if s < 10 * period {
                early = early.max(d);
            } else if s >= steps - 10 * period {
                late = late.max(d);
            }
        }
        // (NaN must count as unstable)
        if failed || late.partial_cmp(&early) != Some(std::cmp::Ordering::Less) {
            break;
        }
        limit = omega_dt;
    }
    limit
}

#[test]
fn the_step_average_keeps_the_columns_stable_step() {
    // On one contact point evaluation is stable for ω dt < 2(√(1 + ζ²) − ζ),
    // the step average up to 2 (docs/physics.md, "Stability"); in a column the
    // fastest mode sets the limit, for which the step average's G lags the
    // neighbours' forces (docs/physics.md, "In a contact network").
    // Measured: 1.40-1.56 (step average), 1.36-1.53 (point).
    for model in [NormalModel::Tsuji, NormalModel::Hertz, NormalModel::Linear] {
        for n in [2, 8, 20] {
            let point = stability_limit(model, Integration::Point, n);
            let average = stability_limit(model, Integration::StepAverage, n);
            eprintln!("{model}, {n} beads: largest stable ω_max dt: point {point:.2}, step_average {average:.2}");
            assert!(point > 1.0, "{model}, {n} beads: point {point}");
            assert!(
                average >= point,
                "{model}, {n} beads: step_average {average} < point {point}"
            );
        }
    }
}
