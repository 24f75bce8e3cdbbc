//! 3MF bytes: an OPC package (a zip) holding one 3D model part, written to
//! the 3MF Core Specification 1.3 (3MF Consortium): chapter 2 the package
//! (`[Content_Types].xml`, the `_rels/.rels` start part relationship of type
//! `.../3dmanufacturing/2013/01/3dmodel` pointing at `/3D/3dmodel.model`),
//! chapter 3 the model (`unit="millimeter"`), chapter 4 the objects (one
//! `object type="model"` with its `mesh` of `vertices` and `triangles` per
//! member, triangles counter-clockwise seen from outside, 4.1.4, each mesh
//! in its own frame), chapter 5 the materials (one `basematerials` group
//! with a named `base` and `displaycolor` per member, the object pointing at
//! its own by `pid`/`pindex`), and the `build` with one `item` per object
//! whose `transform` (3.3, a 3 x 4 matrix, here a translation) puts it on the
//! plate. The metadata (4.1.1 of 1.3's well-known names) carries the title,
//! the designer and the application.
//!
//! The archive is deterministic: fixed entry order, fixed time stamps (the
//! DOS epoch, 1980-01-01) and deflate at a fixed level, so the same meshes
//! give the same bytes.

use crate::mesh::Mesh;
use std::fmt::Write as _;
use std::io::Write as _;

/// The 3MF core namespace (3MF Core Specification 1.3, 3.1).
const CORE_NS: &str = "http://schemas.microsoft.com/3dmanufacturing/core/2015/02";

/// Vertex coordinates are written to this many decimals of a millimetre
/// (10 nm: far below any printer's resolution, and equal inputs stay equal,
/// so the mesh's shared vertices stay shared).
const DECIMALS: usize = 5;

const CONTENT_TYPES: &str = concat!(
    r#"<?xml version="1.0" encoding="UTF-8"?>"#,
    "\n",
    r#"<Types xmlns="http://schemas.openxmlformats.org/package/2006/content-types">"#,
    r#"<Default Extension="rels" ContentType="application/vnd.openxmlformats-package.relationships+xml"/>"#,
    r#"<Default Extension="model" ContentType="application/vnd.ms-package.3dmanufacturing-3dmodel+xml"/>"#,
    "</Types>\n"
);

const RELS: &str = concat!(
    r#"<?xml version="1.0" encoding="UTF-8"?>"#,
    "\n",
    r#"<Relationships xmlns="http://schemas.openxmlformats.org/package/2006/relationships">"#,
    r#"<Relationship Target="/3D/3dmodel.model" Id="rel0" Type="http://schemas.microsoft.com/3dmanufacturing/2013/01/3dmodel"/>"#,
    "</Relationships>\n"
);

/// A number as 3MF's ST_Number: fixed point, trailing zeros dropped, no `-0`.
fn number(out: &mut String, x: f64) {
    let start = out.len();
    let _ = write!(out, "{:.*}", DECIMALS, x);
    while out.ends_with('0') {
        out.pop();
    }
    if out.ends_with('.') {
        out.pop();
    }
    if &out[start..] == "-0" {
        out.truncate(start);
        out.push('0');
    }
}

/// XML text with the five predefined entities escaped (XML 1.0, 2.4).
fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
        .replace('\'', "&apos;")
}

/// One object of the model: a mesh in its own frame, its colour and where
/// the build puts it.
pub struct Object<'a> {
    /// The object's (and its material's) name.
    pub name: &'a str,
    /// The mesh, mm, in the object's own frame.
    pub mesh: &'a Mesh,
    /// Display colour, sRGB bytes.
    pub rgb: [u8; 3],
    /// The build item's translation onto the plate, mm.
    pub at: [f64; 3],
}

/// The model part: the objects, their materials and the build placing them.
pub fn model_xml(title: &str, objects: &[Object<'_>]) -> String {
    let size: usize = objects
        .iter()
        .map(|o| 60 * o.mesh.vertices.len() + 50 * o.mesh.triangles.len())
        .sum();
    let mut s = String::with_capacity(size + 1024);
    s.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    let _ = writeln!(
        s,
        "<model unit=\"millimeter\" xml:lang=\"en-US\" xmlns=\"{CORE_NS}\">"
    );
    let _ = writeln!(s, " <metadata name=\"Title\">{}</metadata>", escape(title));
    let _ = writeln!(s, " <metadata name=\"Designer\">bevelforge</metadata>");
    let _ = writeln!(
        s,
        " <metadata name=\"Application\">bevelforge {}</metadata>",
        env!("CARGO_PKG_VERSION")
    );
    s.push_str(" <resources>\n");
    // The material group takes id 1, the objects 2, 3, ...
    s.push_str("  <basematerials id=\"1\">\n");
    for o in objects {
        let [r, g, b] = o.rgb;
        let _ = writeln!(
            s,
            "   <base name=\"{}\" displaycolor=\"#{r:02X}{g:02X}{b:02X}FF\"/>",
            escape(o.name)
        );
    }
    s.push_str("  </basematerials>\n");
    for (k, o) in objects.iter().enumerate() {
        let mesh = o.mesh;
        let _ = writeln!(
            s,
            "  <object id=\"{}\" type=\"model\" name=\"{}\" pid=\"1\" pindex=\"{k}\">",
            k + 2,
            escape(o.name)
        );
        s.push_str("   <mesh>\n    <vertices>\n");
        for v in &mesh.vertices {
            s.push_str("     <vertex x=\"");
            number(&mut s, v.x);
            s.push_str("\" y=\"");
            number(&mut s, v.y);
            s.push_str("\" z=\"");
            number(&mut s, v.z);
            s.push_str("\"/>\n");
        }
        s.push_str("    </vertices>\n    <triangles>\n");
        for [a, b, c] in &mesh.triangles {
            let _ = writeln!(s, "     <triangle v1=\"{a}\" v2=\"{b}\" v3=\"{c}\"/>");
        }
        s.push_str("    </triangles>\n   </mesh>\n  </object>\n");
    }
    s.push_str(" </resources>\n <build>\n");
    for (k, o) in objects.iter().enumerate() {
        let _ = write!(
            s,
            "  <item objectid=\"{}\" transform=\"1 0 0 0 1 0 0 0 1",
            k + 2
        );
        for x in o.at {
            s.push(' ');
            number(&mut s, x);
        }
        s.push_str("\"/>\n");
    }
    s.push_str(" </build>\n</model>\n");
    s
}

/// The 3MF package (zip bytes) of `objects`, named by `title`.
pub fn package(title: &str, objects: &[Object<'_>]) -> Vec<u8> {
    let model = model_xml(title, objects);
    let mut zip = zip::ZipWriter::new(std::io::Cursor::new(Vec::new()));
    let options = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        // The fastest level: the mesh text still shrinks about fivefold.
        .compression_level(Some(1))
        .last_modified_time(zip::DateTime::default())
        .unix_permissions(0o644);
    let parts = [
        ("[Content_Types].xml", CONTENT_TYPES.as_bytes()),
        ("_rels/.rels", RELS.as_bytes()),
        ("3D/3dmodel.model", model.as_bytes()),
    ];
    for (name, bytes) in parts {
        zip.start_file(name, options)
            .and_then(|()| zip.write_all(bytes).map_err(Into::into))
            .expect("writing a zip to memory cannot fail");
    }
    zip.finish()
        .expect("writing a zip to memory cannot fail")
        .into_inner()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_are_st_numbers() {
        let text = |x| {
            let mut s = String::new();
            number(&mut s, x);
            s
        };
        assert_eq!(text(1.5), "1.5");
        assert_eq!(text(-0.000001), "0");
        assert_eq!(text(12.0), "12");
        assert_eq!(text(-12.3456789), "-12.34568");
    }
}
