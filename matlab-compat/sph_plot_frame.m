function png = sph_plot_frame (dir, frame, png, dpi)
% SPH_PLOT_FRAME  Scatter plot of one output frame, saved as a PNG (headless).
%
%   sph_plot_frame(DIR, FRAME)            writes DIR/frame_nnnn.png
%   png = sph_plot_frame(DIR, FRAME, PNG, DPI)
%
% DIR is the case folder (with matlabin, and DT for the time in the title).
% FRAME is k for PART_k, 0 for IPART, or a file name such as 'EPART' or
% 'DETPART_0003'. Fixed boundary particles are drawn red, moving boundary
% particles black, fluid blue; the axes are equal and fit the particles.
% The figure is created invisible and closed again, so no display is
% needed; PNG (default DIR/frame_nnnn.png, or DIR/<file>.png) is printed
% at DPI dots per inch (default 96) and its name returned.
%
% Part of sphysics-rs matlab-compat. GPL-3.0-or-later.

  if (nargin < 1 || isempty (dir))
    dir = '.';
  end
  m = sph_read_matlabin (dir);
  if (isnumeric (frame))
    if (frame == 0)
      name = 'IPART';
    else
      name = sprintf ('PART_%04d', frame);
    end
  else
    name = frame;
  end
  if (nargin < 3 || isempty (png))
    if (isnumeric (frame))
      png = fullfile (dir, sprintf ('frame_%04d.png', frame));
    else
      png = fullfile (dir, [name '.png']);
    end
  end
  if (nargin < 4 || isempty (dpi))
    dpi = 96;
  end
  P = sph_read_part (fullfile (dir, name), m.np);

  label = name;
  dtfile = fullfile (dir, 'DT');
  if (isnumeric (frame) && frame > 0 && exist (dtfile, 'file'))
    dt = sph_read_dt (dtfile);
    if (frame <= numel (dt.time))
      label = sprintf ('%s   t = %.6g s', name, dt.time(frame));
    end
  end

  hf = figure ('Visible', 'off');
  try
    fixed = 1:m.nbf;
    moving = m.nbf+1:m.nb;
    fluid = m.nb+1:m.np;
    plot (P(fixed, 1), P(fixed, 2), 'r.', 'MarkerSize', 4);
    hold on;
    plot (P(moving, 1), P(moving, 2), 'k.', 'MarkerSize', 4);
    plot (P(fluid, 1), P(fluid, 2), 'b.', 'MarkerSize', 4);
    hold off;
    axis equal;
    pad = 0.02 * max ([max(P(:, 1)) - min(P(:, 1)), max(P(:, 2)) - min(P(:, 2)), eps]);
    axis ([min(P(:, 1)) - pad, max(P(:, 1)) + pad, min(P(:, 2)) - pad, max(P(:, 2)) + pad]);
    xlabel ('x (m)');
    ylabel ('z (m)');
    title (label, 'Interpreter', 'none');
    print (hf, '-dpng', sprintf ('-r%d', dpi), png);
  catch err
    close (hf);
    rethrow (err);
  end
  close (hf);
end
