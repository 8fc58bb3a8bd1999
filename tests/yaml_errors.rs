//! Issue 9: parser jargon is translated into the user's words, naming the field and the
//! place (`data did not match any variant of untagged enum RawQuantity`, `budget breached:
//! Nodes`, `use from_str_multiple`, `set DuplicateKeyPolicy in Options`).

fn craft() -> String {
    std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/data/craft/aalc-150.yaml"
    ))
    .unwrap()
}

fn refusal(text: &str) -> String {
    match acv_loads::read_craft("c.yaml", text) {
        Ok(_) => panic!("accepted"),
        Err(e) => e.to_string(),
    }
}

const JARGON: &[&str] = &[
    "untagged enum",
    "RawQuantity",
    "budget breached",
    "from_str_multiple",
    "DuplicateKeyPolicy",
    "Options",
];

fn no_jargon(e: &str) {
    for j in JARGON {
        assert!(!e.contains(j), "jargon `{j}` in: {e}");
    }
    assert!(e.starts_with("c.yaml"), "names the file: {e}");
}

#[test]
fn a_list_where_a_number_belongs_names_the_field() {
    let t = craft();
    assert!(t.contains("length: 82.2"));
    for bad in [
        "length: [82.2, 1]",
        "length: { a: 1 }",
        "length:\n    - 82.2\n   ",
    ] {
        let e = refusal(&t.replacen("length: 82.2", bad, 1));
        no_jargon(&e);
        assert!(
            e.contains("`length`") && e.contains("a number belongs here"),
            "{bad}: {e}"
        );
    }
}

#[test]
fn an_alias_bomb_or_huge_document_is_called_too_large() {
    // Nested anchors inside a value the reader buffers whole (a quantity): 10^9 nodes.
    let mut parts = vec!["&a0 [1, 1, 1, 1, 1, 1, 1, 1, 1, 1]".to_string()];
    for i in 1..9 {
        parts.push(format!(
            "&a{i} [{}]",
            vec![format!("*a{}", i - 1); 10].join(", ")
        ));
    }
    let bomb = format!("length: [{}]", parts.join(", "));
    let e = refusal(&craft().replacen("length: 82.2", &bomb, 1));
    no_jargon(&e);
    assert!(e.contains("too large"), "{e}");
    // A huge list.
    let big = format!("length: [{}]", vec!["1"; 300_000].join(","));
    let e = refusal(&craft().replacen("length: 82.2", &big, 1));
    no_jargon(&e);
    assert!(
        e.contains("too large") || e.contains("a number belongs here"),
        "{e}"
    );
}

#[test]
fn two_yaml_documents_are_named_as_such() {
    let t = craft();
    let e = refusal(&format!("{t}\n---\n{t}"));
    no_jargon(&e);
    assert!(e.contains("more than one YAML document"), "{e}");
}

#[test]
fn a_duplicate_key_is_named() {
    let t = craft();
    let e = refusal(&t.replacen("length: 82.2", "length: 82.2\n  length: 80", 1));
    no_jargon(&e);
    assert!(e.contains("`length` is given twice"), "{e}");
}
