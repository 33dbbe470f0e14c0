% TEST_SHIMS  moviein, getframe and colorbar('horiz') of matlab-compat, headless.
%
% Run with matlab-compat and matlab-compat/tests on the path, in a folder
% with matlabin and PART_0001 (a case folder); writes shim_*.png there.
% Makes the calls SPHYSICS2D_Plot.m / NoMovingObjects2D.m make -
% moviein, figure, plot, getframe(gcf) stored into a struct array in a
% loop, print -djpeg - and SPHYSICS2D_Plot_Magnitude.m's colorbar('horiz')
% followed by setting the bar's Xtick and Xticklabel.
%
% Part of sphysics-rs matlab-compat tests. GPL-3.0-or-later.

here = fileparts (which ('moviein'));
assert (~isempty (strfind (which ('getframe'), here)), 'getframe is not the matlab-compat one: %s', which ('getframe'));
assert (~isempty (strfind (which ('colorbar'), here)), 'colorbar is not the matlab-compat one: %s', which ('colorbar'));
assert (strcmp (get (0, 'DefaultFigureVisible'), 'off'), 'not headless: DefaultFigureVisible is on');

% moviein
M = moviein (3);
assert (isstruct (M) && isequal (size (M), [1 3]) && all (isfield (M, {'cdata', 'colormap'})));
assert (isempty (moviein (0)));
try
  moviein (-1);
  error ('moviein(-1) did not fail');
catch err
  assert (~isempty (strfind (err.message, 'non-negative')), err.message);
end

% a frame loop as in NoMovingObjects2D.m
m = sph_read_matlabin ('.');
P = load ('PART_0001');
XF = figure;
set (XF, 'Units', 'normalized');
set (gcf, 'Position', [0.1, 0.3, 0.8, 0.5]);
k = 0;
for ii = 1:2
  figure (XF)
  plot (P(1:m.nb, 1), P(1:m.nb, 2), 'r.', 'MarkerSize', 8);
  hold on;
  plot (P(m.nb+1:m.np, 1), P(m.nb+1:m.np, 2) + ii, 'b.', 'MarkerSize', 8);
  hold off;
  title (sprintf ('FRAME=%d', ii));
  k = k + 1;
  frames(:, k) = getframe (gcf);
end
assert (isequal (size (frames), [1 2]));
for k = 1:2
  c = frames(k).cdata;
  assert (isa (c, 'uint8') && ndims (c) == 3 && size (c, 3) == 3, 'frame %d: expected uint8 HxWx3', k);
  assert (size (c, 1) >= 100 && size (c, 2) >= 100, 'frame %d: only %dx%d pixels', k, size (c, 1), size (c, 2));
  assert (numel (unique (c(:))) > 2, 'frame %d: the image is blank', k);
  red = c(:, :, 1) > 200 & c(:, :, 2) < 80 & c(:, :, 3) < 80;
  blue = c(:, :, 3) > 200 & c(:, :, 1) < 80 & c(:, :, 2) < 80;
  assert (any (red(:)) && any (blue(:)), 'frame %d: no red boundary or blue fluid pixels', k);
end
assert (isequal (size (frames(1).cdata), size (frames(2).cdata)), 'frames of one figure differ in size');
assert (~isequal (frames(1).cdata, frames(2).cdata), 'two different plots gave the same frame');
imwrite (frames(2).cdata, 'shim_frame.png');

% getframe of the axes and of a rectangle
set (gca, 'Position', [0.1 0.15 0.85 0.7]);   % the routines place their axes too
ff = getframe (XF);
c = ff.cdata;
[rows, cols, ~] = size (c);
fa = getframe (gca);
r = round ([0.1*cols 0.15*rows 0.85*cols 0.7*rows]);
assert (isequal (fa.cdata, c(rows-r(2)-r(4)+1:rows-r(2), r(1)+1:r(1)+r(3), :)), ...
        'getframe(gca) is not the axes part of getframe(gcf)');
fr = getframe (XF, [11 21 40 30]);
assert (isequal (size (fr.cdata), [30 40 3]), 'getframe(h, rect): expected 30x40x3, found %dx%dx%d', size (fr.cdata));
assert (isequal (fr.cdata, c(rows-20-30+1:rows-20, 11:50, :)), 'getframe(h, rect) is not that part of the frame');
f0 = getframe ();
assert (isequal (f0.cdata, fa.cdata), 'getframe() is not the current axes');

% print -djpeg as the routines' "save images" branch
eval (sprintf ('print -djpeg -r300 ''shim_frame%d.jpg'';', 1));
d = dir ('shim_frame1.jpg');
assert (numel (d) == 1 && d.bytes > 1000, 'print -djpeg wrote no image');
close all

% colorbar('horiz') as in SPHYSICS2D_Plot_Magnitude.m
figure;
plot (P(m.nb+1:end, 1), P(m.nb+1:end, 2), '.');
cb = colorbar ('horiz');
assert (ishghandle (cb) && strcmp (get (cb, 'Location'), 'southoutside'));
set (cb, 'Xtick', [0 32 64]);
set (cb, 'Xticklabel', [100 200 300]);
cb2 = colorbar ('vert');
assert (strcmp (get (cb2, 'Location'), 'eastoutside'));
cb3 = colorbar ('Location', 'northoutside');
assert (strcmp (get (cb3, 'Location'), 'northoutside'));
try
  colorbar ('FontSize');
  error ('colorbar with an unpaired property did not fail');
catch err
  assert (~isempty (strfind (err.message, 'pairs')), err.message);
end
print -dpng shim_colorbar.png
d = dir ('shim_colorbar.png');
assert (numel (d) == 1 && d.bytes > 1000, 'print -dpng wrote no image');
close all
disp ('PASS test_shims');
