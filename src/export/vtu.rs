//! ParaView files of a run: one VTK XML UnstructuredGrid (`.vtu`) per particle file (IPART,
//! PART_nnnn, EPART) and one `.pvd` collection giving each file's simulation time, all in the
//! run's `vtu/` folder (what `PART2VTU_2D.m` and `PVDinput.m` wrote as ASCII, here in binary).
//!
//! Each `.vtu` holds the np particles as points (x, 0, z) with one vertex cell each, and the
//! point fields `velocity` (u, 0, w), `pressure`, `density`, `mass`, `kind` (0 fluid, 1 fixed
//! boundary, 2 moving boundary, 3 floating body), `body` (runs with floating bodies) and
//! `vorticity` (runs that write VORT files). The arrays are raw binary, little-endian, in one
//! appended block, each preceded by its UInt32 byte count; `docs/vtu.md` gives the layout and
//! why raw rather than base64.

use super::run_folder::{Frame, RunFolder};
use anyhow::Context;
use legacy_format::atomic::write_atomic;
use legacy_format::part::{NonFinite, PartRecord};
use rayon::prelude::*;
use std::path::{Path, PathBuf};
use std::sync::Mutex;

/// The folder of the run that receives the `.vtu` files and the collection.
pub const FOLDER: &str = "vtu";
/// The collection's file name inside [`FOLDER`].
pub const COLLECTION: &str = "PART.pvd";

/// One array of the appended block.
struct Array {
    name: Option<&'static str>,
    vtk_type: &'static str,
    components: usize,
    bytes: Vec<u8>,
}

fn f32s(v: impl Iterator<Item = f32>) -> Vec<u8> {
    v.flat_map(f32::to_le_bytes).collect()
}

/// 3-vectors (x, 0, z) of the xz-plane.
fn vec3_f32(xz: impl Iterator<Item = (f32, f32)>) -> Vec<u8> {
    f32s(xz.flat_map(|(x, z)| [x, 0.0, z]))
}

/// The cells of `n` points, one vertex each (connectivity, offsets, types).
fn vertex_cells(n: usize) -> [Array; 3] {
    let ids = |start: i32| -> Vec<u8> {
        (0..n as i32)
            .flat_map(|i| (i + start).to_le_bytes())
            .collect()
    };
    [
        Array {
            name: Some("connectivity"),
            vtk_type: "Int32",
            components: 1,
            bytes: ids(0),
        },
        Array {
            name: Some("offsets"),
            vtk_type: "Int32",
            components: 1,
            bytes: ids(1),
        },
        Array {
            name: Some("types"),
            vtk_type: "UInt8",
            components: 1,
            // VTK_VERTEX
            bytes: vec![1u8; n],
        },
    ]
}

/// The bytes of one `.vtu` file for the particles `p` (and their vorticity, if any).
pub fn vtu_bytes(run: &RunFolder, p: &[PartRecord<f64>], vorticity: Option<&[f32]>) -> Vec<u8> {
    let n = p.len();
    let mut point_data = vec![
        Array {
            name: Some("velocity"),
            vtk_type: "Float32",
            components: 3,
            bytes: vec3_f32(p.iter().map(|r| (r.u, r.w))),
        },
        Array {
            name: Some("pressure"),
            vtk_type: "Float32",
            components: 1,
            bytes: f32s(p.iter().map(|r| r.p)),
        },
        Array {
            name: Some("density"),
            vtk_type: "Float32",
            components: 1,
            bytes: f32s(p.iter().map(|r| r.rho)),
        },
        Array {
            name: Some("mass"),
            vtk_type: "Float32",
            components: 1,
            bytes: f32s(p.iter().map(|r| r.m)),
        },
        Array {
            name: Some("kind"),
            vtk_type: "UInt8",
            components: 1,
            bytes: run.kinds[..n].to_vec(),
        },
    ];
    if !run.bodies.is_empty() {
        point_data.push(Array {
            name: Some("body"),
            vtk_type: "Int32",
            components: 1,
            bytes: run.bodies[..n]
                .iter()
                .flat_map(|b| b.to_le_bytes())
                .collect(),
        });
    }
    if let Some(v) = vorticity {
        point_data.push(Array {
            name: Some("vorticity"),
            vtk_type: "Float32",
            components: 1,
            bytes: f32s(v.iter().copied()),
        });
    }
    let points = Array {
        name: None,
        vtk_type: "Float64",
        components: 3,
        bytes: p
            .iter()
            .flat_map(|r| [r.x, 0.0, r.z])
            .flat_map(f64::to_le_bytes)
            .collect(),
    };
    let cells = vertex_cells(n);

    // The appended block holds the arrays in the reverse of their XML order. meshio (5.3)
    // turns a raw block into base64 by walking it in order, taking for each array the first
    // DataArray (in XML order) whose offset equals the raw position, and replacing that
    // offset with the base64 position; in XML order, an array already rewritten could carry
    // the raw offset of a later one (with n points, pressure's base64 offset 16n+8 is
    // density's raw offset) and the two fields were swapped. Stored in reverse, every
    // rewritten array comes after those still waiting, so the lookup finds the right one.
    // VTK's reader follows the offsets and sees the same data either way.
    let all: Vec<&Array> = point_data
        .iter()
        .chain(std::iter::once(&points))
        .chain(cells.iter())
        .collect();
    let mut offsets = vec![0usize; all.len()];
    let mut block: Vec<u8> = Vec::new();
    for (k, a) in all.iter().enumerate().rev() {
        offsets[k] = block.len();
        block.extend_from_slice(&(a.bytes.len() as u32).to_le_bytes());
        block.extend_from_slice(&a.bytes);
    }
    let mut next = 0usize;
    let mut array = |xml: &mut String, a: &Array| {
        let name = a.name.map(|s| format!(" Name=\"{s}\"")).unwrap_or_default();
        // as VTK's own writer: the component count only for vectors
        let comps = match a.components {
            1 => String::new(),
            c => format!(" NumberOfComponents=\"{c}\""),
        };
        xml.push_str(&format!(
            "        <DataArray type=\"{}\"{name}{comps} format=\"appended\" offset=\"{}\"/>\n",
            a.vtk_type, offsets[next]
        ));
        next += 1;
    };
    let mut xml = String::new();
    xml.push_str("<?xml version=\"1.0\"?>\n");
    xml.push_str(
        "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n",
    );
    xml.push_str("  <UnstructuredGrid>\n");
    xml.push_str(&format!(
        "    <Piece NumberOfPoints=\"{n}\" NumberOfCells=\"{n}\">\n"
    ));
    xml.push_str("      <PointData Scalars=\"pressure\" Vectors=\"velocity\">\n");
    for a in &point_data {
        array(&mut xml, a);
    }
    xml.push_str("      </PointData>\n      <Points>\n");
    array(&mut xml, &points);
    xml.push_str("      </Points>\n      <Cells>\n");
    for a in &cells {
        array(&mut xml, a);
    }
    xml.push_str("      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n");
    xml.push_str("  <AppendedData encoding=\"raw\">\n   _");
    let mut out = xml.into_bytes();
    out.extend_from_slice(&block);
    out.extend_from_slice(b"\n  </AppendedData>\n</VTKFile>\n");
    out
}

/// The `.pvd` collection of `(time, file)` entries, in time order (files of equal time keep
/// their order).
pub fn pvd_text(entries: &[(f32, String)]) -> String {
    let mut v: Vec<&(f32, String)> = entries.iter().collect();
    v.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut s = String::from("<?xml version=\"1.0\"?>\n");
    s.push_str("<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n");
    s.push_str("  <Collection>\n");
    for (t, f) in v {
        // `{}` of an f32 is the shortest decimal that reads back as the same f32
        s.push_str(&format!(
            "    <DataSet timestep=\"{t}\" group=\"\" part=\"0\" file=\"{f}\"/>\n"
        ));
    }
    s.push_str("  </Collection>\n</VTKFile>\n");
    s
}

/// The entries of a collection this module wrote (for a resumed run).
pub fn parse_pvd(text: &str) -> Vec<(f32, String)> {
    let attr = |l: &str, key: &str| -> Option<String> {
        let a = l.find(&format!("{key}=\""))? + key.len() + 2;
        let b = l[a..].find('"')? + a;
        Some(l[a..b].to_string())
    };
    text.lines()
        .filter(|l| l.trim_start().starts_with("<DataSet"))
        .filter_map(|l| Some((attr(l, "timestep")?.parse().ok()?, attr(l, "file")?)))
        .collect()
}

fn vtu_folder(dir: &Path) -> anyhow::Result<PathBuf> {
    let d = dir.join(FOLDER);
    std::fs::create_dir_all(&d).with_context(|| format!("{}: cannot create", d.display()))?;
    Ok(d)
}

/// Writes `vtu/NAME.vtu` for the particle file `name` of the run; returns its file name.
pub fn write_frame(run: &RunFolder, name: &str) -> anyhow::Result<String> {
    let p = run.particles(name)?;
    super::run_folder::warn_non_finite(
        &run.path(name),
        NonFinite::any_field(&p),
        "written as they are (NaN, Inf or -Inf in the .vtu)",
    );
    let v = run.vorticity(name)?;
    if let (Some(v), Some(vort)) = (&v, run.vorticity_file(name)) {
        let values = v.iter().enumerate().map(|(i, &x)| (i + 1, x as f64));
        let done = "written as they are (NaN, Inf or -Inf in the .vtu)";
        super::run_folder::warn_non_finite_values(&vort, "vorticity", values, done);
    }
    let file = format!("{name}.vtu");
    let path = vtu_folder(&run.dir)?.join(&file);
    write_atomic(&path, &vtu_bytes(run, &p, v.as_deref()))
        .with_context(|| format!("{}: cannot write", path.display()))?;
    Ok(file)
}

fn write_collection(dir: &Path, entries: &[(f32, String)]) -> anyhow::Result<PathBuf> {
    let path = vtu_folder(dir)?.join(COLLECTION);
    write_atomic(&path, pvd_text(entries).as_bytes())
        .with_context(|| format!("{}: cannot write", path.display()))?;
    Ok(path)
}

/// What [`export_run`] wrote.
#[derive(Debug, Clone)]
pub struct Exported {
    pub frames: Vec<Frame>,
    pub collection: PathBuf,
}

/// `sphysics vtu DIR`: a `.vtu` for every particle file of the run and the collection.
pub fn export_run(dir: &Path) -> anyhow::Result<Exported> {
    let run = RunFolder::open(dir)?;
    let frames = run.frames()?;
    if frames.is_empty() {
        anyhow::bail!(
            "{}: no particle file (IPART, PART_nnnn, EPART) to convert",
            dir.display()
        );
    }
    let files: Vec<String> = frames
        .par_iter()
        .map(|f| write_frame(&run, &f.name))
        .collect::<anyhow::Result<_>>()?;
    let entries: Vec<(f32, String)> = frames.iter().map(|f| f.time).zip(files).collect();
    let collection = write_collection(dir, &entries)?;
    Ok(Exported { frames, collection })
}

/// Writes the ParaView files while a run goes (`run --vtu`): each particle file as it is
/// announced, and the collection rewritten with it.
pub struct Recorder {
    run: RunFolder,
    entries: Mutex<Vec<(f32, String)>>,
}

impl Recorder {
    /// For the run in `dir`; `resume` keeps the entries of the collection already there.
    pub fn new(dir: &Path, resume: bool) -> anyhow::Result<Self> {
        let run = RunFolder::open(dir)?;
        let mut entries = Vec::new();
        let pvd = dir.join(FOLDER).join(COLLECTION);
        if resume && pvd.is_file() {
            let text = std::fs::read_to_string(&pvd)
                .with_context(|| format!("{}: cannot read", pvd.display()))?;
            entries = parse_pvd(&text);
        }
        Ok(Recorder {
            run,
            entries: Mutex::new(entries),
        })
    }

    /// Converts the particle file `name` (complete on disk) holding time `time`.
    pub fn add(&self, name: &str, time: f32) -> anyhow::Result<()> {
        let file = write_frame(&self.run, name)?;
        let mut e = self
            .entries
            .lock()
            .map_err(|_| anyhow::anyhow!("the vtu recorder was poisoned"))?;
        e.retain(|(_, f)| *f != file);
        e.push((time, file));
        write_collection(&self.run.dir, &e)?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn collection_round_trip() {
        let e = vec![
            (0.020_329_215f32, "PART_0001.vtu".to_string()),
            (0.0, "IPART.vtu".to_string()),
            (0.1, "EPART.vtu".to_string()),
        ];
        let t = pvd_text(&e);
        let back = parse_pvd(&t);
        assert_eq!(back[0], (0.0, "IPART.vtu".to_string()));
        assert_eq!(back[1], e[0]);
        assert_eq!(back[2], e[2]);
    }
}
