% CHECK_ORIG_GEN  Checks after an unchanged SPHYSICSgen2D_Plot.m has run.
%
% SPHYSICSgen2D_Plot plots IPART (no questions asked); this script, run
% next in the same workspace, checks what was plotted and prints it to
% gen_plot.png.
%
% Part of sphysics-rs matlab-compat tests. GPL-3.0-or-later.

assert (isequal (PART, load ('IPART')) && size (PART, 1) == np);
lines_ = findobj (XF, 'Type', 'line');
assert (numel (lines_) == 2 + (nbf < nb), 'expected %d plotted groups, found %d', 2 + (nbf < nb), numel (lines_));
xy_ = sortrows ([cell2mat(get (lines_, 'XData')')', cell2mat(get (lines_, 'YData')')']);
assert (isequal (xy_, sortrows (PART(:, 1:2))), 'the plot does not show IPART');
assert (strcmp (get (get (gca, 'Title'), 'String'), 'Initial Particle Configuration'));
print -dpng gen_plot.png
c_ = imread ('gen_plot.png');
blue_ = c_(:, :, 3) > 200 & c_(:, :, 1) < 80 & c_(:, :, 2) < 80;
assert (any (blue_(:)), 'gen_plot.png: no blue fluid pixels');
disp ('PASS check_orig_gen');
