//! The long help texts (`--help`); `-h` shows only the one-line summaries.

pub const TOP_ABOUT: &str = "SPHysics 2D v2.2 in Rust: same CaseN.txt decks in, same files out";

pub const TOP_LONG: &str = "\
SPHysics 2D v2.2 in Rust: the same CaseN.txt decks in, the same INDAT, IPART, PART_nnnn, DT and
ENERGY files out, byte for byte, so MATLAB/Octave post-processing keeps working.

The old workflow, command by command:

  SPHYSICSgen_2D < CaseN.txt > CaseN.out   ->  sphysics gen CaseN.txt > CaseN.out
                                               (or: sphysics gen < CaseN.txt > CaseN.out)
  SPHYSICS_2D   (in the case folder)       ->  sphysics run            (or: sphysics run DIR)
  CaseN_unix_gfortran.bat                  ->  sphysics case CaseN.txt
  PART2VTU_2D.m, PVDinput.m (ParaView)     ->  sphysics vtu DIR   (or run/case --vtu)
  SPHYSICS2D_Plot.m                        ->  sphysics plot DIR --frame N   (--series: ENERGY, DT)

Nothing is compiled per case: the kernel, viscosity, boundary, filter, integrator and position
precision of the deck are picked when the run starts. The compiler answer of the deck is read and
ignored.";

pub const TOP_AFTER: &str = "\
Exit status: 0 when the command finished; 1 when it failed, with one line
`sphysics: <reason>` on stderr, after any progress lines (deck errors read
`FILE:LINE: what was expected, found ...`); 2 for a bad command line.

Progress: `sphysics run` and `sphysics case` show the simulated time, steps per second and the
time left on stderr (a bar on a terminal, a line every 10 s otherwise). SPHYSICS_NO_PROGRESS=1
turns it off. Stdout keeps the program's own log.

`sphysics COMMAND --help` explains each command; `sphysics gen --help` lists the deck's answers.";

pub const GEN_ABOUT: &str =
    "Generate the initial particles from a deck (SPHYSICSgen_2D < CaseN.txt)";

pub const GEN_LONG: &str = "\
Generate the initial particles from a deck, as SPHYSICSgen_2D did. Reads the deck from the file
DECK, or from stdin when DECK is left out (`sphysics gen < CaseN.txt`). The generator's log goes to
stdout; redirect it to keep a CaseN.out.

Reads:  the deck; for a type-3 paddle, its motion file (looked up in the deck's folder, then in
        the current folder).
Writes, into --dir (default: the current folder; created if needed):
        INDAT, IPART, matlabin, obstacle, gate, wavemaker, Tsunami_Landslide.txt,
        Floating_Bodies.txt and precision_kind.2D (the Fortran wrote this one into its source
        tree; here it tells `sphysics run` the position precision);
        NORMALS.init with repulsive walls (boundary 1); RESTART with restart option 2;
        Benchmark_4_initialPositions.dat with a sliding wedge.
A deck with an error writes nothing: the message names the deck's file and line.";

pub const GEN_AFTER: &str = "\
THE DECK
One answer per line, in the order the original generator asks. A line holds all the values of its
answer, separated by commas or blanks; the rest of the line is a free comment. A line with too few
values is an error (the Fortran would read on into the comment). Indented answers below are only
given when the answer above them asks for them.

   1  restart             0 new run, 1 restart from RESTART, 2 new run writing RESTART,
                          3 restart with checkpointing
   2  kernel              1 Gaussian, 2 quadratic, 3 cubic spline, 5 Wendland quintic,
                          6 quintic spline (M6, reaches 3h)
   3  time integration    1 predictor-corrector, 2 Verlet, 3 symplectic, 4 Beeman
        Verlet:           ndt_VerletPerform (steps between corrective Euler steps)
   4  density filter      0 off, 1 Shepard, 2 MLS
        1 or 2:           ndt_FilterPerform (steps between filter passes)
   5  kernel correction   0 off, 1 kernel correction, 2 gradient kernel correction
   6  viscosity           1 artificial, 2 laminar, 3 laminar + SPS turbulence
   7  its value           alpha (viscosity 1) or kinematic viscosity nu in m2/s (2 and 3)
   8  vorticity           1 writes VORT_nnnn beside each PART_nnnn, 0 not
   9  equation of state   1 Tait, 2 ideal gas, 3 Morris (2 is refused: SPHysics' generator
                          leaves B = 0 and writes infinite densities into IPART)
  10  h_SWL               still-water depth (m), scales the speed of sound
  11  Tait, Morris:       coef: speed of sound as a multiple of sqrt(g*h_SWL)
      ideal gas:          TE0: initial thermal energy
  12  boundary            1 repulsive force (Monaghan-Kos), 2 dynamic particles (Dalrymple)
        1:                wall viscosity
        2:                ndt_DBCPerform (steps between wall density updates; 0 means 1;
                          must be 1 with Verlet)
  13  geometry            1 BOX, 2 BEACH, 3 external INI_POS_VEL (read from the deck's
                          folder; no lattice prompt; particles start at rho0, p = 0)
  14  lattice             1 simple cubic, 2 body-centred cubic
      ...                 the geometry's answers (below)
  15  tmax, out           simulated time and interval between PART files (s)
  16  trec_ini            time of the first PART file (s)
  17  dtrec_det, t_sta_det, t_end_det
                          DETPART interval, start and end (end < start: none)
  18  dt, ivar_dt         first time step (s); 1 adapts the step during the run
  19  CFL number
  20  coefficient         h = coefficient * sqrt(dx^2 + dz^2)
  21  Riemann solver      0 none, 1 conservative (Vila), 2 non-conservative (Parshikov)
        1 or 2:           iTVD, beta_lim on one line; needs viscosity 2 or 3, and switches
                          any density filter off
  22  compiler            1 gfortran, 2 ifort, 3 Windows ifort, other FTN95 (kept for old
                          decks; nothing is compiled)
  23  precision           1 single, 2 double precision particle positions

BOX (geometry 1), in order
  vlx, vlz (tank length, height) | dx, dz (spacing) | floor slope (degrees) |
  periodic x, y, z (0 or 1 each) |
  interior walls:  1 then Xwall | Zwall, repeated while the next answer is 1; 0 ends
  obstacles:       1 then a shape, repeated while the next answer is 1; 0 ends
  wavemakers:      1 then a paddle, repeated while the next answer is 1; 0 ends
  gates:           1 then Xwall | ZZmin, ZZmax | VXgate, VZgate | tgate, repeated; 0 ends
  floating bodies: 1 then a body, repeated while the next answer is 1; 0 ends
  water:           1 one by one: count, then per particle x, z | u, w
                   2 rectangles: hydrostatic wall-pressure correction 0/1, then
                     XXmin, XXmax | ZZmin, ZZmax | 1 for another rectangle, 0 ends
                   3 a drop: Xcen, Zcen | radius | u, w

BEACH (geometry 2), in order
  vlx, vlz | dx, dz | vlx1 (length of the flat bed) | beach slope (degrees) |
  periodic 0, 0, 0 (x and z must be 0) | wavemaker 0/1 (1 leaves out the left wall) |
  obstacles as in BOX | with wavemaker 1: a paddle, then 1 for another / 0 |
  gates as in BOX |
  sliding wedge 0/1: bigDelta | specific weight | length, height, width |
                     dxW, dzW (boundary 1 only) |
  floating bodies as in BOX |
  water over the flat bed 0/1: XXmin, XXmax | ZZmin, ZZmax |
  water over the slope    0/1: XXmin, XXmax | ZZmin, ZZmax |
  solitary wave 0/1: XXmin, XXmax | YYmin, YYmax | ZZmin | depth | amplitude | x0

Obstacle shape  1 rectangle: kind (1 solid, 2 hollow) | ndens | XXmin, XXmax | ZZmin, ZZmax |
                  slope (degrees)
                2 trapezoid: x, z of its start | top start | top end | end (four lines)
Paddle          type (1 piston, 2 piston-flap, 3 motion from a file) | X_PaddleCentre |
                  type 2: paddle SWL | flap length;  type 3: file name | paddle SWL |
                ZZmin, ZZmax | twavemaker | number of frequencies, then per frequency:
                  amplitude (type 1) or stroke (2, 3) | period | phase | start time
Floating body   shape 1 square: Xdim, Zdim;  2 Antifer: bottom, top, height |
                specific weight | x, z of the bottom-left corner | centre-of-gravity offset x, z |
                U, W | angle (degrees), omega | friction coefficient

Example: `sphysics gen CaseN.txt --dir run1 > CaseN.out` writes the case into run1/.";

pub const RUN_ABOUT: &str = "Run the solver on the generator's files in DIR (SPHYSICS_2D)";

pub const RUN_LONG: &str = "\
Run the solver on a generated case, as SPHYSICS_2D did in its case folder. DIR (default: the
current folder) must hold what `sphysics gen` wrote there.

Reads:  INDAT, IPART (a restart reads RESTART and the PART_nnnn it names instead, and
        Floating_Bodies.RESTART), gate, wavemaker, Tsunami_Landslide.txt, Floating_Bodies.txt,
        NORMALS.init (repulsive walls), precision_kind.2D, the paddle motion file of a type-3
        paddle and Benchmark_4_run30.txt for a sliding wedge.
Writes: PART_nnnn every `out` seconds, EPART at the end, DT, ENERGY, RESTART,
        Floating_Bodies.RESTART, sph.out (the log), DETPART_nnnn (detailed recording),
        VORT_nnnn (vorticity 1), MovingBodyHistory.out, and sphysics.ckpt, a full-precision
        checkpoint for --resume. With --vtu, also DIR/vtu/IPART.vtu, one .vtu per PART_nnnn and
        EPART as each is written, and DIR/vtu/PART.pvd (the same files as `sphysics vtu DIR`).
The solver's log goes to stdout and the progress line to stderr.";

pub const RUN_AFTER: &str = "\
A restart as in the Fortran (restart answer 1 or 3 in the deck, RESTART file present) continues
from the last 8-digit PART file, so it drifts slightly from an uninterrupted run. --resume instead
continues from sphysics.ckpt and gives the same files as a run that was never stopped; it refuses
a checkpoint whose run read another INDAT (only tmax and the output times may change).";

pub const CASE_ABOUT: &str =
    "Generate and run a deck in the deck's folder (CaseN_unix_gfortran.bat)";

pub const CASE_LONG: &str = "\
Generate and run a deck, as CaseN_unix_gfortran.bat did: `sphysics gen` then `sphysics run`, both in
the deck's folder, so the deck's data files (a paddle motion file, Benchmark_4_run30.txt) are
found next to it. The generator's log is written to the deck's name with .out (CaseN.txt ->
CaseN.out), as the batch file redirected it; the solver's log goes to stdout.

With --dir DIR, the case is generated and run in DIR instead (created if needed) and the deck's
folder is left untouched: the deck and the data files it names are copied into DIR.

A bad deck stops before anything is written; see `sphysics gen --help` for the deck's answers and
`sphysics run --help` for the files written.";
