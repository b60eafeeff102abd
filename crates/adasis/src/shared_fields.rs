//! Groups of fields two messages share: SEGMENT and STUB ([`crate::link_fields`]), PROFILE
//! SHORT and PROFILE LONG ([`crate::profile_header`]).
//!
//! The typed messages stay flat (every spec field is a field of the message), so a shared
//! group is read and written once, on a struct of its own with the fields' names, and
//! copied between that struct and the messages by [`with_fields!`].

/// The struct literal `$target { $own, .. }` completed with the fields `$shared`, copied
/// from `$source`: a group struct from a message (no `$own`), or a message from its own
/// fields and a group struct. `$own` are written as in a struct literal (`name` or
/// `name: value`); the values are evaluated in order, before the copies.
macro_rules! with_fields {
    (
        $target:ident { $($own:ident $(: $value:expr)?),* $(,)? },
        $source:ident,
        [$($shared:ident),+ $(,)?]
    ) => {
        $target {
            $($own $(: $value)?,)*
            $($shared: $source.$shared,)+
        }
    };
}

pub(crate) use with_fields;
