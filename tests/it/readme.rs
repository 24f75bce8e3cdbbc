//! The README documents every parameter: its table is the one the code's key
//! list produces, so a key added to the reader cannot go undocumented.

#[test]
fn the_readme_lists_every_parameter_key() {
    let readme =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/README.md")).unwrap();
    let table = bevelforge::spec::markdown_table();
    assert!(
        readme.contains(&table),
        "README's parameter table is out of date: paste `bevelforge keys`"
    );
}

#[test]
fn the_readme_starts_with_the_two_commands() {
    let readme =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/README.md")).unwrap();
    let block = readme
        .split("```sh")
        .nth(1)
        .unwrap()
        .split("```")
        .next()
        .unwrap();
    let lines: Vec<&str> = block
        .lines()
        .map(str::trim)
        .filter(|l| !l.is_empty())
        .collect();
    assert!(
        lines[0].starts_with("cargo run --release -- generate templates/"),
        "{lines:?}"
    );
    assert!(lines[1].starts_with("tools/test.sh"), "{lines:?}");
    let template = lines[0].split_whitespace().nth(5).unwrap();
    assert!(
        std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join(template)
            .exists(),
        "{template}"
    );
}
