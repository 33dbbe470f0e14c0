function frame = getframe (h, rect)
% GETFRAME  Capture a figure or axes as a movie frame, also without a display.
%
%   F = getframe          current axes of the current figure
%   F = getframe(H)       figure or axes H
%   F = getframe(H, RECT) only the pixels RECT = [left bottom width height]
%                         (pixels from the lower left corner of H)
%
% F is a struct with fields cdata (uint8, rows-by-columns-by-3) and colormap
% ([]), as in MATLAB and Octave.
%
% SHADOWS Octave's getframe.m, which stops with "getframe: not implemented
% for gnuplot graphics toolkit" - and gnuplot is the only toolkit Octave has
% without a display - and which cannot capture an invisible figure. Here
% the figure is printed to a temporary PNG (print -dpng -r96, which works
% with every toolkit and needs no screen) and read back with imread; for an
% axes the figure image is cropped to the axes' position. Only for a
% visible figure of a screen toolkit (qt, fltk) is Octave's own getframe
% called (via sph_core_function). The image size follows the figure's
% PaperPosition (at 96 dpi), not its window size.
%
% Part of sphysics-rs matlab-compat. GPL-3.0-or-later.

  if (nargin < 1 || isempty (h))
    hf = get (0, 'CurrentFigure');
    if (isempty (hf))
      error ('getframe: no figure to capture');
    end
    hax = get (hf, 'CurrentAxes');
    if (isempty (hax))
      error ('getframe: no axes to capture');
    end
    h = hax;
  elseif (isscalar (h) && ishghandle (h) && strcmp (get (h, 'Type'), 'figure'))
    hf = h;
    hax = [];
  elseif (isscalar (h) && ishghandle (h) && strcmp (get (h, 'Type'), 'axes'))
    hf = ancestor (h, 'figure');
    hax = h;
  else
    error ('getframe: H must be a figure or axes handle');
  end
  if (nargin < 2)
    rect = [];
  end

  octave = exist ('OCTAVE_VERSION', 'builtin') ~= 0;
  if (octave && strcmp (get (hf, 'Visible'), 'on') ...
      && ~strcmp (get (hf, '__graphics_toolkit__'), 'gnuplot'))
    core = sph_core_function ('getframe');
    if (isempty (rect))
      frame = core (h);
    else
      frame = core (h, rect);
    end
    return;
  end

  file = [tempname() '.png'];
  try
    print (hf, '-dpng', '-r96', file);
    cdata = imread (file);
  catch err
    if (exist (file, 'file'))
      delete (file);
    end
    rethrow (err);
  end
  delete (file);
  if (isa (cdata, 'uint16'))
    cdata = uint8 (bitshift (cdata, -8));
  elseif (~isa (cdata, 'uint8'))
    cdata = uint8 (255 * cdata);
  end
  if (size (cdata, 3) == 1)
    cdata = repmat (cdata, [1 1 3]);
  elseif (size (cdata, 3) > 3)
    cdata = cdata(:, :, 1:3);
  end

  % region of H in the image, in pixels from the lower left corner
  rows = size (cdata, 1);
  cols = size (cdata, 2);
  if (isempty (hax))
    region = [0 0 cols rows];
  else
    units = get (hax, 'Units');
    set (hax, 'Units', 'normalized');
    pos = get (hax, 'Position');
    set (hax, 'Units', units);
    region = round ([pos(1)*cols pos(2)*rows pos(3)*cols pos(4)*rows]);
  end
  if (~isempty (rect))
    if (numel (rect) ~= 4 || any (rect(3:4) <= 0))
      error ('getframe: RECT must be [left bottom width height] with positive size');
    end
    region = [region(1)+round(rect(1))-1, region(2)+round(rect(2))-1, ...
              round(rect(3)), round(rect(4))];
  end
  c0 = max (region(1), 0);
  c1 = min (region(1) + region(3), cols);
  r0 = max (rows - (region(2) + region(4)), 0);
  r1 = min (rows - region(2), rows);
  if (c1 <= c0 || r1 <= r0)
    error ('getframe: the region to capture lies outside the figure');
  end
  frame = struct ('cdata', cdata(r0+1:r1, c0+1:c1, :), 'colormap', []);
end
