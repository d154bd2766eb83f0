//! A toy family, declared as a real one is: a list, the name enum, the built enum and the
//! family's section from it.

use super::{HasSection, ModelSection};
use crate::error::{require_positive, Error, Result};

/// What the toy family is built from: its section.
pub struct ToyInputs<'a> {
    pub config: &'a ToyConfig,
}

impl<S> HasSection<S> for ToyInputs<'_>
where
    ToyConfig: HasSection<S>,
{
    fn section(&self) -> &S {
        self.config.section()
    }
}

/// A model of the toy family, in a file of its own in a real family.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Doubler(f64);

/// The doubler's own section, `toy.double`.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DoubleConfig {
    pub gain: f64,
}

impl Default for DoubleConfig {
    fn default() -> Self {
        Self { gain: 1.5 }
    }
}

impl ModelSection for DoubleConfig {
    type Context = f64;
    const DOC: &'static str = "the doubler";
    const KEYS: &'static [(&'static str, &'static str)] = &[("gain", "1; the gain")];
    fn validate(&self, key: &str, at_most: &f64) -> Result<()> {
        require_positive(&format!("{key}.gain"), self.gain)?;
        if self.gain > *at_most {
            return Err(Error::invalid(format!("{key}.gain"), format!("<= {at_most}"), self.gain));
        }
        Ok(())
    }
}

impl Doubler {
    fn build(inputs: &impl HasSection<DoubleConfig>) -> Result<Self> {
        Ok(Self(2.0 * inputs.section().gain))
    }
    fn build_given(inputs: &impl HasSection<Option<DoubleConfig>>) -> Result<Self> {
        let given = inputs.section().as_ref();
        let cfg = given.ok_or_else(|| Error::invalid("toy.given", "given", "no section"))?;
        Ok(Self(2.0 * cfg.gain))
    }
    fn build_plain(inputs: &ToyInputs) -> Result<Self> {
        Ok(Self(inputs.config.scale))
    }
}

// A family is its list: adding a model is one line here.
macro_rules! toy_models {
    ($callback:ident ! $args:tt) => {
        crate::$callback! { $args
            /// Twice the gain.
            Double = "double" => Doubler, Doubler::build [double: DoubleConfig];
            /// Twice the gain of a section with no defaults.
            Given = "given" => Doubler, Doubler::build_given [given: Option<DoubleConfig>];
            /// No section of its own: the family's key.
            Plain = "plain" => Doubler, Doubler::build_plain;
        }
    };
}

toy_models!(__names!(
    /// The toys by name.
    kind ToyKind ("toy"), default Double;
));
toy_models!(__built!(
    /// A built toy.
    any AnyToy of ToyKind: Debug, Clone, Copy, PartialEq;
    /// Builds a toy.
    build from ToyInputs<'_>;
));
toy_models!(__sectioned!(__section (
    /// The toys' section.
    pub struct ToyConfig ("toy", context f64): Debug, Clone, Copy, PartialEq {
        /// The toy of a run.
        pub model: ToyKind = ToyKind::Double,
        /// The plain toy's value.
        pub scale: f64 = 7.0,
    }
)));

#[test]
fn one_line_gives_the_name_the_parse_the_build_and_the_kind() {
    assert_eq!(ToyKind::NAMES, ["double", "given", "plain"]);
    assert_eq!(ToyKind::ALL, [ToyKind::Double, ToyKind::Given, ToyKind::Plain]);
    assert_eq!((ToyKind::default(), ToyKind::COUNT), (ToyKind::Double, 3));
    assert_eq!("given".parse::<ToyKind>().unwrap(), ToyKind::Given);
    assert_eq!(ToyKind::Plain.to_string(), "plain");
    let e = "x".parse::<ToyKind>().unwrap_err().to_string();
    assert_eq!(e, "toy must be one of double, given, plain, got \"x\"");
    let config = ToyConfig::default();
    let inputs = ToyInputs { config: &config };
    let built = AnyToy::build(ToyKind::Double, &inputs).unwrap();
    assert_eq!((built, built.kind()), (AnyToy::Double(Doubler(3.0)), ToyKind::Double));
    assert_eq!(AnyToy::build(ToyKind::Plain, &inputs).unwrap(), AnyToy::Plain(Doubler(7.0)));
    assert!(AnyToy::build(ToyKind::Given, &inputs).unwrap_err().to_string().contains("toy.given"));
    // The name is the scenario's spelling, both ways.
    assert_eq!(toml::Value::try_from(ToyKind::Given).unwrap().as_str(), Some("given"));
}

#[test]
fn one_line_gives_the_family_section_its_model_sections_and_their_checks() {
    // Defaults: the family's own and each model section's; the absent optional one not written.
    let config = ToyConfig::default();
    assert_eq!((config.scale, config.double, config.given), (7.0, DoubleConfig { gain: 1.5 }, None));
    let written = toml::to_string(&config).unwrap();
    assert_eq!(written, "model = \"double\"\nscale = 7.0\n\n[double]\ngain = 1.5\n");
    // Read back; a model section given; unknown keys refused, in the family and in a section.
    let read: ToyConfig = toml::from_str("[given]\ngain = 2.0\n").unwrap();
    assert_eq!(read.given, Some(DoubleConfig { gain: 2.0 }));
    assert_eq!(toml::from_str::<ToyConfig>(&written).unwrap(), config);
    for bad in ["colour = 1\n", "[double]\ngain = 1.0\nphase = 2.0\n"] {
        let e = toml::from_str::<ToyConfig>(bad).unwrap_err().to_string();
        assert!(e.contains("unknown field"), "{e}");
    }
    // Checked section by section, with the family's context, the key named.
    assert!(read.validate_sections(&5.0).is_ok());
    let e = read.validate_sections(&1.2).unwrap_err().to_string();
    assert_eq!(e, "toy.double.gain must be <= 1.2, got 1.5");
    let e = ToyConfig { given: Some(DoubleConfig { gain: -1.0 }), ..config }.validate_sections(&5.0);
    assert_eq!(e.unwrap_err().to_string(), "toy.given.gain must be > 0, got -1");
    // Documented: each model section's key, line and keys, in the list's order.
    let keys: Vec<&str> = ToyConfig::MODEL_SECTIONS.iter().map(|s| s.key).collect();
    assert_eq!(keys, ["toy.double", "toy.given"]);
    assert_eq!(ToyConfig::MODEL_SECTIONS[1].keys, [("gain", "1; the gain")]);
}
