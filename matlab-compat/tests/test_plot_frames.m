% TEST_PLOT_FRAMES  sph_plot_frame writes a PNG of every frame, headless.
%
% Run in a case folder with matlab-compat and matlab-compat/tests on the
% path. Plots IPART and every PART_nnnn with sph_plot_frame and checks each
% PNG: written, non-empty, readable, with red boundary and blue fluid pixels.
%
% Part of sphysics-rs matlab-compat tests. GPL-3.0-or-later.

parts = {dir('PART_*').name};
parts = sort (parts(~cellfun (@isempty, regexp (parts, '^PART_\d{4}$'))));
frames = [0, cellfun(@(s) str2double (s(6:end)), parts)];
assert (numel (frames) >= 2, 'no PART_nnnn file in %s', pwd ());
for k = frames
  png = sph_plot_frame ('.', k);
  d = dir (png);
  assert (numel (d) == 1 && d.bytes > 1000, 'frame %d: %s not written', k, png);
  c = imread (png);
  assert (size (c, 3) == 3 && size (c, 1) >= 100 && size (c, 2) >= 100, 'frame %d: bad image size', k);
  red = c(:, :, 1) > 200 & c(:, :, 2) < 80 & c(:, :, 3) < 80;
  blue = c(:, :, 3) > 200 & c(:, :, 1) < 80 & c(:, :, 2) < 80;
  assert (any (red(:)) && any (blue(:)), 'frame %d: no red boundary or blue fluid pixels', k);
  printf ('%s: %dx%d, %d bytes\n', png, size (c, 2), size (c, 1), d.bytes);
end
assert (isempty (get (0, 'Children')), 'sph_plot_frame left figures open');
png = sph_plot_frame ('.', 'EPART', 'epart_plot.png', 50);
assert (exist (png, 'file') == 2);
disp ('PASS test_plot_frames');
