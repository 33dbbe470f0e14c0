% TEST_READERS  The loads the SPHysics routines make, checked against the text.
%
% Run in a case folder (matlabin, IPART, DT, PART_nnnn, EPART) with
% matlab-compat and matlab-compat/tests on the path. Checks that
%   load matlabin                          (SPHYSICS2D_Plot.m and others)
%   textread of DT (4 columns of %f, 'headerlines' 1)
%   PART = load('PART_nnnn') / load('IPART') / load('EPART')
% give exactly the numbers written in the files, and that sph_read_matlabin,
% sph_read_dt and sph_read_part agree with them.
%
% Part of sphysics-rs matlab-compat tests. GPL-3.0-or-later.

% matlabin: 7 numbers, one a line
load matlabin;
assert (isequal (size (matlabin), [7 1]), 'matlabin: expected 7x1, found %dx%d', size (matlabin));
text = sph_text_lines ('matlabin');
assert (numel (text) == 7, 'matlabin: expected 7 lines, found %d', numel (text));
assert (isequal (matlabin, str2double (text(:))), 'matlabin: load differs from the text');
m = sph_read_matlabin ('.');
[np, vlx, vly, vlz, out, nb, nbf] = sph_read_matlabin ('matlabin');
assert (isequal ([m.np m.vlx m.vly m.vlz m.out m.nb m.nbf], matlabin'));
assert (isequal ([np vlx vly vlz out nb nbf], matlabin'));
assert (np > 0 && nb > 0 && nbf <= nb && nb < np, 'matlabin: implausible np=%d nb=%d nbf=%d', np, nb, nbf);
printf ('matlabin: np=%d nb=%d nbf=%d box %gx%g out=%g\n', np, nb, nbf, vlx, vlz, out);

% DT: one header line, then 4 numbers a line
[t_dt, dt_1, dt_2, dt_n] = textread ('DT', '%f %f %f %f', 'headerlines', 1);
text = sph_text_lines ('DT');
nrec = numel (text) - 1;
assert (nrec >= 1, 'DT: expected at least one record after the header');
assert (numel (t_dt) == nrec, 'DT: textread gave %d records, the file has %d', numel (t_dt), nrec);
fromtext = zeros (nrec, 4);
for k = 1:nrec
  w = strsplit (strtrim (text{k+1}));
  assert (numel (w) == 4, 'DT:%d: expected 4 numbers, found %d', k + 1, numel (w));
  fromtext(k, :) = str2double (w);
end
assert (isequal ([t_dt dt_1 dt_2 dt_n], fromtext), 'DT: textread differs from the text');
[dt, header] = sph_read_dt ('.');
assert (strcmp (header, text{1}), 'DT: header "%s" expected, found "%s"', text{1}, header);
assert (isequal (dt.all, fromtext) && isequal (dt.time, t_dt) && isequal (dt.dt_new, dt_n));
assert (all (diff (t_dt) > 0), 'DT: times not increasing');
printf ('DT: header "%s", %d records, last time %.9g\n', header, nrec, t_dt(end));

% particle files: np lines of 7 E16.8 fields
parts = {dir('PART_*').name};
parts = sort (parts(~cellfun (@isempty, regexp (parts, '^PART_\d{4}$'))));
files = [{'IPART'}, parts, {'EPART'}];
files = files(cellfun (@(f) exist (f, 'file') == 2, files));
nparts = sum (strncmp (files, 'PART_', 5));
assert (nparts >= 1, 'no PART_nnnn file in %s', pwd ());
for k = 1:numel (files)
  fn = files{k};
  PART = load (fn);
  assert (isequal (size (PART), [np 7]), '%s: expected %dx7, found %dx%d', fn, np, size (PART));
  assert (isequal (PART, sph_test_fields (fn, 16, 7)), '%s: load differs from the text', fn);
  [P, c] = sph_read_part (fn, np);
  assert (isequal (P, PART), '%s: sph_read_part differs from load', fn);
  assert (isequal ([c.x c.z c.u c.w c.rho c.p c.mass], PART));
  assert (all (PART(:, 5) > 0) && all (PART(:, 7) > 0), '%s: density or mass not positive', fn);
  printf ('%s: %d x %d, equal to the text\n', fn, size (PART));
end
assert (isequal (sph_read_part (1), load ('PART_0001')));

% the routines take length(time)-1 as the number of PART files
if (isempty (dir ('DETPART_*')) && exist ('EPART', 'file'))
  assert (numel (t_dt) - 1 == nparts, 'DT has %d records, expected %d PART files + EPART', ...
          numel (t_dt), nparts);
end
disp ('PASS test_readers');
