//! rotorproof-airframe (in progress).
