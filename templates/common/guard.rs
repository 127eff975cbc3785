    /// Back to [`Controller::with_gains`] with the current gains.
    pub fn reset(&mut self) {
        *self = Self::with_gains(self.gains);
    }

    /// One sample: the command (`OUT` values) for state x and reference r. A
    /// non-finite x or r, or a step whose result would not be finite, changes
    /// nothing but the fault flag and returns the last command.
    pub fn step(&mut self, x: &[f64; N], r: &[f64; M]) -> [f64; OUT] {
        if all_finite(x) && all_finite(r) {
            let mut next = *self;
            let u = next.advance(x, r);
            if all_finite(&u) && next.is_finite() {
                next.u_last = u;
                next.fault = false;
                *self = next;
                return u;
            }
        }
        self.fault = true;
        self.faults = self.faults.saturating_add(1);
        self.u_last
    }

    pub fn signals(&self) -> &Signals {
        &self.signals
    }

    pub fn gains(&self) -> Gains {
        self.gains
    }

    /// The last command returned.
    pub fn last_command(&self) -> [f64; OUT] {
        self.u_last
    }

    /// The last step was rejected (non-finite input or result).
    pub fn fault(&self) -> bool {
        self.fault
    }

    /// Rejected steps since `new` or `reset` (saturating).
    pub fn fault_count(&self) -> u32 {
        self.faults
    }

