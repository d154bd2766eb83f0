//! Text for the HTML report.

/// `s` as HTML text (the report's tables and captions).
pub fn escape(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;")
}
