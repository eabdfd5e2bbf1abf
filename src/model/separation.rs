//! When a contact ends: the separation criterion (Zhang & Whiten 1996).

use crate::error::{Error, Result};
use serde::Serialize;

/// When a contact ends.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Separation {
    /// When the overlap returns to zero (most DEM codes).
    Overlap = 0,
    /// When the normal force returns to zero (Zhang & Whiten 1996).
    Force = 1,
}

impl Separation {
    /// Every criterion, in C ABI order.
    pub const ALL: &'static [Separation] = &[Separation::Overlap, Separation::Force];
    /// Every criterion's name, in C ABI order.
    pub const NAMES: &'static [&'static str] = &["overlap", "force"];
    /// The names NUL-terminated, for the C ABI (`dc_separation_name`).
    pub const C_NAMES: &'static [&'static [u8]] = &[
        &super::nul_terminated::<{ Separation::NAMES[0].len() + 1 }>(Separation::NAMES[0]),
        &super::nul_terminated::<{ Separation::NAMES[1].len() + 1 }>(Separation::NAMES[1]),
    ];

    /// The name ("overlap", "force").
    pub fn name(self) -> &'static str {
        Self::NAMES[self as usize]
    }
    /// What the criterion means, for help texts.
    pub fn meaning(self) -> &'static str {
        match self {
            Separation::Overlap => "the contact ends when the overlap returns to zero (most DEM codes)",
            Separation::Force => "the contact ends when the normal force returns to zero (Zhang & Whiten 1996)",
        }
    }
    /// The other criterion.
    pub fn other(self) -> Separation {
        match self {
            Separation::Overlap => Separation::Force,
            Separation::Force => Separation::Overlap,
        }
    }
    /// Index in the C ABI (`dc_separation`).
    pub fn index(self) -> usize {
        self as usize
    }
    /// The criterion of C ABI index `i`.
    pub fn from_index(i: usize) -> Option<Separation> {
        Self::ALL.get(i).copied()
    }
    /// "overlap, force": the allowed names, for messages.
    pub fn allowed() -> String {
        Self::NAMES.join(", ")
    }
}

/// The separation criterion as a part of the composed law: the
/// [`Separation`] itself (chosen at run time, for the paths that are not
/// per contact), or [`ForceCriterion`] and [`OverlapCriterion`] (chosen
/// once per law, at compile time: the hot path's parts,
/// `crate::law::dispatch_hot_parts`). Both run the same code, so they give
/// the same result bit for bit.
pub trait Criterion: Copy + Send + Sync + 'static {
    /// The criterion.
    fn separation(&self) -> Separation;
}

impl Criterion for Separation {
    #[inline(always)]
    fn separation(&self) -> Separation {
        *self
    }
}

/// [`Separation::Force`] as a type.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct ForceCriterion;

/// [`Separation::Overlap`] as a type.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct OverlapCriterion;

impl Criterion for ForceCriterion {
    #[inline(always)]
    fn separation(&self) -> Separation {
        Separation::Force
    }
}

impl Criterion for OverlapCriterion {
    #[inline(always)]
    fn separation(&self) -> Separation {
        Separation::Overlap
    }
}

/// Runs `$body` with `$c` bound to the [`Criterion`] type of the
/// [`Separation`] `$separation` (one arm per criterion).
macro_rules! dispatch_criterion {
    ($separation:expr, $c:ident => $body:expr) => {
        match $separation {
            $crate::model::Separation::Force => {
                let $c = $crate::model::separation::ForceCriterion;
                $body
            }
            $crate::model::Separation::Overlap => {
                let $c = $crate::model::separation::OverlapCriterion;
                $body
            }
        }
    };
}
pub(crate) use dispatch_criterion;

impl std::fmt::Display for Separation {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

impl std::str::FromStr for Separation {
    type Err = Error;
    /// An unknown name is an error listing the allowed names.
    fn from_str(s: &str) -> Result<Separation> {
        Self::ALL
            .iter()
            .copied()
            .find(|m| m.name() == s)
            .ok_or_else(|| super::unknown_name("separation", s, &Self::allowed()))
    }
}
