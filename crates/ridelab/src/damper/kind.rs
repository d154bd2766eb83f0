//! The built-in dampers by name (`damper.model`, `--damper`), from the list in `models.rs`.

damper_models!(__names!(
    /// The dampers by name.
    kind DamperModel ("damper"), default Er;
));
