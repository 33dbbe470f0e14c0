//! The generator's files as text, through the `legacy_format` writers.

use legacy_format::fortran::i_w;
pub use legacy_format::sidefiles::{
    BodyRecord, FloatingBodiesFile, GateFile, GateRecord, Matlabin, NormalsRecord, ObstacleFile,
    ObstacleRecord, PaddleFreq, RestartRecord, TsunamiFile, WavemakerFile, WavemakerRecord,
};

pub type ObstacleRec = ObstacleRecord;
pub type GateRec = GateRecord;
pub type WavemakerRec = WavemakerRecord;
pub type FreqRec = PaddleFreq;
pub type BodyRec = BodyRecord<f32>;
pub type NormalRec = NormalsRecord;

pub fn matlabin_text(np: i32, vlx: f32, vly: f32, vlz: f32, out: f32, nb: i32, nbf: i32) -> String {
    Matlabin {
        np,
        vlx,
        vly,
        vlz,
        out,
        nb,
        nbf,
    }
    .to_text()
}

pub fn obstacle_text(first: i32, recs: &[ObstacleRec]) -> String {
    ObstacleFile {
        first_answer: first,
        obstacles: recs.to_vec(),
    }
    .to_text()
}

pub fn gate_text(first: i32, recs: &[GateRec]) -> String {
    GateFile {
        first_answer: first,
        gates: recs.to_vec(),
    }
    .to_text()
}

pub fn wavemaker_text(first: i32, recs: &[WavemakerRec]) -> String {
    WavemakerFile {
        first_answer: first,
        paddles: recs.to_vec(),
    }
    .to_text()
}

pub fn floating_text(first: i32, nbfm: i32, recs: &[BodyRec]) -> String {
    FloatingBodiesFile {
        first_answer: first,
        nbfm,
        bodies: recs.to_vec(),
    }
    .to_text()
}

pub fn tsunami_text(iopt_wedge: i32, bslope: Option<f32>) -> String {
    TsunamiFile { iopt_wedge, bslope }.to_text()
}

pub fn normals_text(recs: &[NormalRec]) -> String {
    legacy_format::sidefiles::normals_to_text(recs)
}

pub fn benchmark_positions_text(pos: &[(f64, f64)]) -> String {
    legacy_format::sidefiles::benchmark_positions_text(pos)
}

/// RESTART for a new run with checkpointing: 0, 0.0, 0, dt.
pub fn restart_text(dt: f32) -> String {
    RestartRecord {
        itime: 0,
        time: 0.0,
        ngrab: 0,
        dt,
    }
    .to_text()
}

/// precision_kind.2D: `(A24,I2,A1)`, e.g. `      parameter(kind_XZ= 4)`.
pub fn precision_kind_text(kind: i32) -> String {
    format!("      parameter(kind_XZ={})\n", i_w(kind as i64, 2))
}

#[cfg(test)]
mod tests {
    #[test]
    fn precision_kind_record() {
        assert_eq!(
            super::precision_kind_text(4),
            "      parameter(kind_XZ= 4)\n"
        );
        assert_eq!(
            super::precision_kind_text(8),
            "      parameter(kind_XZ= 8)\n"
        );
    }
}
