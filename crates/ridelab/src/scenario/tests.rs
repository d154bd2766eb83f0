//! The schema's round trip, its documentation and its errors.

use super::docs::KEY_DOCS;
use super::*;

#[test]
fn printed_default_round_trips() {
    let text = Scenario::default().to_commented_toml();
    let parsed = Scenario::from_toml_str(&text, "default").unwrap();
    assert_eq!(parsed, Scenario::default());
    assert_eq!(parsed.to_commented_toml(), text);
}

#[test]
fn every_printed_key_has_a_doc_and_every_doc_a_key() {
    let text = Scenario::default().to_commented_toml();
    let mut section = String::new();
    let mut seen = Vec::new();
    for line in text.lines().filter(|l| !l.starts_with('#')) {
        if let Some(name) = line.strip_prefix('[').and_then(|l| l.strip_suffix(']')) {
            section = name.into();
        } else if let Some((key, _)) = line.split_once(" = ") {
            let full = format!("{section}.{}", key.trim());
            assert!(key_doc(&full).is_some(), "{full} has no doc");
            seen.push(full);
        }
    }
    for (k, _) in KEY_DOCS {
        let optional = |k: &str| {
            let leaf = k.rsplit('.').next().unwrap();
            super::docs::OPTIONAL_KEYS.contains(&k)
                && text.contains(&format!("# {leaf} (not written, optional)"))
        };
        assert!(seen.iter().any(|s| s == k) || optional(k), "doc for {k} but no such key");
    }
    // The built-in models' own sections document themselves: each key of those written, and
    // those left out (an optional section with no defaults) are named above their family.
    for section in super::docs::model_sections() {
        if text.contains(&format!("\n[{}]\n", section.key)) {
            for (k, _) in section.keys {
                let full = format!("{}.{k}", section.key);
                assert!(seen.contains(&full), "doc for {full} but no such key");
            }
        } else {
            assert!(
                text.contains(&format!("# [{}], not written", section.key)),
                "{} undocumented",
                section.key
            );
        }
    }
}

#[test]
fn unknown_key_is_named() {
    let e = Scenario::from_toml_str("[seat]\nmass_kg = 3\n", "s.toml").unwrap_err().to_string();
    assert!(e.contains("s.toml") && e.contains("mass_kg"), "{e}");
}

#[test]
fn negative_mass_is_named_with_its_value() {
    let e = Scenario::from_toml_str("[seat]\ndriver_mass_kg = -5\n", "s.toml").unwrap_err().to_string();
    assert_eq!(e, "seat.driver_mass_kg must be > 0, got -5");
}

#[test]
fn wrong_type_and_bad_enum_are_errors() {
    assert!(Scenario::from_toml_str("[seat]\nm1_kg = \"heavy\"\n", "s").is_err());
    let e = Scenario::from_toml_str("[truck]\ncoupling = \"both\"\n", "s").unwrap_err().to_string();
    assert!(e.contains("coupling") || e.contains("both"), "{e}");
}

#[test]
fn unstable_step_is_rejected() {
    let e = Scenario::from_toml_str("[sim]\ndt_s = 0.1\n", "s").unwrap_err().to_string();
    assert!(e.contains("largest stable RK4 step"), "{e}");
}

#[test]
fn nan_is_rejected() {
    let e = Scenario::from_toml_str("[fluid]\nalpha_pa = nan\n", "s").unwrap_err().to_string();
    assert_eq!(e, "fluid.alpha_pa must be > 0, got NaN");
}
