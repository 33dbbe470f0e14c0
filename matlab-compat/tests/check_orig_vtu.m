% CHECK_ORIG_VTU  Checks after unchanged PART2VTU_2D.m (and PVDinput.m) ran.
%
% PART2VTU_2D (answer: run complete 1) writes ParaviewFiles/VTU/PARTnnn.vtu
% for every PART file and calls PVDinput, which writes VTUinp.pvd. This
% script checks that each .vtu holds the numbers of its PART file (as
% '%f' text), and that the .pvd lists all frames.
%
% Part of sphysics-rs matlab-compat tests. GPL-3.0-or-later.

dt_ = sph_read_dt ('.');
assert (Nframes == numel (dt_.time) - 1 && Nframes >= 1);
for k_ = 1:Nframes
  if (k_ < 10)
    vtu_ = sprintf ('ParaviewFiles/VTU/PART00%d.vtu', k_);
  elseif (k_ < 100)
    vtu_ = sprintf ('ParaviewFiles/VTU/PART0%d.vtu', k_);
  else
    vtu_ = sprintf ('ParaviewFiles/VTU/PART%d.vtu', k_);
  end
  text_ = fileread (vtu_);
  P_ = load (sprintf ('PART_%04d', k_));
  assert (~isempty (strfind (text_, sprintf ('NumberOfPoints="%d"', np))), '%s: wrong NumberOfPoints', vtu_);
  rows_ = strsplit (text_, sprintf ('\r\n'));
  want_ = {sprintf('%f\t', P_(:, 6)), sprintf('%f\t', P_(:, 5)), ...
           sprintf('%f\t %f\t %f\t', [P_(:, 3) zeros(np, 1) P_(:, 4)]'), ...
           sprintf('%f\t %f\t %f\t', [P_(:, 1) zeros(np, 1) P_(:, 2)]')};
  what_ = {'pressure', 'density', 'velocity', 'position'};
  for j_ = 1:numel (want_)
    assert (any (strcmp (rows_, want_{j_})), '%s: the %s row differs from PART_%04d', vtu_, what_{j_}, k_);
  end
end
pvd_ = fileread ('ParaviewFiles/VTU/VTUinp.pvd');
assert (numel (strfind (pvd_, '<DataSet ')) == Nframes, 'VTUinp.pvd: expected %d data sets', Nframes);
printf ('PART2VTU_2D: %d .vtu files equal to their PART files, VTUinp.pvd lists %d\n', Nframes, Nframes);
disp ('PASS check_orig_vtu');
