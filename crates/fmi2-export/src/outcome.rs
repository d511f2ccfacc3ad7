//! How a call's body reports that it did not succeed.

/// Why a call did not succeed.
#[derive(Clone, Debug, PartialEq)]
pub enum Failure {
    /// The call was refused (bad argument, wrong state) and changed nothing.
    Refused(String),
    /// The model failed (invalid parameters, a diverged step): the instance is now in `Error`.
    Failed(String),
}

/// The result of a call's body: the value, or why there is none.
pub type Outcome<T = ()> = Result<T, Failure>;

/// Refuses the call: fmi2Error with `message` logged, the instance unchanged.
pub fn refuse<T>(message: impl Into<String>) -> Outcome<T> {
    Err(Failure::Refused(message.into()))
}

/// Fails the call: fmi2Error with `message` logged, the instance goes to `Error`.
pub fn fail<T>(message: impl Into<String>) -> Outcome<T> {
    Err(Failure::Failed(message.into()))
}
