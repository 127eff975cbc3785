//! rotorproof-poly (in progress).
