//! The keys of a scenario whose values are not the paper's print.

use super::schema::Scenario;

impl Scenario {
    /// Scenario keys whose value differs from the default (the paper as printed), as
    /// `key = value (print: value)`.
    pub fn differs_from_print(&self) -> Vec<String> {
        let (a, b) = (toml::Value::try_from(self).ok(), toml::Value::try_from(Scenario::default()).ok());
        let mut out = Vec::new();
        if let (Some(a), Some(b)) = (a, b) {
            diff("", &a, &b, &mut out);
        }
        out
    }
}

fn diff(prefix: &str, a: &toml::Value, b: &toml::Value, out: &mut Vec<String>) {
    match (a, b) {
        (toml::Value::Table(x), toml::Value::Table(y)) => {
            for (k, v) in x {
                let key = if prefix.is_empty() { k.clone() } else { format!("{prefix}.{k}") };
                match y.get(k) {
                    Some(w) => diff(&key, v, w, out),
                    None => out.push(format!("{key} = {v}")),
                }
            }
        }
        _ if a != b => out.push(format!("{prefix} = {a} (print: {b})")),
        _ => {}
    }
}
