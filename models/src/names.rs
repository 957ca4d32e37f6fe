//! Option enums named once: [`named_enum!`] gives an enum its names (on command lines, in plans,
//! scenario files and FMU parameters) and help texts from one table, with `Display`, `FromStr`
//! and, with the `clap` feature of the crate that invokes it, `clap::ValueEnum` — so a name is
//! never spelled twice.

/// A name that is none of an enum's.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("unknown {what} `{given}`: give one of {known}")]
pub struct UnknownName {
    /// What was named (`control law`, `floor`, …).
    pub what: &'static str,
    /// The name given.
    pub given: String,
    /// The known names, comma-separated.
    pub known: String,
}

/// Names the variants of a fieldless enum once: `named_enum!(Kind, "what" { Variant => "name",
/// "help"; … })` implements `Kind::ALL`, `Kind::name`, `Kind::help`, `Display`, `FromStr`
/// (whose error, [`UnknownName`], lists the names) and, under the invoking crate's `clap`
/// feature, `clap::ValueEnum` with the same names and helps.
#[macro_export]
macro_rules! named_enum {
    ($ty:ident, $what:literal { $($variant:ident => $name:literal, $help:literal;)+ }) => {
        impl $ty {
            /// Every value, in the order of the table.
            pub const ALL: &'static [$ty] = &[$($ty::$variant),+];

            /// The value's name on command lines, in plans, scenario files and FMU parameters.
            pub fn name(self) -> &'static str {
                match self {
                    $($ty::$variant => $name),+
                }
            }

            /// What the value means, as `--help` shows it.
            pub fn help(self) -> &'static str {
                match self {
                    $($ty::$variant => $help),+
                }
            }
        }

        impl ::std::fmt::Display for $ty {
            fn fmt(&self, f: &mut ::std::fmt::Formatter<'_>) -> ::std::fmt::Result {
                f.write_str(self.name())
            }
        }

        impl ::std::str::FromStr for $ty {
            type Err = $crate::names::UnknownName;

            fn from_str(s: &str) -> ::std::result::Result<Self, Self::Err> {
                Self::ALL.iter().copied().find(|v| v.name() == s).ok_or_else(|| {
                    $crate::names::UnknownName {
                        what: $what,
                        given: s.to_string(),
                        known: Self::ALL.iter().map(|v| v.name()).collect::<Vec<_>>().join(", "),
                    }
                })
            }
        }

        #[cfg(feature = "clap")]
        impl clap::ValueEnum for $ty {
            fn value_variants<'a>() -> &'a [Self] {
                Self::ALL
            }

            fn to_possible_value(&self) -> Option<clap::builder::PossibleValue> {
                Some(clap::builder::PossibleValue::new(self.name()).help(self.help()))
            }
        }
    };
}

#[cfg(test)]
mod tests {
    use crate::signals::DisturbanceKind;

    /// Every name parses back to its value, and an unknown one names the known.
    #[test]
    fn names_round_trip() {
        for k in DisturbanceKind::ALL {
            assert_eq!(k.name().parse::<DisturbanceKind>(), Ok(*k));
            assert_eq!(k.to_string(), k.name());
        }
        let e = "colour".parse::<DisturbanceKind>().unwrap_err();
        assert!(e.to_string().contains("colored-delivered"), "{e}");
    }
}
