//! The [`Watchdog`] of the damped methods: Gauss–Newton trials after a stall.

use nalgebra::RealField;

use super::point::Point;

/// Steps without the error halving after which [`IkMethod::Auto`](super::IkMethod::Auto) and
/// [`IkMethod::DampedLeastSquares`](super::IkMethod::DampedLeastSquares) try Gauss–Newton steps whatever they do to the error.
const STALL_STEPS: usize = 6;

/// The Gauss–Newton steps of the first such trial; each failed trial doubles it.
const TRIAL_STEPS: usize = 8;

/// The watchdog of the damped methods, a non-monotone strategy: near a singular
/// solution the damped steps crawl along a valley of ‖S e‖ that the undamped Newton
/// iteration crosses. After [`STALL_STEPS`] steps without the error halving (or where no
/// damped step reduces it), Gauss–Newton steps are taken unconditionally until one
/// halves the error; if none does within the trial, the iterate and λ go back to where
/// the trial began and the damped steps go on.
pub(super) struct Watchdog<T: RealField + Copy, const N: usize> {
    /// The error when it last halved, or where the trial began.
    anchor: T,
    /// Steps since then.
    since: usize,
    /// Steps left in the trial, 0 outside one.
    trial: usize,
    /// Trials that failed.
    failed: usize,
    /// Whether a trial may start: not at the point a failed one went back to.
    armed: bool,
    /// The iterate and λ where the trial began.
    stall: Option<(Point<T, N>, T)>,
}

impl<T: RealField + Copy, const N: usize> Watchdog<T, N> {
    pub(super) fn new(start: &Point<T, N>) -> Self {
        Self { anchor: start.f, since: 0, trial: 0, failed: 0, armed: true, stall: None }
    }

    pub(super) fn trying(&self) -> bool {
        self.trial > 0
    }

    /// Starts a trial at `at` unless it is where the last one went back to; whether it did.
    pub(super) fn start(&mut self, at: &Point<T, N>, lambda: T) -> bool {
        if self.armed {
            self.trial = TRIAL_STEPS << self.failed.min(8);
            self.anchor = at.f;
            self.since = 0;
            self.stall = Some((*at, lambda));
        }
        self.armed
    }

    /// The iterate to go on from after the step to `next`: `next`, or the start of a
    /// failed trial (then with `lambda` restored).
    pub(super) fn watch(&mut self, next: Point<T, N>, lambda: &mut T) -> Point<T, N> {
        let half: T = nalgebra::convert(0.5);
        if next.f <= self.anchor * half {
            *self = Self { failed: self.failed, ..Self::new(&next) };
            return next;
        }
        self.since += 1;
        match (self.trial, self.stall.take()) {
            (1, Some((p, l))) => {
                *self = Self { failed: self.failed + 1, armed: false, ..Self::new(&p) };
                *lambda = l;
                Point { iteration: next.iteration, ..p }
            }
            (0, _) => {
                self.armed = true;
                if self.since >= STALL_STEPS {
                    self.start(&next, *lambda);
                }
                next
            }
            (_, stall) => {
                self.trial -= 1;
                self.stall = stall;
                next
            }
        }
    }
}
