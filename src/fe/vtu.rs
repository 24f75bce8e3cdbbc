//! The FE model and its results as a VTK XML unstructured grid (model.vtu)
//! for ParaView: quadratic hexahedra (VTK cell type 25, whose node order
//! matches C3D20's: VTK File Formats, VTK 9, "VTK_QUADRATIC_HEXAHEDRON"),
//! with point data displacement, contact pressure, the stress tensor, its
//! largest principal value and von Mises' equivalent, and cell data member
//! and tooth; the unit is in every field's name. Only the nodes of elements
//! are written: the rigid bodies' reference nodes (and any other node no
//! element uses) are left out, so no stray point sits on an axis. Pure:
//! the mesh and the parsed results in, text out.

use super::frd::Frd;
use super::mesh::HexMesh;
use super::pair::PairModel;
use super::post::{principal, von_mises};
use std::fmt::Write;

/// Per element: the member (0 pinion, 1 gear; 0 for a one-body case) and
/// the tooth (the member's tooth number; a rim element carries the tooth
/// whose pitch of rim it is).
#[derive(Debug, Clone, Default)]
pub struct CellIds {
    /// Member id per element.
    pub member: Vec<u8>,
    /// Tooth id per element.
    pub tooth: Vec<i64>,
}

/// The names of the point fields written, with their units.
pub const POINT_FIELDS: [&str; 5] = [
    "displacement_mm",
    "contact_pressure_MPa",
    "stress_MPa",
    "max_principal_stress_MPa",
    "von_mises_stress_MPa",
];

/// The pair model's first position as model.vtu.
pub fn vtu(m: &PairModel, f: &Frd) -> String {
    let ids = CellIds {
        member: [0u8, 1]
            .iter()
            .flat_map(|&i| std::iter::repeat_n(i, m.members[i as usize].mesh.elements.len()))
            .collect(),
        tooth: m
            .members
            .iter()
            .flat_map(|mm| mm.element_tooth.iter().copied())
            .collect(),
    };
    grid(&m.deck.mesh, f, &ids)
}

/// Any C3D20 mesh with its results at the end of step 1 (the last
/// increment) as VTU text; `ids` per element (empty: all 0).
pub fn grid(mesh: &HexMesh, f: &Frd, ids: &CellIds) -> String {
    // The nodes elements use, renumbered in order.
    let mut index = vec![usize::MAX; mesh.nodes.len()];
    let mut kept = Vec::new();
    for e in &mesh.elements {
        for &n in e {
            if index[n] == usize::MAX {
                index[n] = 0;
            }
        }
    }
    for (n, slot) in index.iter_mut().enumerate() {
        if *slot == 0 {
            *slot = kept.len();
            kept.push(n);
        }
    }
    let mut s = String::new();
    s.push_str("<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n<UnstructuredGrid>\n");
    s.push_str("<FieldData>\n<DataArray type=\"String\" Name=\"units\" NumberOfTuples=\"1\" format=\"ascii\">\n");
    // VTK's String arrays in ascii are byte values, each string ending in 0.
    let units =
        "length mm, force N, stress and pressure MPa; stress_MPa components XX YY ZZ XY YZ XZ";
    for b in units.bytes() {
        let _ = write!(s, "{b} ");
    }
    s.push_str("0\n</DataArray>\n</FieldData>\n");
    let _ = writeln!(
        s,
        "<Piece NumberOfPoints=\"{}\" NumberOfCells=\"{}\">",
        kept.len(),
        mesh.elements.len()
    );
    s.push_str("<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n");
    for &n in &kept {
        let p = mesh.nodes[n];
        let _ = writeln!(s, "{:.6} {:.6} {:.6}", p[0], p[1], p[2]);
    }
    s.push_str("</DataArray></Points>\n<Cells><DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n");
    for e in &mesh.elements {
        let ids: Vec<String> = e.iter().map(|n| index[*n].to_string()).collect();
        let _ = writeln!(s, "{}", ids.join(" "));
    }
    s.push_str("</DataArray><DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n");
    for i in 0..mesh.elements.len() {
        let _ = writeln!(s, "{}", 20 * (i + 1));
    }
    s.push_str("</DataArray><DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n");
    for _ in &mesh.elements {
        s.push_str("25\n");
    }
    s.push_str("</DataArray></Cells>\n");
    let _ = writeln!(
        s,
        "<PointData Vectors=\"{}\" Scalars=\"{}\" Tensors=\"{}\">",
        POINT_FIELDS[0], POINT_FIELDS[3], POINT_FIELDS[2]
    );
    let disp = f.last("DISP", 1);
    let contact = f.last("CONTACT", 1);
    let kp = contact.and_then(|b| b.component("CPRESS"));
    let stress = f.last("STRESS", 1);
    let value = |b: Option<&super::frd::ResultBlock>, n: usize| -> Option<Vec<f64>> {
        b.and_then(|b| b.values.get(&n)).map(|v| v.to_vec())
    };
    let array = |s: &mut String, name: &str, comps: usize, row: &dyn Fn(usize) -> Vec<f64>| {
        let _ = writeln!(
            s,
            "<DataArray type=\"Float64\" Name=\"{name}\" NumberOfComponents=\"{comps}\" format=\"ascii\">"
        );
        for &n in &kept {
            let v = row(n);
            let text: Vec<String> = v.iter().map(|x| format!("{x:.9e}")).collect();
            let _ = writeln!(s, "{}", text.join(" "));
        }
        s.push_str("</DataArray>\n");
    };
    array(&mut s, POINT_FIELDS[0], 3, &|n| {
        value(disp, n).map_or(vec![0.0; 3], |v| v[..3].to_vec())
    });
    array(&mut s, POINT_FIELDS[1], 1, &|n| {
        let p = match (value(contact, n), kp) {
            (Some(v), Some(k)) => v[k].max(0.0),
            _ => 0.0,
        };
        vec![p]
    });
    // ccx's SXX SYY SZZ SXY SYZ SZX is VTK's symmetric-tensor order
    // XX YY ZZ XY YZ XZ.
    let tensor = |n: usize| value(stress, n).map_or(vec![0.0; 6], |v| v[..6].to_vec());
    array(&mut s, POINT_FIELDS[2], 6, &tensor);
    array(&mut s, POINT_FIELDS[3], 1, &|n| {
        vec![principal(&tensor(n))[0]]
    });
    array(&mut s, POINT_FIELDS[4], 1, &|n| vec![von_mises(&tensor(n))]);
    s.push_str("</PointData>\n<CellData>\n");
    for (name, v) in [
        (
            "member_id",
            (0..mesh.elements.len())
                .map(|e| ids.member.get(e).map_or(0, |m| *m as i64))
                .collect::<Vec<i64>>(),
        ),
        (
            "tooth_id",
            (0..mesh.elements.len())
                .map(|e| ids.tooth.get(e).copied().unwrap_or(0))
                .collect(),
        ),
    ] {
        let _ = writeln!(
            s,
            "<DataArray type=\"Int64\" Name=\"{name}\" format=\"ascii\">"
        );
        for x in v {
            let _ = writeln!(s, "{x}");
        }
        s.push_str("</DataArray>\n");
    }
    s.push_str("</CellData>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n");
    s
}
