% CHECK_ORIG_MAGNITUDE  Checks after an unchanged SPHYSICS2D_Plot_Magnitude.m ran.
%
% Needs matlab-compat/shell on the path (for its eval of a '!copy' string).
% The test answers: images 1 to 1, property 6 (pressure), automatic limits,
% tick step 1000, first particle np-40, save 1. The routine copies PART_0001
% to PART, plots it coloured by pressure with cb = colorbar('horiz') and
% prints PART_0001.jpeg.
%
% Part of sphysics-rs matlab-compat tests. GPL-3.0-or-later.

assert (strcmp (fileread ('PART'), fileread ('PART_0001')), 'PART is not a copy of PART_0001');
assert (strcmp (get (cb, 'Location'), 'southoutside'), 'colorbar(''horiz'') is not horizontal');
assert (isequal (VAR, PART(ini_p:np, 6)) && lim_inf == min (VAR) && lim_sup == max (VAR));
pts_ = findobj (gcf, 'Type', 'line');
assert (numel (pts_) == np - ini_p + 1, 'expected %d points, found %d', np - ini_p + 1, numel (pts_));
d_ = dir ('PART_0001.jpeg');
assert (numel (d_) == 1 && d_.bytes > 1000, 'PART_0001.jpeg not written');
disp ('PASS check_orig_magnitude');
