% CHECK_ORIG_PLOT  Checks after an unchanged SPHYSICS2D_Plot.m has run.
%
% The test runs, in a case folder, SPHYSICS2D_Plot (answers: run complete
% 1, save jpg 1 or 0, zoom 0) and then this script in the same workspace.
% SPHYSICS2D_Plot calls NoMovingObjects2D.m, or MovingObjects2D.m when
% nbf < nb; both make M1(:,ll)=getframe(gcf) for every frame and, when
% asked, print -djpeg -r300 frameN.jpg.
%
% Part of sphysics-rs matlab-compat tests. GPL-3.0-or-later.

m_ = sph_read_matlabin ('.');
dt_ = sph_read_dt ('.');
assert (np == m_.np && nb == m_.nb && nbf == m_.nbf, 'the routine read other matlabin values');
assert (isequal (time, dt_.time), 'the routine read other DT times');
assert (Nframes == numel (dt_.time) - 1 && Nframes >= 1);
assert (isequal (size (M), [1 Nframes]), 'moviein(Nframes) gave %dx%d', size (M));
assert (isequal (size (M1), [1 Nframes]), 'expected %d frames in M1, found %d', Nframes, numel (M1));
for k_ = 1:Nframes
  c_ = M1(k_).cdata;
  assert (isa (c_, 'uint8') && size (c_, 3) == 3 && numel (unique (c_(:))) > 2, 'frame %d is blank', k_);
  red_ = c_(:, :, 1) > 200 & c_(:, :, 2) < 80 & c_(:, :, 3) < 80;
  blue_ = c_(:, :, 3) > 200 & c_(:, :, 1) < 80 & c_(:, :, 2) < 80;
  assert (any (red_(:)) && any (blue_(:)), 'frame %d: no red boundary or blue fluid pixels', k_);
end
lines_ = findobj (XF, 'Type', 'line');
assert (numel (lines_) == 2 + (nbf < nb), 'expected %d plotted groups, found %d', 2 + (nbf < nb), numel (lines_));
npts_ = sum (cellfun (@numel, get (lines_, 'XData')));
assert (npts_ == np, 'the last frame shows %d particles, expected %d', npts_, np);
if (nbf < nb)
  black_ = findobj (XF, 'Type', 'line', 'Color', [0 0 0]);
  assert (numel (get (black_, 'XData')) == nb - nbf, 'moving boundary: expected %d black points', nb - nbf);
end
P_ = load (sprintf ('PART_%04d', Nframes));
xy_ = sortrows ([cell2mat(get (lines_, 'XData')')', cell2mat(get (lines_, 'YData')')']);
assert (isequal (xy_, sortrows (P_(:, 1:2))), 'the last frame does not show PART_%04d', Nframes);
if (sframes == 1)
  for k_ = 1:Nframes
    d_ = dir (sprintf ('frame%d.jpg', k_));
    assert (numel (d_) == 1 && d_.bytes > 1000, 'frame%d.jpg not written', k_);
  end
end
printf ('SPHYSICS2D_Plot: %d frames of %dx%d pixels, %d particles\n', Nframes, ...
        size (M1(1).cdata, 2), size (M1(1).cdata, 1), np);
disp ('PASS check_orig_plot');
