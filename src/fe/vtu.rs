//! The FE model and its results as a VTK XML unstructured grid (model.vtu),
//! for ParaView. Pure: the model and the parsed results in, text out.

use super::frd;
use super::pair::PairModel;
use std::fmt::Write;

/// The first position's model as VTK XML unstructured grid (quadratic
/// hexahedra, VTK cell type 25, whose node order matches C3D20 for nodes
/// 1-16 and puts 17-20 as C3D20's 17-20: VTK File Formats, VTK 9), with
/// point data CPRESS (MPa) and U (mm).
pub fn vtu(m: &PairModel, f: &frd::Frd) -> String {
    let mesh = &m.deck.mesh;
    let mut s = String::new();
    let _ = writeln!(s, "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n<UnstructuredGrid>");
    let _ = writeln!(
        s,
        "<Piece NumberOfPoints=\"{}\" NumberOfCells=\"{}\">",
        mesh.nodes.len(),
        mesh.elements.len()
    );
    s.push_str("<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n");
    for p in &mesh.nodes {
        let _ = writeln!(s, "{:.6} {:.6} {:.6}", p[0], p[1], p[2]);
    }
    s.push_str("</DataArray></Points>\n<Cells><DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n");
    for e in &mesh.elements {
        let ids: Vec<String> = e.iter().map(|n| n.to_string()).collect();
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
    s.push_str("</DataArray></Cells>\n<PointData>\n<DataArray type=\"Float64\" Name=\"CPRESS\" format=\"ascii\">\n");
    let c = f.last("CONTACT", 1);
    let k = c.and_then(|b| b.component("CPRESS"));
    for i in 0..mesh.nodes.len() {
        let v = match (c, k) {
            (Some(b), Some(k)) => b.values.get(&i).map(|v| v[k]).unwrap_or(0.0),
            _ => 0.0,
        };
        let _ = writeln!(s, "{v:.6}");
    }
    s.push_str("</DataArray>\n<DataArray type=\"Float64\" Name=\"U\" NumberOfComponents=\"3\" format=\"ascii\">\n");
    let d = f.last("DISP", 1);
    for i in 0..mesh.nodes.len() {
        let v = d
            .and_then(|b| b.values.get(&i))
            .map(|v| [v[0], v[1], v[2]])
            .unwrap_or([0.0; 3]);
        let _ = writeln!(s, "{:.9e} {:.9e} {:.9e}", v[0], v[1], v[2]);
    }
    s.push_str("</DataArray>\n</PointData>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n");
    s
}
