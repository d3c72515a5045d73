//! Exact rational reference for ray/sphere, from the definition: the closed segment
//! `{o + t·d : t ∈ [t_min, t_max]}` meets the closed ball `|p − c| ≤ r` iff the smallest value
//! over the segment of `g(t) = |o + t·d − c|² − r²` is `≤ 0`. `g` is a convex quadratic (or a
//! constant when `d = 0`), so its minimum over the interval is at the vertex `−β/a` clamped to
//! the interval.
//!
//! The entry and exit parameters are roots of `g`, irrational in general: they are located
//! exactly by sign tests on `g` (a root lies in `[lo, hi]` iff `g` changes sign there on the
//! right side of the vertex).

use super::q::*;
use num_traits::{ToPrimitive, Zero};

/// One ray/sphere case in exact arithmetic.
pub struct RefSphere {
    a: Q,
    beta: Q,
    gamma: Q,
    /// `None` = −∞.
    t_min: Option<Q>,
    /// `None` = +∞.
    t_max: Option<Q>,
    /// Magnitudes for the library's documented bound (f64 approximations).
    pub a_f: f64,
    pub b_abs_f: f64,
    pub disc_f: f64,
    pub sum_f: f64,
    /// The segment meets the ball.
    pub hit: bool,
    /// The start point (at a finite `t_min`) is in the ball, or `d = 0` and `o` is.
    pub start_inside: bool,
    /// The end point (at a finite `t_max`) is in the ball, or `d = 0`.
    pub end_inside: bool,
}

fn bound_of(t: f64) -> Result<Option<Q>, ()> {
    if t.is_nan() {
        Err(())
    } else if t.is_infinite() {
        Ok(None)
    } else {
        Ok(Some(q(t)))
    }
}

impl RefSphere {
    /// Panics on NaN (the tests build finite cases; t ends may be infinite).
    pub fn new(o: [f64; 3], d: [f64; 3], c: [f64; 3], r: f64, t_min: f64, t_max: f64) -> Self {
        let (o, d, c, r) = (q3(o), q3(d), q3(c), q(r));
        let f = sub(&o, &c);
        let a = dot(&d, &d);
        let beta = dot(&f, &d);
        let ff = dot(&f, &f);
        let gamma = &ff - &r * &r;
        let empty = t_min > t_max || t_min == f64::INFINITY || t_max == f64::NEG_INFINITY;
        let lo = bound_of(t_min).unwrap();
        let hi = bound_of(t_max).unwrap();
        let b_abs: Q = (0..3).map(|i| abs(&(&f[i] * &d[i]))).sum();
        let disc = &beta * &beta - &a * &gamma;
        let mut me = RefSphere {
            a_f: to_f64(&a),
            b_abs_f: to_f64(&b_abs),
            disc_f: to_f64(&disc),
            sum_f: to_f64(&(&ff + &r * &r)),
            a,
            beta,
            gamma,
            t_min: lo,
            t_max: hi,
            hit: false,
            start_inside: false,
            end_inside: false,
        };
        if empty || r < zero() {
            return me;
        }
        if me.a.is_zero() {
            let inside = me.gamma <= zero();
            me.hit = inside;
            me.start_inside = inside;
            me.end_inside = inside;
            return me;
        }
        // The vertex clamped to the interval.
        let mut tc = -(&me.beta) / &me.a;
        if let Some(lo) = &me.t_min {
            tc = max(&tc, lo);
        }
        if let Some(hi) = &me.t_max {
            tc = min(&tc, hi);
        }
        me.hit = me.g(&tc) <= zero();
        me.start_inside = me.hit && me.t_min.as_ref().is_some_and(|t| me.g(t) <= zero());
        me.end_inside = me.hit && me.t_max.as_ref().is_some_and(|t| me.g(t) <= zero());
        me
    }

    /// `g(t) = a t² + 2βt + γ`.
    pub fn g(&self, t: &Q) -> Q {
        &self.a * t * t + (&self.beta + &self.beta) * t + &self.gamma
    }

    fn vertex(&self) -> Q {
        -(&self.beta) / &self.a
    }

    /// The exact entry `max(t₀, t_min)` lies in `[lo, hi]` (call only on a hit).
    pub fn entry_in(&self, lo: &Q, hi: &Q) -> bool {
        assert!(self.hit);
        if self.start_inside {
            let t = self
                .t_min
                .clone()
                .expect("finite t_min when starting inside");
            return lo <= &t && &t <= hi;
        }
        // The smaller root t₀: g ≥ 0 left of it, ≤ 0 between it and the vertex.
        let v = self.vertex();
        let ge_lo = lo <= &v && self.g(lo) >= zero();
        let le_hi = hi >= &v || self.g(hi) <= zero();
        ge_lo && le_hi
    }

    /// The exact exit `min(t₁, t_max)` lies in `[lo, hi]` (call only on a hit).
    pub fn exit_in(&self, lo: &Q, hi: &Q) -> bool {
        assert!(self.hit);
        if self.end_inside {
            return match &self.t_max {
                Some(t) => lo <= t && t <= hi,
                None => false,
            };
        }
        let v = self.vertex();
        let ge_lo = lo <= &v || self.g(lo) <= zero();
        let le_hi = hi >= &v && self.g(hi) >= zero();
        ge_lo && le_hi
    }

    /// The library's documented bound on `|t − t_exact|` for unit roundoff `u`, given the
    /// computed `t` (|t_exact| ≤ |t| + bound is folded in), with a small safety factor for the
    /// f64 evaluation of the bound itself.
    pub fn t_bound(&self, u: f64, t: f64) -> f64 {
        let a = self.a_f;
        let s = self.disc_f.max(0.0).sqrt();
        let e = 24.0 * u * a * self.sum_f;
        let m = if s > 0.0 {
            (e / s).min(e.sqrt())
        } else {
            e.sqrt()
        };
        let base = (8.0 * u * (self.b_abs_f + s) + 2.0 * m) / a;
        let b = base + 8.0 * u * (t.abs() + base);
        b * (1.0 + 1e-6) + f64::MIN_POSITIVE
    }

    /// The parameter interval's ends as f64 (for messages).
    pub fn describe(&self) -> String {
        format!(
            "a={} beta={} gamma={} disc={} hit={} start_inside={}",
            self.a.to_f64().unwrap_or(f64::NAN),
            self.beta.to_f64().unwrap_or(f64::NAN),
            self.gamma.to_f64().unwrap_or(f64::NAN),
            self.disc_f,
            self.hit,
            self.start_inside
        )
    }
}
