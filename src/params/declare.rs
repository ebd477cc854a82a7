//! How the declaration at the top of `params.rs` becomes code. [`declare_params!`] reads the
//! sections, each parameter with its type, default, unit, checks and optional slider, and
//! writes from them:
//! - `Params` and each section's struct, with the doc comments (rustdoc and the generated
//!   TypeScript both read them) and `Default`;
//! - each section's per-field checks, in declaration order (`Params::check_fields`);
//! - the lookup by section and field (`Params::slot`), behind `get`, `set` and the file reader,
//!   and `Params::values`, the numbers in file order;
//! - the reader's names (`SECTIONS`, `TOP`);
//! - [`DECLARED`](super::DECLARED), every parameter as declared, from which `PATHS` (at compile
//!   time) and the lab's sliders (written into the generated TypeScript) are derived.
//!
//! What the page runs is plain code, a match and a list of calls as it was when written by
//! hand: no table is walked at run time, so the WebAssembly does not grow.

use crate::error::{Error, Problem, Result};

/// Where a parameter is stored, as the lookup by section and field finds it.
pub(super) enum Slot<'a> {
    /// A number.
    Number(&'a mut f64),
    /// A switch.
    Flag(&'a mut bool),
}

impl<'a> From<&'a mut f64> for Slot<'a> {
    fn from(v: &'a mut f64) -> Self {
        Slot::Number(v)
    }
}

impl<'a> From<&'a mut bool> for Slot<'a> {
    fn from(v: &'a mut bool) -> Self {
        Slot::Flag(v)
    }
}

/// A parameter's type.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// An `f64`, with a unit and checks; reachable by its dotted path.
    Number,
    /// A `bool`: in the file, not among the dotted paths.
    Flag,
}

/// A live slider of the lab, as declared.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Slider {
    /// Its place in the lab's list, from 1.
    pub position: u32,
    /// Short label.
    pub label: &'static str,
    /// Slider minimum.
    pub min: f64,
    /// Slider maximum.
    pub max: f64,
    /// Slider step.
    pub step: f64,
}

/// One parameter as declared.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Declared {
    /// The section (the top-level key of the file).
    pub section: &'static str,
    /// The field within the section.
    pub field: &'static str,
    /// `section.field`.
    pub path: &'static str,
    /// Number or switch.
    pub kind: Kind,
    /// Unit, empty when dimensionless or a switch.
    pub unit: &'static str,
    /// The doc comment, its lines joined.
    pub doc: &'static str,
    /// The lab's slider, if it shows one.
    pub slider: Option<Slider>,
}

/// How many of `all` are numbers (the length of `PATHS`).
pub(super) const fn number_count(all: &[Declared]) -> usize {
    let mut n = 0;
    let mut rest = all;
    while let [first, tail @ ..] = rest {
        if matches!(first.kind, Kind::Number) {
            n += 1;
        }
        rest = tail;
    }
    n
}

/// The dotted paths of the numbers of `all`, in order; `N` is [`number_count`] of `all`.
// Evaluated at compile time only (`PATHS` is a const): an index out of range is a build error,
// never a panic.
#[allow(clippy::indexing_slicing)]
pub(super) const fn number_paths<const N: usize>(all: &[Declared]) -> [&'static str; N] {
    let mut out = [""; N];
    let (mut i, mut rest) = (0, all);
    while let [first, tail @ ..] = rest {
        if matches!(first.kind, Kind::Number) {
            out[i] = first.path;
            i += 1;
        }
        rest = tail;
    }
    out
}

/// Checks that `v` lies above the parameter `other`, whose value is `bound`.
pub(super) fn above(field: &str, v: f64, other: &str, bound: f64) -> Result<f64> {
    if v <= bound {
        return Err(Error::checked(
            field,
            Problem::NotAbove,
            format!("must be above {other} = {bound} (got {v})"),
        ));
    }
    Ok(v)
}

/// Writes the parameters' types and tables from their one declaration (see `params.rs`).
macro_rules! declare_params {
    // One check of the number `$me.$field`; its error names `section.field`.
    (@check $me:expr, $section:ident, $field:ident, positive) => {
        $crate::error::positive(declare_params!(@path $section, $field), $me.$field)?;
    };
    (@check $me:expr, $section:ident, $field:ident, non_negative) => {
        $crate::error::non_negative(declare_params!(@path $section, $field), $me.$field)?;
    };
    (@check $me:expr, $section:ident, $field:ident, in_range($lo:expr, $hi:expr)) => {
        $crate::error::in_range(declare_params!(@path $section, $field), $me.$field, $lo, $hi)?;
    };
    // Above another field of the same section.
    (@check $me:expr, $section:ident, $field:ident, above($other:ident)) => {
        $crate::params::declare::above(
            declare_params!(@path $section, $field),
            $me.$field,
            declare_params!(@path $section, $other),
            $me.$other,
        )?;
    };
    (@path $section:ident, $field:ident) => {
        concat!(stringify!($section), ".", stringify!($field))
    };
    // A number has a unit (and checks); a switch has neither. Anything else does not build.
    (@kind f64, $unit:literal) => {
        $crate::params::declare::Kind::Number
    };
    (@kind bool) => {
        $crate::params::declare::Kind::Flag
    };
    (@number $value:expr, $unit:literal) => {
        $value
    };
    (@unit) => {
        ""
    };
    (@unit $unit:literal) => {
        $unit
    };
    (@slider) => {
        None
    };
    (@slider $position:literal, $label:literal, $min:expr, $max:expr, $step:expr) => {
        Some($crate::params::declare::Slider {
            position: $position,
            label: $label,
            min: $min,
            max: $max,
            step: $step,
        })
    };
    (
        $(#[doc = $params_doc:literal])*
        struct Params;
        $(
            $(#[doc = $section_doc:literal])*
            $section:ident:
            $(#[doc = $type_doc:literal])*
            struct $Type:ident {
                $(
                    $(#[doc = $doc:literal])*
                    $field:ident: $kind:ident = $default:expr
                    $(, $unit:literal [$($check:ident $(($($arg:tt)*))?),*]
                        $(slider(
                            $position:literal, $label:literal, $min:expr, $max:expr, $step:expr
                        ))?
                    )?;
                )*
            }
        )*
    ) => {
        $(#[doc = $params_doc])*
        #[derive(Debug, Clone, Default, PartialEq, ::serde::Serialize, ::ts_rs::TS)]
        pub struct Params {
            /// Optional format tag; when present it must be `dffp-params/1`.
            #[serde(skip_serializing_if = "Option::is_none")]
            #[ts(optional)]
            pub format: Option<String>,
            $(
                $(#[doc = $section_doc])*
                pub $section: $Type,
            )*
        }

        $(
            $(#[doc = $type_doc])*
            #[derive(Debug, Clone, PartialEq, ::serde::Serialize, ::serde::Deserialize, ::ts_rs::TS)]
            #[serde(default, deny_unknown_fields)]
            pub struct $Type {
                $(
                    $(#[doc = $doc])*
                    pub $field: $kind,
                )*
            }

            impl Default for $Type {
                fn default() -> Self {
                    $Type {
                        $($field: $default,)*
                    }
                }
            }

            impl $Type {
                /// The section's per-field checks, in declaration order; the first that fails
                /// is the error.
                fn check_fields(&self) -> $crate::error::Result<()> {
                    $($($(
                        declare_params!(@check self, $section, $field, $check $(($($arg)*))?);
                    )*)?)*
                    Ok(())
                }

                /// Where `field` is stored, or `None` when the section has no such field.
                fn slot(&mut self, field: &str) -> Option<$crate::params::declare::Slot<'_>> {
                    Some(match field {
                        $(stringify!($field) => (&mut self.$field).into(),)*
                        _ => return None,
                    })
                }
            }
        )*

        impl Params {
            /// Every section's per-field checks, in file order.
            fn check_fields(&self) -> $crate::error::Result<()> {
                $(self.$section.check_fields()?;)*
                Ok(())
            }

            /// Every number in [`PATHS`] order (the runs CSV's parameter columns).
            pub fn values(&self) -> Vec<f64> {
                vec![$($($(declare_params!(@number self.$section.$field, $unit),)?)*)*]
            }

            /// Where `section.field` is stored, or `None` when there is no such parameter.
            // Not inlined: one copy of the match for get, set and the reader.
            #[inline(never)]
            fn slot(
                &mut self,
                section: &str,
                field: &str,
            ) -> Option<$crate::params::declare::Slot<'_>> {
                match section {
                    $(stringify!($section) => self.$section.slot(field),)*
                    _ => None,
                }
            }
        }

        /// Every section and its fields, in file order: the names the reader accepts.
        pub const SECTIONS: &[(&str, &[&str])] = &[
            $((stringify!($section), &[$(stringify!($field)),*]),)*
        ];

        /// The top level's keys: the format tag, then the sections.
        const TOP: &[&str] = &["format", $(stringify!($section)),*];

        /// Every parameter as declared, in file order.
        pub const DECLARED: &[$crate::params::declare::Declared] = &[
            $($(
                $crate::params::declare::Declared {
                    section: stringify!($section),
                    field: stringify!($field),
                    path: declare_params!(@path $section, $field),
                    kind: declare_params!(@kind $kind $(, $unit)?),
                    unit: declare_params!(@unit $($unit)?),
                    doc: concat!($($doc),*).trim_ascii_start(),
                    slider: declare_params!(@slider $($($position, $label, $min, $max, $step)?)?),
                },
            )*)*
        ];
    };
}
pub(super) use declare_params;
