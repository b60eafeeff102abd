//! `Option<i64>::is_none_or_below`, for the loss tracker and the path tree
//! (`Option::is_none_or` is newer than the workspace's minimum Rust version, 1.80).

/// `None` or a value below a bound.
pub(crate) trait BelowBound {
    /// `None`, or `Some(value)` with `value < bound`.
    fn is_none_or_below(&self, bound: i64) -> bool;
}

impl BelowBound for Option<i64> {
    #[inline]
    fn is_none_or_below(&self, bound: i64) -> bool {
        match *self {
            None => true,
            Some(value) => value < bound,
        }
    }
}
