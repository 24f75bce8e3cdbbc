//! The README and the book document every parameter: the book's parameter
//! page holds the table the code's key list produces, so a key added to the
//! reader cannot go undocumented; the README starts with the two set-up
//! commands.

#[test]
fn the_book_lists_every_parameter_key() {
    let page = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/docs/src/reference/parameters.md"
    ))
    .unwrap();
    let table = bevelforge::spec::markdown_table();
    assert!(
        page.contains(&table),
        "docs/src/reference/parameters.md's table is out of date: paste `bevelforge keys`"
    );
}

#[test]
fn the_readme_is_a_five_minute_read() {
    let readme =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/README.md")).unwrap();
    let lines = readme.lines().count();
    assert!(
        lines < 200,
        "README.md has {lines} lines; the manual lives in docs/"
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
