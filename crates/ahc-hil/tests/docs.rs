//! docs/interfaces.md lists every register-map entry at its address and type.

#[test]
fn the_documented_map_is_the_table() {
    let doc = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../docs/interfaces.md"
    ))
    .unwrap();
    for r in ahc_hil::render::rows() {
        let ty = serde_json::to_value(r.encoding).unwrap();
        let row = format!(
            "| {} | `{}` | {} | {} |",
            r.address,
            r.name,
            ty.as_str().unwrap(),
            r.unit
        );
        assert!(doc.contains(&row), "docs/interfaces.md lacks {row}");
    }
}
