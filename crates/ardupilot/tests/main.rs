//! The integration tests of rotorproof-ardupilot, one binary: each module is one topic.

mod lua;
mod table;
