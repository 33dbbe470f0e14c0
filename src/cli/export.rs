//! `sphysics vtu DIR`, `sphysics plot DIR` and the `--vtu` of `run` / `case`.

use anyhow::{bail, Context};
use sphysics::export::plot::{self, Field};
use sphysics::export::run_folder::RunFolder;
use sphysics::export::vtu;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// The arguments of `sphysics vtu`.
#[derive(clap::Args)]
pub struct VtuArgs {
    /// The run's folder (INDAT, IPART, PART_nnnn, EPART, DT, sph.out) [default: the current folder]
    pub dir: Option<PathBuf>,
}

/// The field of `plot --field`.
#[derive(Clone, Copy, clap::ValueEnum)]
pub enum FieldArg {
    Pressure,
    Speed,
    Density,
    Vorticity,
}

impl From<FieldArg> for Field {
    fn from(f: FieldArg) -> Field {
        match f {
            FieldArg::Pressure => Field::Pressure,
            FieldArg::Speed => Field::Speed,
            FieldArg::Density => Field::Density,
            FieldArg::Vorticity => Field::Vorticity,
        }
    }
}

/// The arguments of `sphysics plot`.
#[derive(clap::Args)]
#[command(group(clap::ArgGroup::new("what").required(true).multiple(true).args(["frame", "all", "series"])))]
pub struct PlotArgs {
    /// The run's folder [default: the current folder]
    pub dir: Option<PathBuf>,
    /// Picture of output N: PART_N (0 is IPART)
    #[arg(
        long,
        value_name = "N",
        conflicts_with = "all",
        allow_hyphen_values = true
    )]
    pub frame: Option<u32>,
    /// Pictures of every particle file (IPART, each PART_nnnn, EPART)
    #[arg(long)]
    pub all: bool,
    /// The field that colours the fluid
    #[arg(long, value_enum, default_value = "pressure")]
    pub field: FieldArg,
    /// Pictures of the ENERGY and DT series (ENERGY.png, DT.png)
    #[arg(long)]
    pub series: bool,
    /// Picture size in pixels, WIDTHxHEIGHT
    #[arg(long, value_name = "WxH", default_value = "1280x720", value_parser = parse_size, allow_hyphen_values = true)]
    pub size: (u32, u32),
    /// Folder for the pictures [default: DIR/plots]
    #[arg(long, value_name = "FOLDER")]
    pub out: Option<PathBuf>,
}

fn parse_size(s: &str) -> Result<(u32, u32), String> {
    let bad = || format!("expected WIDTHxHEIGHT in pixels (e.g. 1280x720), found {s:?}");
    let (w, h) = s.split_once(['x', 'X']).ok_or_else(bad)?;
    let (w, h): (u32, u32) = (
        w.trim().parse().map_err(|_| bad())?,
        h.trim().parse().map_err(|_| bad())?,
    );
    if !(320..=8000).contains(&w) || !(240..=8000).contains(&h) {
        return Err(format!(
            "a picture from 320x240 to 8000x8000 pixels, found {s:?}"
        ));
    }
    Ok((w, h))
}

fn say(line: &str) {
    let _ = writeln!(std::io::stdout().lock(), "{line}");
}

/// `sphysics vtu [DIR]`.
pub fn vtu(args: &VtuArgs) -> anyhow::Result<()> {
    let dir = args.dir.as_deref().unwrap_or(Path::new("."));
    let e = vtu::export_run(dir)?;
    let names: Vec<&str> = e.frames.iter().map(|f| f.name.as_str()).collect();
    say(&format!(
        "sphysics vtu: {} files ({}) and the collection {}",
        names.len(),
        summary(&names),
        e.collection.display()
    ));
    Ok(())
}

/// `IPART, PART_0001..PART_0004, EPART`.
fn summary(names: &[&str]) -> String {
    let parts: Vec<&&str> = names.iter().filter(|n| n.starts_with("PART_")).collect();
    let mut v: Vec<String> = Vec::new();
    if names.contains(&"IPART") {
        v.push("IPART".into());
    }
    match parts.as_slice() {
        [] => {}
        [one] => v.push(one.to_string()),
        [first, .., last] => v.push(format!("{first}..{last}")),
    }
    if names.contains(&"EPART") {
        v.push("EPART".into());
    }
    v.join(", ")
}

/// `sphysics plot [DIR] ...`.
pub fn plot(args: &PlotArgs) -> anyhow::Result<()> {
    let dir = args.dir.as_deref().unwrap_or(Path::new("."));
    let run = RunFolder::open(dir)?;
    let out = args
        .out
        .clone()
        .unwrap_or_else(|| plot::default_folder(dir));
    let field = Field::from(args.field);
    let mut written = Vec::new();
    if args.frame.is_some() || args.all {
        let frames = run.frames()?;
        let chosen: Vec<_> = match args.frame {
            Some(n) => {
                let Some(f) = frames.iter().find(|f| f.number() == Some(n)) else {
                    let name = if n == 0 {
                        "IPART".to_string()
                    } else {
                        format!("PART_{n:04}")
                    };
                    bail!(
                        "{}: not found (the run has {})",
                        run.path(&name).display(),
                        if frames.is_empty() {
                            "no particle file".to_string()
                        } else {
                            summary(&frames.iter().map(|f| f.name.as_str()).collect::<Vec<_>>())
                        }
                    );
                };
                vec![f.clone()]
            }
            // --all --field vorticity: the files the run wrote no vorticity for are left out
            None if field == Field::Vorticity => {
                let (with, without): (Vec<_>, Vec<_>) = frames
                    .into_iter()
                    .partition(|f| run.vorticity_file(&f.name).is_some());
                if !without.is_empty() {
                    let names: Vec<&str> = without.iter().map(|f| f.name.as_str()).collect();
                    eprintln!(
                        "sphysics: warning: no vorticity for {}: left out",
                        summary(&names)
                    );
                }
                if with.is_empty() {
                    bail!(
                        "{}: no vorticity file (the run writes VORT_nnnn with i_vort = 1 in INDAT)",
                        dir.display()
                    );
                }
                with
            }
            None if frames.is_empty() => bail!(
                "{}: no particle file (IPART, PART_nnnn, EPART) to plot",
                dir.display()
            ),
            None => frames,
        };
        for f in &chosen {
            let p = out.join(plot::frame_file_name(f, field));
            plot::frame_png(&run, f, field, args.size, &p)?;
            written.push(p);
        }
    }
    if args.series {
        let e = out.join("ENERGY.png");
        plot::energy_png(dir, args.size, &e)?;
        written.push(e);
        let d = out.join("DT.png");
        plot::dt_png(dir, args.size, &d)?;
        written.push(d);
    }
    for p in &written {
        say(&format!("sphysics plot: {}", p.display()));
    }
    Ok(())
}

/// The run's option that writes the ParaView files as the run goes: IPART now (a new run),
/// then each PART_nnnn and EPART as the solver announces it.
pub fn vtu_hook(dir: &Path, resume: bool) -> anyhow::Result<sphysics::solver::OutputHook> {
    let rec =
        vtu::Recorder::new(dir, resume).with_context(|| format!("{}: --vtu", dir.display()))?;
    if !resume && dir.join("IPART").is_file() {
        rec.add("IPART", 0.0)?;
    }
    Ok(sphysics::solver::OutputHook(Arc::new(move |name, time| {
        rec.add(name, time)
    })))
}
